#pragma once
// A 2D column collapse against Martin & Moyce (1952), n^2 = 2 (a column of
// width a and height 2a): the surge front Z = z/a against T = t sqrt(2g/a)
// (Table 2) and the residual column height H = eta/(2a) against
// tau = t sqrt(g/a) (Table 6), without and with a fitted gate-release delay
// (the experiment's gate took time to open, so simulations lead it).

#include "CaseOutput.hpp"
#include "Curves.hpp"

namespace mps::metrics {

// The farthest fluid particle that has a fluid neighbour within 2.1 l0 (lone
// spray does not count), plus half a spacing: Z(0) = 1 exactly.
double frontPosition(const Particles& p, double l0);

// The top of the continuous water column at the upstream wall: the
// contract's elevation at x = wallX with its default radius of 2.1 spacings
// (the fluid within x < wallX + 2.1 l0). A strip one spacing wide, used
// before, lost the column for a frame wherever the particles at the wall had
// left their lattice: HS at a/50 read H = 0.04 at tau = 1.48 for 0.66.
double columnHeight(const Case& c, const Particles& p, double wallX);

// The column height is compared up to here (tau = t sqrt(g / a)).
constexpr double heightTauEnd = 2.5;

struct MartinMoyce {
    double a = 0, l0 = 0;             // column width and spacing, m
    Curve front, height;              // simulated Z(T) and H(tau), one point per written state
    CurveError frontRaw, frontFit;    // T <= 3, the delay in [0, 0.6]
    double heightEnd = 0;             // the height is compared to this tau: the run's end, or heightTauEnd
    CurveError heightRaw, heightFit;  // tau up to heightEnd
};

// Every written state of a column collapse (the column is the case's fluid
// region, its wall at x = its min) against Tables 2 and 6.
MartinMoyce compareWithMartinMoyce(const CaseOutput& run);

}  // namespace mps::metrics
