#include "SurfaceDetection.hpp"

namespace mps {

void numberDensityAndSurface(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                             std::vector<double>& numberDensity, std::vector<std::int32_t>& surface) {
    const MpsModel& m = k.model;
    const int kernel = static_cast<int>(m.kernel), scheme = static_cast<int>(m.surface);
    const double re = m.reNumberDensity, re2 = re * re;
    const double threshold = mps_asymmetry_threshold(m.alpha, m.F0);
    const std::size_t count = s.size();
    numberDensity.resize(count);
    surface.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        mps_density_sum sum = {0, {0, 0, 0}};
        for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
            const double dx = s.x[i] - s.x[*j], dy = s.y[i] - s.y[*j], dz = s.z[i] - s.z[*j];
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= re2) continue;
            mps_density_add(&sum, kernel, re, r2, dx, dy, dz);
        }
        numberDensity[i] = sum.n;
        surface[i] =
            mps_on_surface(scheme, s.type[i], sum, k.dimensions, m.n0NumberDensity, m.beta, threshold);
    }
}

}  // namespace mps
