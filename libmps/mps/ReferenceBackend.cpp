#include "ReferenceBackend.hpp"

#include <algorithm>
#include <cmath>

#include "mps/StepCheck.hpp"

namespace mps {

void ReferenceBackend::getState(Particles& particles) {
    particles.x = state_.x;
    particles.y = state_.y;
    particles.z = state_.z;
    particles.u = state_.u;
    particles.v = state_.v;
    particles.w = state_.w;
    particles.p = state_.p;
}

std::array<std::vector<double>*, 7> ReferenceBackend::changingArrays() {
    return {&state_.x, &state_.y, &state_.z, &state_.u, &state_.v, &state_.w, &state_.p};
}

void ReferenceBackend::keepGoodState() {
    auto arrays = changingArrays();
    for (std::size_t k = 0; k < arrays.size(); ++k) good_[k] = *arrays[k];
}

void ReferenceBackend::restoreGoodState() {
    auto arrays = changingArrays();
    for (std::size_t k = 0; k < arrays.size(); ++k) *arrays[k] = good_[k];
}

StepReport ReferenceBackend::advance(double dt, const std::vector<MotionState>& motions) {
    // Until the pressure step lands, fluid moves under gravity alone
    // (symplectic Euler); walls follow their prescribed motion.
    Particles& s = state_;
    const Vector3& g = constants_.gravity;
    StepReport report;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.type[i] == static_cast<int>(ParticleType::Fluid)) {
            s.u[i] += g[0] * dt;
            s.v[i] += g[1] * dt;
            s.w[i] += g[2] * dt;
            s.x[i] += s.u[i] * dt;
            s.y[i] += s.v[i] * dt;
            s.z[i] += s.w[i] * dt;
            double speed = std::sqrt(s.u[i] * s.u[i] + s.v[i] * s.v[i] + s.w[i] * s.w[i]);
            report.maxFluidSpeed = std::max(report.maxFluidSpeed, speed);
        } else if (s.motion[i] >= 0) {
            const MotionState& m = motions[s.motion[i]];
            s.x[i] = s.homeX[i] + m.offset[0];
            s.y[i] = s.homeY[i] + m.offset[1];
            s.z[i] = s.homeZ[i] + m.offset[2];
            s.u[i] = m.velocity[0];
            s.v[i] = m.velocity[1];
            s.w[i] = m.velocity[2];
        }
        if (report.badParticle < 0 && !particleIsGood(constants_, s.x[i], s.y[i], s.z[i], s.u[i], s.v[i], s.w[i]))
            report.badParticle = static_cast<int>(i);
    }
    return report;
}

}  // namespace mps
