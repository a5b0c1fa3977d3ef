#pragma once
// The statistics of a probe's per-step values over a window: their mean, the
// noise (standard deviation over mean), the range, the share of samples
// that are exactly 0 (a negative pressure clamped: the low half of the
// every-other-step flip of issue 11), and the swing from step to step (the
// RMS of the second difference over the mean: a few hundredths for a
// smooth pressure sampled every step, 2-5 where it flips every other step).

#include <vector>

namespace mps::metrics {

struct SampleStatistics {
    int samples = 0;
    double mean = 0, noise = 0;  // 0 where there are no samples
    double lowest = 0, highest = 0;
    double zeroFraction = 0;
    double swing = 0;  // 0 where there are fewer than three samples; like noise, NaN or infinite where the mean is 0
};

SampleStatistics sampleStatistics(const std::vector<double>& values);

}  // namespace mps::metrics
