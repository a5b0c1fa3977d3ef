#pragma once
// The named errors of a finished run against its case's reference, as the
// run-time-against-error driver (tests/benchmarks/runTimeVsError) records
// them: the same functions the validation tests assert on.
//   hydrostatic  pressureError (largest |mean/expected - 1| over the probes),
//                pressureNoise (largest std/mean), zeroSamples (largest fraction of samples exactly 0),
//                spuriousSpeed (m/s) and spuriousSpeedRatio (over sqrt(g h)), fluidOutside
//   damBreak2D   frontRMS, frontRMSDelayed, frontDelay, heightRMS, heightRMSDelayed
//   spheric2     p1PeakError, p1MeanError (relative), p1ImpactDelay (s), h2RMS, h4RMS (m)
//   longRun      steps, fluidLost, densityFirst/Last (mean n*/n0 of the fluid), interiorDensityFirst/
//                Lowest/Last (of the fluid not on the surface), largestFluidSpeed (m/s)
//   freeSloshing frequencyError (of the first mode, against linear theory), amplitudeKept (its last
//                period's swing over the first's, up to five periods)
//   pressureHistory  against a reference run of the same case (single against double, say):
//                pressureHistoryRMS (of the difference over the reference's peak), pressurePeakError
//                (the largest pressure, relative), the worst of the first probes' locations
//   pressureFlip issue 11's flip, on probes sampled every step (no window), after pressureFlipFrom:
//                zeroSamples (largest fraction exactly 0), pressureSwing (largest RMS second difference
//                over the mean), pressureNoise (largest std/mean), lowestMean (Pa), over the first
//                probes' locations

#include <string>
#include <utility>
#include <vector>

#include "CaseOutput.hpp"
#include "SampleStatistics.hpp"

namespace mps::metrics {

using NamedValues = std::vector<std::pair<std::string, double>>;

// `kind` is one of the seven above; another is an error listing them. pressureHistory needs the
// reference run, the others none.
NamedValues caseMetrics(const std::string& kind, const CaseOutput& run, const CaseOutput* reference = nullptr);

// The settling time of the still-water statistics, s.
constexpr double hydrostaticSettling = 0.1;

// The resonant tank's build-up, before which pressureFlip takes no sample, s: the flip starts with the
// sloshing, after ~0.25 s at l0 = 0.01 m (tests/benchmarks/RESULTS.md).
constexpr double pressureFlipFrom = 0.5;

// pressureFlip's statistics: those of each location of the run's first probes (sampled every step; a window is an
// error) over (pressureFlipFrom, end], the worst of them (the fewest samples, the largest zero fraction, swing and
// noise, the lowest mean; NaN where a location's is NaN: dry, or a mean of 0).
SampleStatistics pressureFlipStatistics(const CaseOutput& run);

}  // namespace mps::metrics
