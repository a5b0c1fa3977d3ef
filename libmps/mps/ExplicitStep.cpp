#include "ExplicitStep.hpp"

#include "mps/KernelWeight.hpp"

namespace mps {

void explicitStep(const StepConstants& k, const NeighbourList& neighbours, double dt, Particles& s,
                  std::vector<double> (&du)[3]) {
    const MpsModel& m = k.model;
    const std::size_t n = s.size();
    for (auto& d : du) d.assign(n, 0.0);
    if (m.nu > 0) {
        const double re = m.reLaplacian, re2 = re * re;
        const double c = m.nu * 2 * k.dimensions / (m.n0Laplacian * m.lambda);
        for (std::size_t i = 0; i < n; ++i) {
            if (s.type[i] != MPS_FLUID) continue;
            double lap[3] = {0, 0, 0};
            for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
                const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
                const double r2 = dx * dx + dy * dy + dz * dz;
                if (r2 >= re2) continue;
                const double w = kernelWeight(m.kernel, std::sqrt(r2), re);
                lap[0] += (s.u[*j] - s.u[i]) * w;
                lap[1] += (s.v[*j] - s.v[i]) * w;
                lap[2] += (s.w[*j] - s.w[i]) * w;
            }
            for (int a = 0; a < 3; ++a) du[a][i] = c * lap[a];
        }
    }
    // Applied after the loop: every particle sees its neighbours' velocities at the start of the step.
    for (std::size_t i = 0; i < n; ++i) {
        if (s.type[i] != MPS_FLUID) continue;
        s.u[i] += dt * (du[0][i] + k.gravity[0]);
        s.v[i] += dt * (du[1][i] + k.gravity[1]);
        s.w[i] += dt * (du[2][i] + k.gravity[2]);
        s.x[i] += dt * s.u[i];
        s.y[i] += dt * s.v[i];
        s.z[i] += dt * s.w[i];
    }
}

void moveWalls(const std::vector<MotionState>& motions, Particles& s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.type[i] == MPS_FLUID || s.motion[i] < 0) continue;
        const MotionState& m = motions[s.motion[i]];
        s.x[i] = s.homeX[i] + m.offset[0];
        s.y[i] = s.homeY[i] + m.offset[1];
        s.z[i] = s.homeZ[i] + m.offset[2];
        s.u[i] = m.velocity[0];
        s.v[i] = m.velocity[1];
        s.w[i] = m.velocity[2];
    }
}

}  // namespace mps
