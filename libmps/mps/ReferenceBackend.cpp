#include "ReferenceBackend.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mps/Collision.hpp"
#include "mps/ExplicitStep.hpp"
#include "mps/PressureGradient.hpp"
#include "mps/PressureSource.hpp"
#include "mps/StepCheck.hpp"
#include "mps/SurfaceDetection.hpp"
#include "mps_common.h"

namespace mps {

ReferenceBackend::ReferenceBackend(const StepConstants& constants) : constants_(constants) {
    if (constants.model.spacing <= 0) throw std::logic_error("the cpu reference needs an MPS model");
    solver_.emplace(constants.model.solver);
}

void ReferenceBackend::setState(const Particles& particles) {
    state_ = particles;
    state_.n.assign(state_.size(), 0.0);
    state_.surface.assign(state_.size(), 0);
    findNeighbours();
    updateNumberDensity();
}

void ReferenceBackend::getState(Particles& particles) {
    particles.x = state_.x;
    particles.y = state_.y;
    particles.z = state_.z;
    particles.u = state_.u;
    particles.v = state_.v;
    particles.w = state_.w;
    particles.p = state_.p;
    particles.n = state_.n;
    particles.surface = state_.surface;
}

std::array<std::vector<double>*, 8> ReferenceBackend::changingArrays() {
    return {&state_.x, &state_.y, &state_.z, &state_.u, &state_.v, &state_.w, &state_.p, &state_.n};
}

void ReferenceBackend::keepGoodState() {
    auto arrays = changingArrays();
    for (std::size_t k = 0; k < arrays.size(); ++k) good_[k] = *arrays[k];
    goodSurface_ = state_.surface;
}

void ReferenceBackend::restoreGoodState() {
    auto arrays = changingArrays();
    for (std::size_t k = 0; k < arrays.size(); ++k) *arrays[k] = good_[k];
    state_.surface = goodSurface_;
}

void ReferenceBackend::findNeighbours() {
    PhaseTimers::Scope scope(phases_, "neighbour search");
    cells_.build(state_, constants_.model.largestRadius());
    neighbours_.build(cells_, state_, constants_.model.largestRadius());
}

void ReferenceBackend::updateNumberDensity() {
    PhaseTimers::Scope scope(phases_, "number density, surface");
    numberDensityAndSurface(constants_, neighbours_, state_, numberDensity_, state_.surface);
    for (std::size_t i = 0; i < state_.size(); ++i)
        state_.n[i] = numberDensity_[i] / constants_.model.n0NumberDensity;
}

StepReport ReferenceBackend::advance(double dt, const std::vector<MotionState>& motions) {
    Particles& s = state_;
    const MpsModel& m = constants_.model;
    StepReport report;
    findNeighbours();
    {
        PhaseTimers::Scope scope(phases_, "explicit step");
        explicitStep(constants_, neighbours_, dt, s, scratch_);
        moveWalls(motions, s);
    }
    if (m.collision) {
        PhaseTimers::Scope scope(phases_, "collision");
        cells_.build(s, m.largestRadius());
        collide(constants_, cells_, dt, s, scratch_);
    }
    findNeighbours();
    updateNumberDensity();
    {
        PhaseTimers::Scope scope(phases_, "PPE assembly");
        pressureSource(constants_, neighbours_, s, numberDensity_, dt, source_);
        assemblePressureEquation(constants_, neighbours_, s, s.surface, source_, system_);
    }
    {
        PhaseTimers::Scope scope(phases_, "PPE solve");
        report.pressure = solver_->solve(system_, s.p);
        report.pressure.matrixEntries = system_.value.size();
        if (m.clampNegativePressure)
            for (double& p : s.p) p = std::max(p, 0.0);
    }
    {
        PhaseTimers::Scope scope(phases_, "correction");
        correctByPressure(constants_, neighbours_, dt, s, scratch_);
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.type[i] == MPS_FLUID)
            report.maxFluidSpeed = std::max(report.maxFluidSpeed, std::sqrt(s.u[i] * s.u[i] + s.v[i] * s.v[i] +
                                                                            s.w[i] * s.w[i]));
        if (report.badParticle < 0 && !particleIsGood(constants_, s.x[i], s.y[i], s.z[i], s.u[i], s.v[i], s.w[i]))
            report.badParticle = static_cast<int>(i);
    }
    return report;
}

}  // namespace mps
