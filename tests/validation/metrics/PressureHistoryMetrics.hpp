#pragma once
// How far one run's pressure history is from another's of the same case:
// the sloshing tank's wall probes in single precision against double
// (issue 10's "P history, single against double"), or any run against a
// reference run made with other settings.

#include "CaseOutput.hpp"

namespace mps::metrics {

struct PressureHistoryDifference {
    double rms = 0;        // RMS of run - reference over the reference's times, over the reference's peak
    double peakError = 0;  // the run's largest pressure over the reference's, less 1
    int samples = 0;       // the reference's samples compared
};

// The worst over the locations of the two series (the same number of them)
// where the reference has pressure: the run is taken at the reference's
// times within its own range (linear between its samples). NaN where no
// location of the reference has pressure; an error where the locations
// differ or the times do not overlap.
PressureHistoryDifference comparePressureHistories(const Series& run, const Series& reference);

// The same for two run folders, by the first probes function object of the case.
PressureHistoryDifference comparePressureHistories(const CaseOutput& run, const CaseOutput& reference);

}  // namespace mps::metrics
