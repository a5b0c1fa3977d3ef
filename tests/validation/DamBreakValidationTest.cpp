// damBreak2D against Martin & Moyce (1952), n^2 = 2 (column of width a and
// height 2a, here Koshizuka & Oka's a = L = 0.146 m): the surge front Z = z/a
// against T = t sqrt(2g/a) (Table 2) and the residual column height
// H = eta/(2a) against tau = t sqrt(g/a) (Table 6), without and with a
// fitted gate-release delay: the experiment's gate took time to open, so
// simulations lead it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ValidationRun.hpp"
#include "mps_common.h"

using namespace mps;
using namespace mps::test;

namespace {

constexpr double a = 0.146, l0 = 0.00365, g = 9.81;

// The farthest fluid particle that has a fluid neighbour within 2.1 l0 (lone
// spray does not count), plus half a spacing: Z(0) = 1 exactly.
double frontPosition(const Particles& p) {
    std::vector<std::size_t> fluid;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.type[i] == MPS_FLUID) fluid.push_back(i);
    std::sort(fluid.begin(), fluid.end(), [&](std::size_t i, std::size_t j) { return p.x[i] > p.x[j]; });
    for (std::size_t i : fluid) {
        for (std::size_t j : fluid)
            if (j != i && std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) < 2.1 * l0) return p.x[i] + l0 / 2;
    }
    return 0;
}

// The top of the continuous water column in the first column of particles
// at the upstream wall (x < l0), as the contract's elevation measures it.
double columnHeight(const Particles& p) {
    std::vector<double> heights;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.type[i] == MPS_FLUID && p.x[i] < l0) heights.push_back(p.y[i]);
    std::sort(heights.begin(), heights.end());
    if (heights.empty() || heights.front() > 2 * l0) return 0;
    double top = heights.front();
    for (double h : heights) {
        if (h - top > 2 * l0) break;
        top = h;
    }
    return top + l0 / 2;
}

}  // namespace

TEST(DamBreak2D, FrontAndColumnHeightFollowMartinAndMoyce) {
    const TutorialRun run = runTutorial("damBreak2D", "writeInterval 0.005;\n");
    ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
    std::vector<std::pair<double, double>> front, height;
    for (const RestartState& s : run.states) {
        front.emplace_back(s.time * std::sqrt(2 * g / a), frontPosition(s.particles) / a);
        height.emplace_back(s.time * std::sqrt(g / a), columnHeight(s.particles) / (2 * a));
        ASSERT_EQ(s.particles.size(), run.states.front().particles.size());
    }
    ASSERT_NEAR(front.front().second, 1.0, 1e-9);
    const auto table2 = readValidationTable("mm1952_n2_2_front_table2.csv");
    const auto table6 = readValidationTable("mm1952_n2_2_height_table6.csv");
    const double tauEnd = height.back().first;

    const CurveError frontRaw = compareCurves(front, table2, 3.0, 0);
    const CurveError frontFit = bestShift(front, table2, 3.0, 0.6);
    const CurveError heightRaw = compareCurves(height, table6, tauEnd, 0);
    const CurveError heightFit = bestShift(height, table6, tauEnd, 0.6);
    std::printf("damBreak2D vs Martin & Moyce (n^2 = 2), a = %.3f m, l0 = a/%.0f:\n", a, a / l0);
    std::printf("  front Z(T), T <= 3:   RMS %.4f (%d points); with delay dT = %.2f: RMS %.4f\n", frontRaw.rms,
                frontRaw.points, frontFit.shift, frontFit.rms);
    std::printf("  height H(tau), tau <= %.2f: RMS %.4f (%d points); with delay dtau = %.2f: RMS %.4f\n", tauEnd,
                heightRaw.rms, heightRaw.points, heightFit.shift, heightFit.rms);
    std::printf("  T      Z measured  Z simulated  Z simulated at T - dT\n");
    for (const auto& [T, Z] : table2) {
        if (T <= 0 || T > 3.4) continue;
        std::printf("  %.2f   %.2f        %.3f        %.3f\n", T, Z, compareCurves(front, {{T, 0}}, 9, 0).rms,
                    compareCurves(front, {{T, 0}}, 9, frontFit.shift).rms);
    }
    std::printf("  tau    H measured  H simulated  H simulated at tau - dtau\n");
    for (const auto& [tau, H] : table6) {
        if (tau <= 0 || tau > tauEnd) continue;
        std::printf("  %.2f   %.2f        %.3f        %.3f\n", tau, H, compareCurves(height, {{tau, 0}}, 99, 0).rms,
                    compareCurves(height, {{tau, 0}}, 99, heightFit.shift).rms);
    }
    EXPECT_GE(frontRaw.points, 10);
    EXPECT_LT(frontRaw.rms, 1.0);
    EXPECT_LT(frontFit.rms, 1.0);
    EXPECT_LT(heightRaw.rms, 1.0);
    EXPECT_LT(heightFit.rms, 1.0);
}
