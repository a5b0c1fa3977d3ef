#include "ExplicitStep.hpp"

#include "formulas/Kinematics.h"
#include "formulas/Viscosity.h"

namespace mps {

void explicitStep(const StepConstants& k, const NeighbourList& neighbours, double dt, Particles& s,
                  std::vector<double> (&acceleration)[3]) {
    const MpsModel& m = k.model;
    const std::size_t n = s.size();
    for (auto& a : acceleration) a.assign(n, 0.0);
    if (m.viscous()) {
        const int kernel = static_cast<int>(m.kernel);
        const double re = m.reLaplacian, re2 = re * re;
        const double c = mps_viscosity_coefficient(m.nu, k.dimensions, m.n0Laplacian, m.lambda);
        for (std::size_t i = 0; i < n; ++i) {
            if (s.type[i] != MPS_FLUID) continue;
            double lap[3] = {0, 0, 0};
            for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
                const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
                const double r2 = dx * dx + dy * dy + dz * dz;
                if (r2 >= re2) continue;
                mps_viscosity_add(lap, kernel, re, r2, s.u[*j] - s.u[i], s.v[*j] - s.v[i], s.w[*j] - s.w[i]);
            }
            for (int a = 0; a < 3; ++a) acceleration[a][i] = mps_viscous_acceleration(c, lap[a]);
        }
    }
    // Applied after the loop: every particle sees its neighbours' velocities at the start of the step.
    for (std::size_t i = 0; i < n; ++i) {
        if (s.type[i] != MPS_FLUID) continue;
        mps_predict(&s.x[i], &s.u[i], dt, acceleration[0][i], k.gravity[0]);
        mps_predict(&s.y[i], &s.v[i], dt, acceleration[1][i], k.gravity[1]);
        mps_predict(&s.z[i], &s.w[i], dt, acceleration[2][i], k.gravity[2]);
    }
}

void moveWalls(const std::vector<MotionState>& motions, Particles& s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.type[i] == MPS_FLUID || s.motion[i] < 0) continue;
        const MotionState& m = motions[s.motion[i]];
        mps_follow_motion(&s.x[i], &s.u[i], s.homeX[i], m.offset[0], m.velocity[0]);
        mps_follow_motion(&s.y[i], &s.v[i], s.homeY[i], m.offset[1], m.velocity[1]);
        mps_follow_motion(&s.z[i], &s.w[i], s.homeZ[i], m.offset[2], m.velocity[2]);
    }
}

}  // namespace mps
