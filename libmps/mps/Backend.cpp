#include "Backend.hpp"

#include "mps/StepCheck.hpp"

namespace mps {

// One step of the semi-implicit scheme (Koshizuka & Oka 1996; the seed
// paper's Fig. 1), on whichever backend: the stages in order, each timed
// under the phase name the log and the benchmarks report.
StepReport Backend::advance(double dt, const std::vector<MotionState>& motions) {
    const MpsModel& m = constants_.model;
    StepReport report;
    const auto phase = [this](const char* name, auto&& stage) {
        PhaseTimers::Scope scope(phases_, name);
        stage();
        finishStage();
    };
    phase("neighbour search", [&] { findNeighbours(); });
    phase("explicit step", [&] { predict(dt, motions); });
    if (m.collision) phase("collision", [&] { collide(dt); });
    if (m.shifts()) phase("shifting", [&] { shift(); });
    phase("neighbour search", [&] { findNeighbours(); });
    phase("number density, surface", [&] { numberDensityAndSurface(); });
    phase("PPE assembly", [&] {
        pressureSource(dt);
        assemblePressureEquation();
    });
    phase("PPE solve", [&] {
        report.pressure = solvePressure();
        if (m.clampNegativePressure) clampNegativePressure();
    });
    phase("correction", [&] {
        correctByPressure(dt);
        if (!constants_.solids.empty()) keepOutOfWalls(motions);
        const StepReport check = checkParticles();
        report.maxFluidSpeed = check.maxFluidSpeed;
        report.maxCoupledSpeed = check.maxCoupledSpeed;
        report.badParticle = check.badParticle;
        report.lostParticle = check.lostParticle;
    });
    return report;
}

std::vector<LeavingParticle> Backend::findLeaving(Particles& host) {
    getState(host);
    std::vector<LeavingParticle> leaving;
    for (std::size_t i = 0; i < host.size(); ++i)
        if (particleVerdict(constants_, host.type[i], host.x[i], host.y[i], host.z[i], host.u[i], host.v[i],
                            host.w[i]) == MPS_PARTICLE_LOST)
            leaving.push_back({i, host.x[i], host.y[i], host.z[i], host.u[i], host.v[i], host.w[i]});
    return leaving;
}

}  // namespace mps
