#include "TimeWindowMean.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mps {

std::vector<double> TimeWindowMean::add(double time, const std::vector<double>& values) {
    samples_.push_back({last_, time, values});
    last_ = time;
    const double start = time - window_;
    while (samples_.size() > 1 && samples_.front().to <= start) samples_.pop_front();

    std::vector<double> means(values.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < values.size(); ++k) {
        double sum = 0, weight = 0;
        for (const Sample& s : samples_) {
            const double w = s.to - std::max(s.from, start);
            if (w > 0 && std::isfinite(s.values[k])) {
                sum += w * s.values[k];
                weight += w;
            }
        }
        // The run's first row (at its start time) stands for no interval: its own value.
        means[k] = weight > 0 ? sum / weight : values[k];
    }
    return means;
}

}  // namespace mps
