#include "ReferenceBackend.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formulas/Multigrid.h"
#include "mps/Collision.hpp"
#include "mps/ExplicitStep.hpp"
#include "mps/PressureEquation.hpp"
#include "mps/PressureGradient.hpp"
#include "mps/PressureSource.hpp"
#include "mps/Shifting.hpp"
#include "mps/StepCheck.hpp"
#include "mps/SurfaceDetection.hpp"
#include "mps/SurfacePressure.hpp"
#include "mps/WallGuard.hpp"

namespace mps {

ReferenceBackend::ReferenceBackend(const StepConstants& constants) : Backend(constants) {
    if (constants.model.spacing <= 0) throw std::logic_error("the cpu reference needs an MPS model");
    solver_.emplace(constants.model.solver);
}

void ReferenceBackend::setState(const Particles& particles) {
    state_ = particles;
    state_.n.assign(state_.size(), 0.0);
    state_.surface.assign(state_.size(), 0);
    findNeighbours();
    numberDensityAndSurface();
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
    const double radius = constants().model.largestRadius();
    cells_.build(state_, radius);
    neighbours_.build(cells_, state_, radius);
}

void ReferenceBackend::predict(double dt, const std::vector<MotionState>& motions) {
    explicitStep(constants(), neighbours_, dt, state_, scratch_);
    moveWalls(motions, state_);
}

void ReferenceBackend::collide(double dt) {
    cells_.build(state_, constants().model.largestRadius());
    mps::collide(constants(), cells_, dt, state_, scratch_);
}

void ReferenceBackend::shift() {
    cells_.build(state_, constants().model.largestRadius());
    shiftParticles(constants(), cells_, state_, scratch_);
}

void ReferenceBackend::numberDensityAndSurface() {
    mps::numberDensityAndSurface(constants(), neighbours_, state_, numberDensity_, state_.surface);
    for (std::size_t i = 0; i < state_.size(); ++i)
        state_.n[i] = numberDensity_[i] / constants().model.n0NumberDensity;
}

void ReferenceBackend::pressureSource(double dt) {
    mps::pressureSource(constants(), neighbours_, state_, numberDensity_, dt, source_);
}

void ReferenceBackend::assemblePressureEquation() {
    mps::surfacePressure(constants(), neighbours_, state_, state_.surface, surfacePressure_);
    mps::assemblePressureEquation(constants(), neighbours_, state_, state_.surface, source_, surfacePressure_,
                                  system_);
}

PressureSolveReport ReferenceBackend::solvePressure() {
    const StepConstants& k = constants();
    if (k.model.solver.preconditioner == "multigrid") {
        aggregates_ = aggregateRows(state_.x, state_.y, state_.z, system_.inEquation, k.particlesMin, k.particlesMax,
                                    mps_multigrid_cell_size(k.model.largestRadius()), k.dimensions);
        PressureSolveReport report = solver_->solve(system_, state_.p, &aggregates_);
        report.matrixEntries = system_.value.size();
        return report;
    }
    PressureSolveReport report = solver_->solve(system_, state_.p);
    report.matrixEntries = system_.value.size();
    return report;
}

void ReferenceBackend::clampNegativePressure() {
    for (double& p : state_.p) p = std::max(p, 0.0);
}

void ReferenceBackend::correctByPressure(double dt) {
    if (!constants().solids.empty()) corrected_ = {state_.x, state_.y, state_.z};  // where keepOutOfWalls looks back to
    mps::correctByPressure(constants(), neighbours_, dt, state_, scratch_);
}

void ReferenceBackend::keepOutOfWalls(const std::vector<MotionState>& motions) {
    keepFluidOutOfWalls(constants(), motions, corrected_, state_);
}

StepReport ReferenceBackend::checkParticles() {
    const Particles& s = state_;
    StepReport report;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const int verdict = particleVerdict(constants(), s.type[i], s.x[i], s.y[i], s.z[i], s.u[i], s.v[i], s.w[i]);
        if (verdict == MPS_PARTICLE_GOOD && s.type[i] == MPS_FLUID) {
            const double speed = mps_speed(s.u[i], s.v[i], s.w[i]);
            report.maxFluidSpeed = std::max(report.maxFluidSpeed, speed);
            // The list of this step's number density: every particle within the largest radius.
            if (neighbours_.begin(i) != neighbours_.end(i))
                report.maxCoupledSpeed = std::max(report.maxCoupledSpeed, speed);
        }
        if (verdict == MPS_PARTICLE_BAD && report.badParticle < 0) report.badParticle = static_cast<int>(i);
        if (verdict == MPS_PARTICLE_LOST && report.lostParticle < 0) report.lostParticle = static_cast<int>(i);
    }
    return report;
}

}  // namespace mps
