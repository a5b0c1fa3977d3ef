#include "PressureGradient.hpp"

#include <algorithm>

#include "mps/KernelWeight.hpp"

namespace mps {

void pressureGradient(const StepConstants& k, const NeighbourList& neighbours, const Particles& s, std::size_t i,
                      double gradient[3]) {
    const MpsModel& m = k.model;
    const double re = m.reGradient, re2 = re * re;
    double reference = s.p[i];  // p_min (minimum) or -p_i (symmetric)
    if (m.gradient == PressureGradientType::Minimum) {
        for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
            if (s.type[*j] == MPS_DUMMY) continue;
            const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
            if (dx * dx + dy * dy + dz * dz < re2) reference = std::min(reference, s.p[*j]);
        }
    } else {
        reference = -s.p[i];
    }
    double sum[3] = {0, 0, 0};
    for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
        if (s.type[*j] == MPS_DUMMY) continue;
        const double d[3] = {s.x[*j] - s.x[i], s.y[*j] - s.y[i], s.z[*j] - s.z[i]};
        const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (r2 >= re2 || r2 <= 0) continue;
        const double f = (s.p[*j] - reference) / r2 * kernelWeight(m.kernel, std::sqrt(r2), re);
        for (int a = 0; a < 3; ++a) sum[a] += f * d[a];
    }
    for (int a = 0; a < 3; ++a) gradient[a] = k.dimensions / m.n0Gradient * sum[a];
}

void correctByPressure(const StepConstants& k, const NeighbourList& neighbours, double dt, Particles& s,
                       std::vector<double> (&grad)[3]) {
    const std::size_t n = s.size();
    for (auto& g : grad) g.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        if (s.type[i] != MPS_FLUID) continue;
        double g[3];
        pressureGradient(k, neighbours, s, i, g);
        for (int a = 0; a < 3; ++a) grad[a][i] = g[a];
    }
    // Applied after the loop: positions inside the gradient are those of the prediction.
    const double c = -dt / k.model.rho;
    for (std::size_t i = 0; i < n; ++i) {
        if (s.type[i] != MPS_FLUID) continue;
        const double du = c * grad[0][i], dv = c * grad[1][i], dw = c * grad[2][i];
        s.u[i] += du;
        s.v[i] += dv;
        s.w[i] += dw;
        s.x[i] += dt * du;
        s.y[i] += dt * dv;
        s.z[i] += dt * dw;
    }
}

}  // namespace mps
