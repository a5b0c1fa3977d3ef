// The pressure-history metric (metrics/PressureHistoryMetrics.hpp) on series
// made by hand: a run 10 % above its reference, sampled at other times.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "metrics/PressureHistoryMetrics.hpp"

using namespace mps::metrics;

namespace {

// p = scale * 1000 max(sin t, 0) (impacts: zero between them), at two locations, every dt to t = 4 s.
Series wave(double dt, double scale) {
    Series s;
    s.columns.resize(2);
    for (double t = 0; t <= 4; t += dt) {
        s.time.push_back(t);
        s.columns[0].push_back(scale * 1000 * std::max(std::sin(t), 0.0));
        s.columns[1].push_back(scale * 500 * std::max(std::sin(t), 0.0));
    }
    return s;
}

}  // namespace

TEST(PressureHistoryMetrics, MeasuresARunTenPerCentAboveItsReference) {
    const PressureHistoryDifference d = comparePressureHistories(wave(0.0013, 1.1), wave(0.01, 1));
    // The difference is 0.1 p; its RMS over the reference's peak is 0.1 RMS(max(sin t, 0)) over [0, 4]
    // (about 0.0525 with the part past pi at zero), the same at both locations.
    double sum = 0;
    int n = 0;
    for (double t = 0; t <= 4; t += 0.01, ++n) sum += std::pow(std::max(std::sin(t), 0.0), 2);
    EXPECT_NEAR(d.rms, 0.1 * std::sqrt(sum / n), 1e-4);
    EXPECT_NEAR(d.peakError, 0.1, 1e-4);
    EXPECT_GT(d.samples, 390);
}

TEST(PressureHistoryMetrics, IsZeroForTheSameHistoryAndRefusesOtherLocations) {
    const PressureHistoryDifference same = comparePressureHistories(wave(0.01, 1), wave(0.01, 1));
    EXPECT_EQ(same.rms, 0);
    EXPECT_EQ(same.peakError, 0);
    Series one = wave(0.01, 1);
    one.columns.pop_back();
    EXPECT_THROW(comparePressureHistories(one, wave(0.01, 1)), std::runtime_error);
    // A reference without pressure says nothing: NaN, not agreement; a dry location of it is left out.
    EXPECT_TRUE(std::isnan(comparePressureHistories(wave(0.01, 1), wave(0.01, 0)).rms));
    Series dry = wave(0.01, 1), run = wave(0.01, 1.1);
    for (double& p : dry.columns[1]) p = 0;
    for (double& p : run.columns[1]) p = 1e6;
    EXPECT_NEAR(comparePressureHistories(run, dry).peakError, 0.1, 1e-9);
}
