#pragma once
// Whether a step that the backend took is one to keep, to take again at half
// the step, or to stop the run at: the time loop's judgement of a step
// (Simulation.cpp takes it again from its start state up to maxStepRetries
// times).
//   fatal, kept by no retry: a particle that is not finite, a wall or dummy
//     particle outside the domain (and with lostParticles stop a fluid one),
//     a pressure residual that is not finite;
//   suspect, kept (with a warning) once the retries are spent: the largest
//     fluid speed more than maxSpeedJump times the last step's (or than the
//     speed sqrt(|g| l0) of a wave of the particles' size, if that is
//     larger), and a pressure solve that stopped above 100 times its
//     target (tolerance, or relTol of the initial residual).

#include <string>

#include "case/Case.hpp"
#include "mps/StepReport.hpp"

namespace mps {

// A solve that stops above this many times its tolerance is suspect.
constexpr double unconvergedFactor = 100;

struct StepVerdict {
    bool keep = true;
    bool fatal = false;
    std::string reason;  // why not kept
};

// `previousSpeed` is the largest fluid speed of the last step kept (0 at the start).
StepVerdict judgeStep(const Case& c, const StepReport& report, double previousSpeed);

}  // namespace mps
