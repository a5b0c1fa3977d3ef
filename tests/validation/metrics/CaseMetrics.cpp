#include "CaseMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "DamBreak2DMetrics.hpp"
#include "FreeSloshingMetrics.hpp"
#include "HydrostaticMetrics.hpp"
#include "LongRunMetrics.hpp"
#include "PressureHistoryMetrics.hpp"
#include "SphericTest2Metrics.hpp"

namespace mps::metrics {

SampleStatistics pressureFlipStatistics(const CaseOutput& run) {
    const FunctionObjectSettings& probes = firstFunctionObject(run.c, "probes");
    if (probes.window > 0)
        throw std::invalid_argument(probes.name + " averages over a window: pressureFlip needs every step's sample");
    const Series p = readSeries(run.dir, probes.name, "p");
    if (p.columns.empty()) throw std::runtime_error(probes.name + ": no probe locations in its file");
    SampleStatistics worst;
    worst.samples = std::numeric_limits<int>::max();
    worst.mean = INFINITY;
    const auto worse = [](double& kept, double value, bool larger) {  // a NaN, once kept, stays
        if (std::isnan(value) || (larger ? value > kept : value < kept)) kept = value;
    };
    for (std::size_t column = 0; column < p.columns.size(); ++column) {
        const SampleStatistics s =
            sampleStatistics(samplesWithin(p, column, pressureFlipFrom, std::numeric_limits<double>::infinity()));
        if (s.samples < 3)
            throw std::runtime_error(probes.name + ": fewer than 3 samples after " + std::to_string(pressureFlipFrom) +
                                     " s");
        worst.samples = std::min(worst.samples, s.samples);
        worse(worst.zeroFraction, s.zeroFraction, true);
        worse(worst.swing, s.swing, true);
        worse(worst.noise, s.noise, true);
        worse(worst.mean, s.mean, false);
    }
    return worst;
}

NamedValues caseMetrics(const std::string& kind, const CaseOutput& run, const CaseOutput* reference) {
    if (reference != nullptr && kind != "pressureHistory")
        throw std::invalid_argument(kind + " compares with its case's own reference: it takes no reference run");
    if (kind == "hydrostatic") {
        const Hydrostatic h = compareWithHydrostatic(run, firstFunctionObject(run.c, "probes").name, hydrostaticSettling);
        double error = 0, noise = 0, zeros = 0;
        for (const ProbeStatistics& p : h.probes) {
            error = std::max(error, std::fabs(p.mean / p.expected - 1));
            noise = std::max(noise, p.noise);
            zeros = std::max(zeros, p.zeroFraction);
        }
        if (h.samples == 0) error = noise = NAN;
        return {{"pressureError", error},
                {"pressureNoise", noise},
                {"zeroSamples", zeros},
                {"spuriousSpeed", h.largestSpeed},
                {"spuriousSpeedRatio", h.largestSpeed / h.waveSpeed},
                {"fluidOutside", static_cast<double>(h.outside)}};
    }
    if (kind == "damBreak2D") {
        const MartinMoyce m = compareWithMartinMoyce(run);
        return {{"frontRMS", m.frontRaw.rms},
                {"frontRMSDelayed", m.frontFit.rms},
                {"frontDelay", m.frontFit.shift},
                {"heightRMS", m.heightRaw.rms},
                {"heightRMSDelayed", m.heightFit.rms}};
    }
    if (kind == "spheric2") {
        const SphericTest2 s = compareWithSphericTest2(run);
        return {{"p1PeakError", s.p1.peak / s.p1Measured.peak - 1},
                {"p1MeanError", s.p1.mean / s.p1Measured.mean - 1},
                {"p1ImpactDelay", s.p1.impact - s.p1Measured.impact},
                {"h2RMS", s.h2.rms},
                {"h4RMS", s.h4.rms}};
    }
    if (kind == "longRun") {
        const LongRun l = measureLongRun(run);
        return {{"steps", l.steps},
                {"fluidLost", l.first.count - l.last.count},
                {"densityFirst", l.first.mean},
                {"densityLast", l.last.mean},
                {"interiorDensityFirst", l.first.interior},
                {"interiorDensityLowest", l.interiorLowest},
                {"interiorDensityLast", l.last.interior},
                {"largestFluidSpeed", largestFluidSpeed(run.log)}};
    }
    if (kind == "freeSloshing") {
        const FreeSloshing f = measureFreeSloshing(run);
        // amplitudeLost, 1 - kept: the swing's loss as an error (lower is better), for runTimeVsError's plots.
        return {{"frequencyError", f.omega / f.omegaLinear - 1}, {"amplitudeKept", f.kept}, {"amplitudeLost", 1 - f.kept}};
    }
    if (kind == "pressureHistory") {
        if (reference == nullptr) throw std::invalid_argument("pressureHistory compares with a reference run: name its folder");
        const PressureHistoryDifference d = comparePressureHistories(run, *reference);
        return {{"pressureHistoryRMS", d.rms}, {"pressurePeakError", d.peakError}};
    }
    if (kind == "pressureFlip") {
        const SampleStatistics worst = pressureFlipStatistics(run);
        return {{"zeroSamples", worst.zeroFraction},
                {"pressureSwing", worst.swing},
                {"pressureNoise", worst.noise},
                {"lowestMean", worst.mean}};
    }
    throw std::invalid_argument(
        "unknown metrics '" + kind +
        "'; valid: hydrostatic damBreak2D spheric2 longRun freeSloshing pressureHistory pressureFlip");
}

}  // namespace mps::metrics
