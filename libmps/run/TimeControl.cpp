#include "TimeControl.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mps {

namespace {
// As in OpenFOAM-style solvers: an adjusted step grows by at most 20 % a step.
constexpr double maxGrowth = 1.2;
// Times closer than this fraction of a step are the same time.
constexpr double timeTolerance = 1e-9;
// The end closer than this fraction of a step is reached. It is wider than
// timeTolerance because a fixed step's time adds up rounding, about 1.5e-9 of
// a step after 15,000 steps of 2e-4 s to 3 s, and the step that would cover
// the rest (3e-13 s) gives a pressure source of 1/dt^2: 4.7e5 m/s in the last
// state of a still tank. A thousandth covers a million steps' rounding.
constexpr double endTolerance = 1e-3;
}  // namespace

TimeControl::TimeControl(const ControlSettings& control, double spacing, double time, long step,
                         double deltaT)
    : control_(control), spacing_(spacing), time_(time), step_(step), deltaT_(deltaT) {}

bool TimeControl::finished() const { return time_ >= control_.endTime - endTolerance * deltaT_; }

// A fluid particle with no other particle within the largest radius (spray in
// free flight) moves ballistically: no operator of the step couples to it, so
// it needs no maxCo fraction of a spacing a step, only to meet a wall or the
// fluid before it crosses one: with maxIsolatedCo 1, one spacing a step, it has
// neighbours (2.1 l0 and more away) a step before it could. damBreak3D's spray
// that falls 4 m outside the tank held its step at a third (RESULTS.md, "the
// step held by spray").
double courantSpeed(const ControlSettings& control, const StepReport& report) {
    const double share = std::min(1.0, control.maxCo / control.maxIsolatedCo);
    return std::max(report.maxCoupledSpeed, share * report.maxFluidSpeed);
}

double TimeControl::nextWriteTime() const {
    const double interval = control_.writeInterval;
    const double k = std::floor((time_ - control_.startTime) / interval + timeTolerance);
    return control_.startTime + (k + 1) * interval;
}

double TimeControl::nextDeltaT(double maxSpeed) {
    if (control_.adjustTimeStep) {
        // The first step of a fresh run starts from deltaT; later ones may grow.
        double dt = std::min(step_ == 0 ? deltaT_ : deltaT_ * maxGrowth, control_.maxDeltaT);
        if (maxSpeed > 0) dt = std::min(dt, control_.maxCo * spacing_ / maxSpeed);
        const double smallest = std::max((control_.endTime - control_.startTime) / maxRunSteps,
                                         smallestRelativeStep * std::fabs(time_));
        if (dt < smallest) {
            std::ostringstream o;
            o << "the time step fell to " << dt << " s (maxCo " << control_.maxCo << " at a fluid speed of "
              << maxSpeed << " m/s), below " << smallest << " s, with which the run would not end";
            throw TimeStepCollapse(o.str());
        }
        deltaT_ = dt;
    }
    double dt = deltaT_;
    landsOnWrite_ = false;
    if (control_.writeByRunTime && control_.adjustTimeStep) {
        // Spread the steps up to the next write time evenly so that one lands on it.
        const double toWrite = nextWriteTime() - time_;
        if (toWrite < dt * (1 + timeTolerance)) {
            dt = toWrite;
            landsOnWrite_ = true;
        } else if (toWrite < 2 * dt) {
            dt = 0.5 * toWrite;
        }
    }
    // The end within endTolerance of a step away is reached by that step itself,
    // so that a run stopped there and resumed takes the same steps as one that
    // goes on. An end between one and two steps away is reached in two equal
    // steps: no step is shorter than half of deltaT, whose pressure source
    // (1/dt^2) would throw the particles. An end two steps away within
    // rounding is two whole steps away, so that a run stopped there takes the
    // steps that a run going on past it takes.
    const double toEnd = control_.endTime - time_;
    if (toEnd < dt * (1 - endTolerance))
        dt = toEnd;
    else if (toEnd > dt * (1 + endTolerance) && toEnd < 2 * dt * (1 - endTolerance))
        dt = 0.5 * toEnd;
    stepTaken_ = dt;
    courant_ = maxSpeed * dt / spacing_;
    return dt;
}

double TimeControl::halveStep() {
    stepTaken_ *= 0.5;
    courant_ *= 0.5;
    landsOnWrite_ = false;  // the half falls short of the write time; a later step lands on it
    if (control_.adjustTimeStep) deltaT_ = stepTaken_;
    return stepTaken_;
}

void TimeControl::advance() {
    const double before = time_;
    const double writeAt = nextWriteTime();
    time_ = landsOnWrite_ ? writeAt : time_ + stepTaken_;
    // Times within rounding of a write time or the end are those times.
    if (control_.writeByRunTime && std::fabs(time_ - writeAt) <= timeTolerance * stepTaken_) time_ = writeAt;
    if (std::fabs(time_ - control_.endTime) <= endTolerance * stepTaken_) time_ = control_.endTime;
    ++step_;
    if (control_.writeByRunTime)
        writeNow_ = landsOnWrite_ || (before < writeAt - timeTolerance * stepTaken_ &&
                                      time_ >= writeAt - timeTolerance * stepTaken_);
    else
        writeNow_ = step_ % static_cast<long>(control_.writeInterval) == 0;
    writeNow_ = writeNow_ || finished();
}

}  // namespace mps
