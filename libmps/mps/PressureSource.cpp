#include "PressureSource.hpp"

#include "mps/KernelWeight.hpp"

namespace mps {

double velocityDivergence(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                          std::size_t i) {
    const MpsModel& m = k.model;
    const double re = m.reGradient, re2 = re * re;
    double sum = 0;
    for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
        const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= re2 || r2 <= 0) continue;
        const double w = kernelWeight(m.kernel, std::sqrt(r2), re);
        sum += ((s.u[*j] - s.u[i]) * dx + (s.v[*j] - s.v[i]) * dy + (s.w[*j] - s.w[i]) * dz) / r2 * w;
    }
    return k.dimensions / m.n0Gradient * sum;
}

void pressureSource(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                    const std::vector<double>& numberDensity, double dt, std::vector<double>& source) {
    const MpsModel& m = k.model;
    const double n0 = m.n0NumberDensity;
    source.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double compression = -m.rho / (dt * dt) * (numberDensity[i] - n0) / n0;
        if (m.source == PressureSourceType::Density || s.type[i] == MPS_DUMMY)
            source[i] = compression;
        else
            source[i] = (1 - m.gamma) * m.rho / dt * velocityDivergence(k, neighbours, s, i) + m.gamma * compression;
    }
}

}  // namespace mps
