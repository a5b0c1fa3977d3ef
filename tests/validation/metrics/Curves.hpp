#pragma once
// Measured and simulated curves: the reference tables of
// tests/validation/data, and the error of a simulated curve against them.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mps::metrics {

using Curve = std::vector<std::pair<double, double>>;  // (x, y), x ascending

// The folder of the reference tables (tests/validation/data).
std::filesystem::path validationDataDir();

// A CSV of that folder (comment lines start with #, one header line): the
// columns named `x` and `y` of its header, or the first two where empty.
Curve readValidationTable(const std::string& file, const std::string& x = "", const std::string& y = "");

// y at x, linear between the points (a point's own y at its x), the end values beyond them.
double interpolate(const Curve& curve, double x);

struct CurveError {
    double rms = 0;  // root mean square of simulated - measured at the measured abscissae
    int points = 0;
    double shift = 0;  // the simulation compared at x - shift
};

// Compares simulated with measured points 0 < x <= xMax, at x - shift, for
// points where x - shift lies in the simulated range.
CurveError compareCurves(const Curve& simulated, const Curve& measured, double xMax, double shift);

// The shift in [0, maxShift] (steps of 0.01) that gives the smallest RMS.
CurveError bestShift(const Curve& simulated, const Curve& measured, double xMax, double maxShift);

}  // namespace mps::metrics
