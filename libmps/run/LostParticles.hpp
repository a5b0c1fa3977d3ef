#pragma once
// Fluid particles that leave the simulation domain (a splash over an open
// top, a jet through a gap): taken out of the run and counted, as
// DualSPHysics takes out its excluded particles, instead of ending a run of
// hours at the first one. Each is written as it is taken out to
// postProcessing/lostParticles/<startTime>/lostParticles (time, id, where,
// velocity); the log says when and how many. A step that would take the
// lost fluid past controlDict's maxLostFraction is a divergence: the run
// stops with the state before it (lostParticles stop restores the strict
// stop at the first lost particle, StepVerdict.cpp).

#include <cstddef>
#include <fstream>
#include <ostream>
#include <vector>

#include "case/Case.hpp"
#include "mps/Backend.hpp"
#include "particles/Particles.hpp"

namespace mps {

class LostParticles {
  public:
    // `generatedFluid`: the fluid particles at t = 0, against which the fraction is counted (a restart
    // holds fewer when some were lost before it).
    LostParticles(const Case& c, double startTime, std::size_t generatedFluid);

    // Writes and logs the particles of `leaving` (Backend::findLeaving, by index into `state`, at least one) and
    // takes them out of `state`: their ids are `state`'s, their places and velocities the rows'.
    void takeOut(Particles& state, const std::vector<LeavingParticle>& leaving, double time, long step,
                 std::ostream& log);

    // Fluid particles lost since t = 0 in `state`, and whether `lost` in all is more than maxLostFraction
    // of the fluid allows.
    std::size_t lostSoFar(const Particles& state) const;
    bool tooMany(std::size_t lost) const;
    // "7 of 34560 fluid particles (0.0203 %)"
    std::string describe(std::size_t lost) const;

  private:
    void openFile();

    const Case& case_;
    double startTime_;
    std::size_t generatedFluid_;
    std::ofstream file_;  // opened when the first particle is lost
};

}  // namespace mps
