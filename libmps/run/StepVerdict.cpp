#include "StepVerdict.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mps {

StepVerdict judgeStep(const Case& c, const StepReport& report, double previousSpeed) {
    StepVerdict v;
    std::ostringstream why;
    const PressureSolveReport& p = report.pressure;
    if (report.badParticle >= 0) {
        why << "a particle is not finite, or a wall particle left the domain";
        v.fatal = true;
    } else if (report.lostParticle >= 0 && !c.control.removeLostParticles) {
        why << "a fluid particle left the domain (lostParticles stop)";
        v.fatal = true;
    } else if (p.solved && !(std::isfinite(p.initialResidual) && std::isfinite(p.finalResidual))) {
        why << "the pressure equation's residual is not finite";
        v.fatal = true;
    } else {
        const Vector3& g = c.physics.g;
        const double waveSpeed = std::sqrt(std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) * c.particles.spacing);
        const double reference = std::max(previousSpeed, waveSpeed);
        const double jump = c.control.maxSpeedJump;
        if (jump > 0 && report.maxFluidSpeed > jump * reference)
            why << "the largest fluid speed jumped to " << report.maxFluidSpeed << " m/s, more than " << jump
                << " times " << reference << " m/s";
        else if (p.solved && c.pressureSolver.solver != "direct" &&
                 p.finalResidual > unconvergedFactor * std::max(c.pressureSolver.tolerance,
                                                                c.pressureSolver.relTol * p.initialResidual))
            why << "the pressure solve stopped at residual " << p.finalResidual << ", more than "
                << unconvergedFactor << " times its target";
    }
    v.reason = why.str();
    v.keep = v.reason.empty();
    return v;
}

}  // namespace mps
