#pragma once
// The time loop's clock: the next time step (fixed, or limited by maxCo and
// maxDeltaT), landing exactly on write times and on the end time.

#include <stdexcept>

#include "case/ControlDict.hpp"
#include "mps/StepReport.hpp"

namespace mps {

// The adjusted step fell below what lets the run end (maxRunSteps over the
// run, or a step lost to rounding at its time): the flow is diverging, or
// maxCo is far too small.
struct TimeStepCollapse : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The speed of a step that the Courant number is taken of: its fastest fluid particle, where one with no
// other particle within the largest radius (spray in free flight) counts maxCo / maxIsolatedCo of its speed
// (at most all of it).
double courantSpeed(const ControlSettings& control, const StepReport& report);

class TimeControl {
  public:
    // `spacing` is l0 of the Courant number u dt / l0; `time`, `step` and
    // `deltaT` are where the run starts (a restart passes the saved ones).
    TimeControl(const ControlSettings& control, double spacing, double time, long step, double deltaT);

    bool finished() const;
    // The step to take from the current time, given courantSpeed of the last step;
    // throws TimeStepCollapse where the Courant limit makes it too small.
    double nextDeltaT(double maxSpeed);
    // The step nextDeltaT returned, halved, for a step taken again from its
    // start; an adjusted step carries on from the half.
    double halveStep();
    // Moves the clock by the step nextDeltaT (or halveStep) returned.
    void advance();
    // Whether the state reached by the last advance() is to be written.
    bool isWriteTime() const { return writeNow_; }

    double time() const { return time_; }
    long step() const { return step_; }
    double deltaT() const { return deltaT_; }
    // The step the last advance() took (deltaT, or shorter to land on a time).
    double stepTaken() const { return stepTaken_; }
    // Co = u dt / l0 of the last step.
    double courant() const { return courant_; }

  private:
    double nextWriteTime() const;

    ControlSettings control_;
    double spacing_;
    double time_;
    long step_;
    double deltaT_;         // the step size the controller carries on with
    double stepTaken_ = 0;  // the step nextDeltaT returned (shortened to hit a time)
    bool landsOnWrite_ = false;
    bool writeNow_ = false;
    double courant_ = 0;
};

}  // namespace mps
