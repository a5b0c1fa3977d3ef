#include "PressureHistoryMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>


namespace mps::metrics {

namespace {

std::string probesOf(const Case& c) {
    for (const auto& f : c.control.functions)
        if (f.type == "probes") return f.name;
    throw std::runtime_error("the case has no probes function object to compare");
}

}  // namespace

PressureHistoryDifference comparePressureHistories(const Series& run, const Series& reference) {
    if (run.columns.size() != reference.columns.size() || reference.columns.empty())
        throw std::runtime_error("the runs' probes differ: " + std::to_string(run.columns.size()) + " and " +
                                 std::to_string(reference.columns.size()) + " locations");
    if (run.time.empty()) throw std::runtime_error("the run has no probe samples");
    PressureHistoryDifference worst;
    for (std::size_t k = 0; k < reference.columns.size(); ++k) {
        const std::vector<double>& p = run.columns[k];
        double sum = 0, peak = 0, runPeak = -INFINITY;
        int samples = 0;
        std::size_t j = 0;  // the run's first time at or after t: the reference's times ascend
        for (std::size_t row = 0; row < reference.time.size(); ++row) {
            const double t = reference.time[row];
            if (t < run.time.front() || t > run.time.back()) continue;
            while (run.time[j] < t) ++j;
            // At a time of the run its sample, so that a run against itself differs by nothing; linear between.
            const double at = run.time[j] == t ? p[j]
                                               : p[j - 1] + (p[j] - p[j - 1]) * (t - run.time[j - 1]) /
                                                                (run.time[j] - run.time[j - 1]);
            const double d = at - reference.columns[k][row];
            sum += d * d;
            peak = std::max(peak, reference.columns[k][row]);
            ++samples;
        }
        for (double p : run.columns[k]) runPeak = std::max(runPeak, p);
        if (samples == 0) throw std::runtime_error("the runs' probe times do not overlap");
        if (!(peak > 0)) continue;  // a location the reference's water never reached says nothing
        const PressureHistoryDifference d{std::sqrt(sum / samples) / peak, runPeak / peak - 1, samples};
        if (!(d.rms <= worst.rms)) worst.rms = d.rms;  // NaN (a run's NaN sample) wins: it is no agreement
        if (!(std::fabs(d.peakError) <= std::fabs(worst.peakError))) worst.peakError = d.peakError;
        worst.samples = samples;
    }
    if (worst.samples == 0) worst.rms = worst.peakError = NAN;  // no location saw pressure
    return worst;
}

PressureHistoryDifference comparePressureHistories(const CaseOutput& run, const CaseOutput& reference) {
    return comparePressureHistories(readSeries(run.dir, probesOf(run.c), "p"),
                                    readSeries(reference.dir, probesOf(reference.c), "p"));
}

}  // namespace mps::metrics
