#include "SurfaceDetection.hpp"

#include <cmath>

#include "mps/KernelWeight.hpp"

namespace mps {

void numberDensityAndSurface(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                             std::vector<double>& numberDensity, std::vector<std::int32_t>& surface) {
    const MpsModel& m = k.model;
    const double re = m.reNumberDensity, re2 = re * re, n0 = m.n0NumberDensity;
    const std::size_t count = s.size();
    numberDensity.resize(count);
    surface.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        double n = 0, F[3] = {0, 0, 0};
        for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
            const double d[3] = {s.x[i] - s.x[*j], s.y[i] - s.y[*j], s.z[i] - s.z[*j]};
            const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            if (r2 >= re2) continue;
            const double r = std::sqrt(r2), w = kernelWeight(m.kernel, r, re);
            n += w;
            if (r > 0)
                for (int a = 0; a < 3; ++a) F[a] += d[a] / r * w;
        }
        numberDensity[i] = n;
        bool onSurface = n < m.beta * n0;
        if (onSurface && m.surface == SurfaceDetectionType::Asymmetry && n >= sparseNumberDensity * n0) {
            const double Fnorm = k.dimensions / n0 * std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
            onSurface = Fnorm > m.alpha * m.F0;
        }
        surface[i] = s.type[i] != MPS_DUMMY && onSurface ? 1 : 0;
    }
}

}  // namespace mps
