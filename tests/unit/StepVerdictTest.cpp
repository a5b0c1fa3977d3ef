// The time loop's judgement of a step (run/StepVerdict.hpp): what is taken
// again at half the step, what stops the run, and what is kept.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "TestCase.hpp"
#include "case/Case.hpp"
#include "run/StepVerdict.hpp"

using namespace mps;

namespace {

Case smallCase() { return readCase(test::writeCase("verdict", test::smallCase2D())); }

StepReport solved(double speed, double residual) {
    StepReport r;
    r.maxFluidSpeed = speed;
    r.pressure.solved = true;
    r.pressure.initialResidual = 1;
    r.pressure.finalResidual = residual;
    return r;
}

}  // namespace

TEST(StepVerdict, AGoodStepIsKept) {
    const Case c = smallCase();
    EXPECT_TRUE(judgeStep(c, solved(0.5, 0.5 * c.pressureSolver.tolerance), 0.4).keep);
}

TEST(StepVerdict, AParticleOrResidualThatIsNotFiniteIsFatal) {
    const Case c = smallCase();
    StepReport bad = solved(0.5, 0);
    bad.badParticle = 7;
    StepVerdict v = judgeStep(c, bad, 0.4);
    EXPECT_FALSE(v.keep);
    EXPECT_TRUE(v.fatal);
    v = judgeStep(c, solved(0.5, std::numeric_limits<double>::quiet_NaN()), 0.4);
    EXPECT_TRUE(v.fatal);
    EXPECT_EQ(v.reason, "the pressure equation's residual is not finite");
}

// A fluid particle outside the domain is taken out, not retried; with lostParticles stop it is fatal.
TEST(StepVerdict, ALostFluidParticleIsFatalOnlyWithLostParticlesStop) {
    Case c = smallCase();
    StepReport lost = solved(0.5, 0);
    lost.lostParticle = 12;
    EXPECT_TRUE(judgeStep(c, lost, 0.4).keep);
    c.control.removeLostParticles = false;
    const StepVerdict v = judgeStep(c, lost, 0.4);
    EXPECT_TRUE(v.fatal);
    EXPECT_EQ(v.reason, "a fluid particle left the domain (lostParticles stop)");
}

// The finding of issue 12: Co went from 0.6 to 58 in one step without a word.
TEST(StepVerdict, AJumpInSpeedIsSuspectAboveTheWaveSpeedOfTheParticles) {
    Case c = smallCase();
    c.physics.g = {0, -9.81, 0};
    const double wave = std::sqrt(9.81 * c.particles.spacing);  // 0.31 m/s at l0 = 0.01 m
    StepVerdict v = judgeStep(c, solved(58, 0), 0.6);
    EXPECT_FALSE(v.keep);
    EXPECT_FALSE(v.fatal);
    EXPECT_EQ(v.reason, "the largest fluid speed jumped to 58 m/s, more than 10 times 0.6 m/s");
    EXPECT_TRUE(judgeStep(c, solved(5.9, 0), 0.6).keep);
    // From rest, the reference is the wave speed, not 0.
    EXPECT_TRUE(judgeStep(c, solved(9 * wave, 0), 0).keep);
    EXPECT_FALSE(judgeStep(c, solved(11 * wave, 0), 0).keep);
    c.control.maxSpeedJump = 0;  // off
    EXPECT_TRUE(judgeStep(c, solved(58, 0), 0.6).keep);
}

TEST(StepVerdict, ASolveThatStopsFarAboveItsTargetIsSuspect) {
    Case c = smallCase();
    const double tolerance = c.pressureSolver.tolerance;
    EXPECT_TRUE(judgeStep(c, solved(0.1, 90 * tolerance), 0.1).keep);  // maxIter reached near it: a warning only
    StepVerdict v = judgeStep(c, solved(0.1, 200 * tolerance), 0.1);
    EXPECT_FALSE(v.keep);
    EXPECT_FALSE(v.fatal);
    c.pressureSolver.relTol = 0.01;  // the target is then 1 % of the initial residual, 1
    EXPECT_TRUE(judgeStep(c, solved(0.1, 0.5), 0.1).keep);
}
