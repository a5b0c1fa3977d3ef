#pragma once
// A probe's values averaged over the last `window` seconds of the run, as a
// gauge of finite response time reads them: each step's value stands for
// the interval since the step before, and the mean weights each by how much
// of it lies in the window. Values that are nan (a dry probe) are left out;
// with none left the mean is nan. A sample at the start time itself stands
// for no interval and is its own mean.

#include <deque>
#include <vector>

namespace mps {

class TimeWindowMean {
  public:
    // `startTime`: where the run starts, the beginning of the first interval.
    TimeWindowMean(double window, double startTime) : window_(window), last_(startTime) {}

    // Adds the values sampled at `time` (later than the last) and returns
    // their means over (time - window, time].
    std::vector<double> add(double time, const std::vector<double>& values);

  private:
    struct Sample {
        double from, to;  // the interval it stands for
        std::vector<double> values;
    };
    double window_;
    double last_;  // the time of the last sample
    std::deque<Sample> samples_;
};

}  // namespace mps
