// The per-step statistics (metrics/SampleStatistics.hpp) on series made by
// hand: a smooth hump sampled every step, and the same flipping every other
// step between 0 and twice its value, as issue 11's clamped pressure does.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "metrics/SampleStatistics.hpp"

using namespace mps::metrics;

namespace {

// 1000 + 200 sin(t), every 1.5e-4 s over 1 s: the hump of a wall pressure.
std::vector<double> hump() {
    std::vector<double> p;
    for (int i = 0; i < 6667; ++i) p.push_back(1000 + 200 * std::sin(1.5e-4 * i));
    return p;
}

}  // namespace

TEST(SampleStatistics, ASmoothPressureHasNoZeroSamplesAndAlmostNoSwing) {
    const SampleStatistics s = sampleStatistics(hump());
    EXPECT_EQ(s.samples, 6667);
    EXPECT_EQ(s.zeroFraction, 0);
    EXPECT_LT(s.swing, 1e-6);  // 200 (1.5e-4)^2 over ~1100
    EXPECT_NEAR(s.mean, 1000 + 200 * (1 - std::cos(1.0)), 0.1);
    EXPECT_GT(s.noise, 0.04);
    EXPECT_LT(s.noise, 0.07);
}

TEST(SampleStatistics, AFlipEveryOtherStepShowsInTheZerosAndTheSwing) {
    std::vector<double> p = hump();
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = i % 2 ? 2 * p[i] : 0;
    const SampleStatistics s = sampleStatistics(p);
    EXPECT_NEAR(s.zeroFraction, 0.5, 1e-3);
    // The second difference is +-4 p_i: its RMS over the mean (p_i) is 4, give or take the hump's slope.
    EXPECT_NEAR(s.swing, 4, 0.05);
    EXPECT_NEAR(s.noise, 1, 0.01);
}

TEST(SampleStatistics, FewerThanThreeSamplesHaveNoSwing) {
    EXPECT_EQ(sampleStatistics({1000, 0}).swing, 0);
    EXPECT_EQ(sampleStatistics({}).samples, 0);
}
