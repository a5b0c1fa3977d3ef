// A probe's values averaged over a time window, each step's value weighted
// by the part of its interval inside the window.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "run/TimeWindowMean.hpp"

using mps::TimeWindowMean;

TEST(TimeWindowMean, TheStartIsItsOwnMean) {
    TimeWindowMean mean(0.01, 0.0);
    EXPECT_EQ(mean.add(0.0, {5.0})[0], 5.0);
}

TEST(TimeWindowMean, EqualStepsGiveTheMeanOfTheLastOnes) {
    // Steps of 1 ms, window 4 ms: the mean of the last four values.
    TimeWindowMean mean(0.004, 0.0);
    std::vector<double> last;
    for (int k = 1; k <= 10; ++k) last = mean.add(0.001 * k, {double(k), 2.0 * k});
    EXPECT_NEAR(last[0], (7 + 8 + 9 + 10) / 4.0, 1e-12);
    EXPECT_NEAR(last[1], 2 * (7 + 8 + 9 + 10) / 4.0, 1e-12);
}

TEST(TimeWindowMean, EachValueWeighsAsMuchOfItsStepAsTheWindowHolds) {
    // Steps of 1, 2 and 1 ms; the window of 2.5 ms holds the last 1 ms and
    // 1.5 of the 2 ms before it.
    TimeWindowMean mean(0.0025, 0.0);
    mean.add(0.001, {10.0});
    mean.add(0.003, {20.0});
    const double got = mean.add(0.004, {40.0})[0];
    EXPECT_NEAR(got, (1.5 * 20.0 + 1.0 * 40.0) / 2.5, 1e-12);
}

TEST(TimeWindowMean, AWindowWithinOneStepIsThatStepsValue) {
    TimeWindowMean mean(1e-5, 0.0);
    mean.add(0.001, {3.0});
    EXPECT_NEAR(mean.add(0.002, {7.0})[0], 7.0, 1e-12);
}

TEST(TimeWindowMean, DryValuesAreLeftOut) {
    const double dry = std::numeric_limits<double>::quiet_NaN();
    TimeWindowMean mean(0.003, 0.0);
    mean.add(0.001, {4.0, dry});
    mean.add(0.002, {dry, dry});
    const auto got = mean.add(0.003, {8.0, dry});
    EXPECT_NEAR(got[0], 6.0, 1e-12);
    EXPECT_TRUE(std::isnan(got[1]));
}
