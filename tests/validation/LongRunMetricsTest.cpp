// The long-run metric (metrics/LongRunMetrics.hpp) on two states made by hand:
// lost particles, the mean n*/n0 of the fluid and of its interior; and what
// the metrics say of a run folder that kept no states or no log.

#include <gtest/gtest.h>

#include <cmath>

#include "metrics/DamBreak2DMetrics.hpp"
#include "metrics/LongRunMetrics.hpp"

using namespace mps;
using namespace mps::metrics;

namespace {

RestartState state(long step, const std::vector<double>& n, const std::vector<int>& surface) {
    RestartState s;
    s.step = step;
    s.particles.add(0, 0, 0, ParticleType::Wall, -1);
    for (std::size_t i = 0; i < n.size(); ++i) s.particles.add(0, 0, 0, ParticleType::Fluid, -1);
    s.particles.n.assign(1, 0.5);  // the wall's n is not the fluid's
    s.particles.n.insert(s.particles.n.end(), n.begin(), n.end());
    s.particles.surface.assign(1, 1);
    s.particles.surface.insert(s.particles.surface.end(), surface.begin(), surface.end());
    return s;
}

}  // namespace

TEST(LongRunMetrics, CountsTheLostFluidAndTheDriftOfItsDensity) {
    CaseOutput run;
    run.states.push_back(state(0, {1, 1, 0.9, 1}, {0, 0, 1, 0}));
    run.states.push_back(state(500, {0.94, 0.96, 0.99}, {0, 0, 0}));
    run.states.push_back(state(1000, {0.98, 0.96, 0.8}, {0, 0, 1}));
    const LongRun r = measureLongRun(run);
    EXPECT_EQ(r.first.count - r.last.count, 1);
    EXPECT_DOUBLE_EQ(r.first.mean, 0.975);
    EXPECT_DOUBLE_EQ(r.last.mean, (0.98 + 0.96 + 0.8) / 3);
    EXPECT_DOUBLE_EQ(r.first.interior, 1);
    EXPECT_DOUBLE_EQ(r.interiorLowest, (0.94 + 0.96 + 0.99) / 3);  // in the middle of the run
    EXPECT_DOUBLE_EQ(r.last.interior, 0.97);
    EXPECT_EQ(r.steps, 1000);
    run.states.resize(1);
    EXPECT_THROW(measureLongRun(run), std::runtime_error);
}

// A case folder copied back without its restart states or its log (the first
// GPU runs of issue 10 were) has no front and no speed: an error and NaN, not
// the zeros that read as a perfect result.
TEST(CaseMetrics, ARunWithoutStatesOrStepsHasNoFrontAndNoSpeed) {
    CaseOutput run;
    run.dir = "some/damBreak2D";
    run.states.push_back(state(0, {1, 1}, {0, 0}));
    EXPECT_THROW(compareWithMartinMoyce(run), std::runtime_error);
    EXPECT_TRUE(std::isnan(largestFluidSpeed("")));
    EXPECT_TRUE(std::isnan(largestFluidSpeed("Time = 0\n\nEnd\n")));
    EXPECT_DOUBLE_EQ(largestFluidSpeed("Co = 0.1  (max fluid speed 0.5 m/s)\nCo = 0.2  (max fluid speed 0.25 m/s)\n"), 0.5);
}
