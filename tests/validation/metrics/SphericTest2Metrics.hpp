#pragma once
// SPHERIC Test 2 (Kleefsman et al. 2005, the MARIN dam break onto a box):
// the pressure at P1 on the box face (its peak, the first time above
// 1000 Pa, and its mean over the 0.2 s after that) and the water heights H2
// (x = 0.992 m) and H4 (x = 2.638 m, in the reservoir) against the measured
// records of tests/validation/data.

#include "CaseOutput.hpp"
#include "Curves.hpp"

namespace mps::metrics {

struct PressureImpact {
    double peak = 0;    // Pa
    double impact = 0;  // the first time above 1000 Pa, s (nan where never)
    double mean = 0;    // over [impact, impact + 0.2 s], Pa (nan where the record ends before)
};

// An impact in a pressure record; dry samples (nan) count as 0.
PressureImpact impactOf(const Curve& pressure);

struct SphericTest2 {
    PressureImpact p1, p1Measured;
    CurveError h2, h4;  // m, against the measured heights every 0.01 s up to the end of the run
};

// The case's probe and elevation locations nearest P1 (0.8245 0.5 0.021),
// H2 and H4 (within 0.02 m; else an error naming the missing one).
SphericTest2 compareWithSphericTest2(const CaseOutput& run);

}  // namespace mps::metrics
