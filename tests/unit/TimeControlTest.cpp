// The clock: fixed and adjusted steps, write times and the end time.

#include <gtest/gtest.h>

#include <vector>

#include "io/TimeName.hpp"
#include "run/TimeControl.hpp"

using mps::ControlSettings;
using mps::TimeControl;

namespace {

// Runs the clock to the end at a constant speed; returns the write times.
std::vector<double> writeTimes(const ControlSettings& c, double speed, std::vector<double>* steps = nullptr) {
    TimeControl clock(c, 0.01, c.startTime, 0, c.deltaT);
    std::vector<double> times;
    while (!clock.finished()) {
        double dt = clock.nextDeltaT(speed);
        if (steps) steps->push_back(dt);
        clock.advance();
        if (clock.isWriteTime()) times.push_back(clock.time());
    }
    return times;
}

}  // namespace

TEST(TimeControl, FixedStepWritesEveryNSteps) {
    ControlSettings c;
    c.endTime = 0.1;
    c.deltaT = 0.01;
    c.writeInterval = 3;
    auto times = writeTimes(c, 0);
    ASSERT_EQ(times.size(), 4u);  // steps 3, 6, 9 and the end (step 10)
    EXPECT_NEAR(times[0], 0.03, 1e-12);
    EXPECT_NEAR(times[2], 0.09, 1e-12);
    EXPECT_EQ(times[3], 0.1);
}

TEST(TimeControl, AdjustedStepLandsOnWriteTimes) {
    ControlSettings c;
    c.endTime = 0.5;
    c.deltaT = 0.003;
    c.adjustTimeStep = true;
    c.maxCo = 0.5;
    c.writeByRunTime = true;
    c.writeInterval = 0.1;
    std::vector<double> steps;
    auto times = writeTimes(c, 1.0, &steps);  // Co limit: 0.5 * 0.01 / 1 = 0.005
    ASSERT_EQ(times.size(), 5u);
    for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(times[k], 0.1 * (k + 1));
    EXPECT_EQ(times.back(), 0.5);
    for (double dt : steps) EXPECT_LE(dt, 0.005 * (1 + 1e-12));
    EXPECT_EQ(steps[0], 0.003);                 // the first step is deltaT
    EXPECT_NEAR(steps[1], 0.003 * 1.2, 1e-15);  // then growth is limited to 20 % a step
}

TEST(TimeControl, MaxDeltaTCapsTheStep) {
    ControlSettings c;
    c.endTime = 0.01;
    c.deltaT = 0.001;
    c.adjustTimeStep = true;
    c.maxDeltaT = 0.002;
    c.writeInterval = 1000;
    std::vector<double> steps;
    writeTimes(c, 0.0, &steps);
    for (double dt : steps) EXPECT_LE(dt, 0.002);
    EXPECT_EQ(steps.back() <= 0.002, true);
}

TEST(TimeControl, CourantNumberOfTheStep) {
    ControlSettings c;
    c.endTime = 1;
    c.deltaT = 0.001;
    c.writeInterval = 10;
    TimeControl clock(c, 0.01, 0, 0, c.deltaT);
    clock.nextDeltaT(2.0);
    EXPECT_DOUBLE_EQ(clock.courant(), 2.0 * 0.001 / 0.01);
}

TEST(TimeControl, ALongFixedStepRunEndsOnItsLastStep) {
    // 15,000 steps of 2e-4 s add up to 3 s less 3e-13 s of rounding: that is
    // the end, not a step of 3e-13 s (whose pressure source, 1/dt^2, threw a
    // still tank's particles at 4.7e5 m/s in its last state).
    ControlSettings c;
    c.endTime = 3;
    c.deltaT = 2e-4;
    c.writeInterval = 100000;
    std::vector<double> steps;
    auto times = writeTimes(c, 0, &steps);
    EXPECT_EQ(steps.size(), 15000u);
    for (double dt : steps) ASSERT_EQ(dt, 2e-4);
    ASSERT_EQ(times.size(), 1u);
    EXPECT_EQ(times.back(), 3.0);
}

TEST(TimeControl, AnEndBetweenStepsIsReachedInTwoEqualSteps) {
    for (bool adjust : {false, true}) {
        ControlSettings c;
        c.endTime = 0.30001;  // 1500.05 steps of 2e-4 s
        c.deltaT = 2e-4;
        c.adjustTimeStep = adjust;
        c.maxCo = 1;
        c.maxDeltaT = 2e-4;
        c.writeInterval = 100000;
        std::vector<double> steps;
        auto times = writeTimes(c, 0.1, &steps);
        EXPECT_EQ(times.back(), 0.30001) << "adjustTimeStep " << adjust;
        for (double dt : steps) EXPECT_GE(dt, 1e-4) << "adjustTimeStep " << adjust;
        ASSERT_GE(steps.size(), 2u);
        EXPECT_NEAR(steps[steps.size() - 1], 1.05e-4, 1e-12);
        EXPECT_NEAR(steps[steps.size() - 2], 1.05e-4, 1e-12);
    }
}

// Issue 12, finding 2: a Courant limit that makes the step too small for the
// run to end (maxCo far too small, or a flow going off) throws, rather than
// crawling for ever.
TEST(TimeControl, AStepTooSmallForTheRunToEndThrows) {
    ControlSettings c;
    c.endTime = 1;
    c.deltaT = 1e-4;
    c.adjustTimeStep = true;
    c.maxCo = 0.2;
    c.writeInterval = 100;
    TimeControl clock(c, 0.01, 0, 0, c.deltaT);
    EXPECT_DOUBLE_EQ(clock.nextDeltaT(2), 1e-4);  // deltaT, below 0.2 * 0.01 / 2
    clock.advance();
    EXPECT_NO_THROW(clock.nextDeltaT(1e3));  // 2e-6 s: 5e5 steps would be left, allowed
    // 0.2 * 0.01 / 3e6 = 6.7e-10 s, below 1 s / 1e9 steps.
    EXPECT_THROW(clock.nextDeltaT(3e6), mps::TimeStepCollapse);
}

// A fixed step's time adds up rounding: 18 steps of 5e-4 s end a rounding
// short of 0.009 s, so 0.01 s is a rounding less than two steps away. Those
// two are whole steps, as a run going on past 0.01 s takes them, not halves
// of what is left: a run stopped at its end then writes the state the run
// that goes on has there.
TEST(TimeControl, AnEndTwoStepsAwayWithinRoundingIsTwoWholeSteps) {
    ControlSettings c;
    c.endTime = 0.01;
    c.deltaT = 5e-4;
    std::vector<double> steps;
    writeTimes(c, 0, &steps);
    ASSERT_EQ(steps.size(), 20u);
    for (double dt : steps) EXPECT_EQ(dt, 5e-4);
}

// Folder and file names: the shortest form in 10 significant digits, so that
// a fixed step's rounding (6.96209999999 after 46,414 steps of 1.5e-4 s) does
// not show in the name of a restart's postProcessing folder.
TEST(TimeName, IsShortAndLeavesOutAFixedStepsRounding) {
    EXPECT_EQ(mps::timeName(0), "0");
    EXPECT_EQ(mps::timeName(0.05), "0.05");
    EXPECT_EQ(mps::timeName(1.25e-5), "1.25e-05");
    EXPECT_EQ(mps::timeName(6.96209999999), "6.9621");
    EXPECT_EQ(mps::timeName(3.2106), "3.2106");
}

// Spray in free flight (a fluid particle without a neighbour) is held to maxIsolatedCo instead of maxCo:
// damBreak3D's drops falling outside the tank held its step at a third.
TEST(TimeControl, TheCourantSpeedCountsSprayAtItsShare) {
    ControlSettings c;
    c.maxCo = 0.2;
    c.maxIsolatedCo = 1;
    mps::StepReport r;
    r.maxFluidSpeed = 9;                             // a drop with no neighbour
    r.maxCoupledSpeed = 1;                           // the flow
    EXPECT_DOUBLE_EQ(mps::courantSpeed(c, r), 1.8);  // the drop at 0.2 of its speed: one spacing a step
    r.maxCoupledSpeed = 2;
    EXPECT_DOUBLE_EQ(mps::courantSpeed(c, r), 2);
    c.maxIsolatedCo = 0.1;  // at or below maxCo: held to maxCo as all others
    EXPECT_DOUBLE_EQ(mps::courantSpeed(c, r), 9);
    c.maxIsolatedCo = 1;
    r.maxFluidSpeed = r.maxCoupledSpeed = 3;  // no spray: the fluid's fastest
    EXPECT_DOUBLE_EQ(mps::courantSpeed(c, r), 3);
}
