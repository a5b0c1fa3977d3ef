#pragma once
// A free first-mode sloshing wave in a rectangular tank (issue 13): its
// frequency against linear theory, omega_1 = sqrt(g k tanh(k h)), k = pi / L
// (../shared/validation/analytic_sloshing_natural_frequencies.csv), and how
// much of its swing it keeps, from a run with an elevation function object
// `alongTank` whose locations are the middles of N equal parts of the tank's
// length: the first mode's amplitude is their projection
// a1(t) = (2 / L) sum_i eta_i cos(pi x_i / L) L / N.

#include <vector>

#include "CaseOutput.hpp"

namespace mps::metrics {

struct FreeSloshing {
    double length = 0;      // L, the inner length of the case's container, m
    double depth = 0;       // h, the generated fluid's area (2D) or volume (3D) over the floor, m
    double omegaLinear = 0; // omega_1, rad/s
    double omega = 0;       // 2 pi over the mean time between the upward crossings of a1, rad/s
    std::vector<double> swings;  // half of max - min of a1 in each full period 2 pi / omega_1, m
    double kept = 0;        // the last full period's swing (at most the fifth) over the first's
};

FreeSloshing measureFreeSloshing(const CaseOutput& run);

}  // namespace mps::metrics
