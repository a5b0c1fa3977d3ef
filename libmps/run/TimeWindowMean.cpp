#include "TimeWindowMean.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

std::vector<double> TimeWindowMean::add(double time, const std::vector<double>& values) {
    samples_.push_back({last_, time, values});
    last_ = time;
    const double start = time - window_;
    while (samples_.size() > 1 && samples_.front().to <= start) samples_.pop_front();

    std::vector<double> means(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) {
        double sum = 0, weight = 0;
        for (const Sample& s : samples_) {
            const double w = s.to - std::max(s.from, start);
            if (w > 0 && std::isfinite(s.values[k])) {
                sum += w * s.values[k];
                weight += w;
            }
        }
        // No finite value with an interval in the window: the step's own value,
        // nan where dry, or the start's row, which stands for no interval.
        means[k] = weight > 0 ? sum / weight : values[k];
    }
    return means;
}

}  // namespace mps
