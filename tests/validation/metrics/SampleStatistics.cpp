#include "SampleStatistics.hpp"

#include <algorithm>
#include <cmath>

namespace mps::metrics {

SampleStatistics sampleStatistics(const std::vector<double>& values) {
    SampleStatistics s;
    double sum = 0, squares = 0;
    int zeros = 0;
    s.lowest = INFINITY;
    s.highest = -INFINITY;
    for (const double v : values) {
        sum += v;
        squares += v * v;
        zeros += v == 0;
        s.lowest = std::min(s.lowest, v);
        s.highest = std::max(s.highest, v);
    }
    s.samples = static_cast<int>(values.size());
    if (s.samples > 0) {
        s.mean = sum / s.samples;
        s.noise = std::sqrt(std::max(0.0, squares / s.samples - s.mean * s.mean)) / s.mean;
        s.zeroFraction = static_cast<double>(zeros) / s.samples;
    }
    double second = 0;
    for (std::size_t i = 1; i + 1 < values.size(); ++i)
        second += std::pow(values[i + 1] - 2 * values[i] + values[i - 1], 2);
    if (values.size() >= 3) s.swing = std::sqrt(second / (values.size() - 2)) / s.mean;
    return s;
}

}  // namespace mps::metrics
