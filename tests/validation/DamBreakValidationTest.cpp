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
#include <utility>
#include <vector>

#include "TestCase.hpp"
#include "ValidationRun.hpp"
#include "metrics/DamBreak2DMetrics.hpp"
#include "metrics/SampleStatistics.hpp"
#include "metrics/SphericTest2Metrics.hpp"

using namespace mps;
using namespace mps::test;

namespace {

// Pressure in a column of width a (wall at x = 0) and height H the instant
// it is released (Laplace's equation: p = 0 on the top and the free side,
// dp/dx = 0 on the wall, dp/dy = -rho g on the floor), as a cosine series.
double initialDamBreakPressure(double x, double y, double a, double H, double rho, double gravity) {
    double sum = 0;
    for (int n = 0; n < 2000; ++n) {
        const double k = (n + 0.5) * M_PI / a;
        const double c = 2 * (n % 2 ? -1.0 : 1.0) / ((n + 0.5) * M_PI);  // 1 = sum c_n cos(k_n x) on [0, a)
        // sinh(k (H - y)) / cosh(k H), written without overflow.
        const double ratio = (std::exp(-k * y) - std::exp(-k * (2 * H - y))) / (1 + std::exp(-2 * k * H));
        sum += c / k * ratio * std::cos(k * x);
    }
    return rho * gravity * sum;
}

// The comparison of every written state with Tables 2 and 6
// (metrics/DamBreak2DMetrics.hpp), printed as a table.
metrics::MartinMoyce compareWithMartinMoyce(const TutorialRun& run) {
    const metrics::MartinMoyce c = metrics::compareWithMartinMoyce(run);
    // Every particle kept while the front is compared (T <= 3, t < 0.26 s here); later the surge
    // throws spray over the far wall's top out of the domain: at most 0.5 % of the fluid.
    const std::size_t fluid = run.states.front().particles.count(ParticleType::Fluid);
    for (std::size_t k = 0; k < run.states.size(); ++k) {  // c.front[k]: the state's T and Z
        const RestartState& s = run.states[k];
        if (c.front[k].first <= 3.0)
            EXPECT_EQ(s.particles.size(), run.states.front().particles.size()) << "t = " << s.time;
        else
            EXPECT_GE(s.particles.count(ParticleType::Fluid), fluid - fluid / 200) << "t = " << s.time;
    }
    EXPECT_NEAR(c.front.front().second, 1.0, 1e-9);
    const auto table2 = metrics::readValidationTable("mm1952_n2_2_front_table2.csv");
    const auto table6 = metrics::readValidationTable("mm1952_n2_2_height_table6.csv");
    const double tauEnd = c.heightEnd;
    std::printf("%s on %s vs Martin & Moyce (n^2 = 2), a = %.3f m, l0 = a/%.0f:\n",
                run.dir.filename().c_str(), run.backend.c_str(), c.a, c.a / c.l0);
    std::printf("  front Z(T), T <= 3:   RMS %.4f (%d points); with delay dT = %.2f: RMS %.4f\n",
                c.frontRaw.rms, c.frontRaw.points, c.frontFit.shift, c.frontFit.rms);
    std::printf("  height H(tau), tau <= %.2f: RMS %.4f (%d points); with delay dtau = %.2f: RMS %.4f\n",
                tauEnd, c.heightRaw.rms, c.heightRaw.points, c.heightFit.shift, c.heightFit.rms);
    std::printf("  T      Z measured  Z simulated  Z simulated at T - dT\n");
    for (const auto& [T, Z] : table2) {
        if (T <= 0 || T > c.front.back().first) continue;
        std::printf("  %.2f   %.2f        %.3f        %.3f\n", T, Z, metrics::interpolate(c.front, T),
                    metrics::interpolate(c.front, T - c.frontFit.shift));
    }
    std::printf("  tau    H measured  H simulated  H simulated at tau - dtau\n");
    for (const auto& [tau, H] : table6) {
        if (tau <= 0 || tau > tauEnd) continue;
        std::printf("  %.2f   %.2f        %.3f        %.3f\n", tau, H, metrics::interpolate(c.height, tau),
                    metrics::interpolate(c.height, tau - c.heightFit.shift));
    }
    return c;
}

// Bounds, in units of the measured quantities:
//  - front without delay: MPS and SPH codes lead the experiment by dT = 0.2-0.3
//    (the gate did not open instantly) and the front moves at dZ/dT ~ 1.3, so
//    a lead of 0.3 is ~0.4 in Z: bound 0.45;
//  - front with the fitted delay: the experiment's marks are 1/9 = 0.11 apart;
//    bound 0.1, and the delay itself must come out in [0.15, 0.4];
//  - column height: marks 1/18 = 0.056 apart, and the height at the wall is
//    noisy in a particle method (splashes, a gap in the column): 0.08 either way.
void expectWithinBounds(const metrics::MartinMoyce& c) {
    EXPECT_GE(c.frontRaw.points, 10);
    EXPECT_LT(c.frontRaw.rms, 0.45);
    EXPECT_LT(c.frontFit.rms, 0.1);
    EXPECT_GE(c.frontFit.shift, 0.15);
    EXPECT_LE(c.frontFit.shift, 0.4);
    EXPECT_GE(c.heightRaw.points, 8);
    EXPECT_LT(c.heightRaw.rms, 0.08);
    EXPECT_LT(c.heightFit.rms, 0.08);
}

// The wall probe (0.582, 0.01 m), under water from the impact on: over
// 0.4-0.9 s the mixed source's pressure there flips every other step between
// 0 and twice its value (19-46 % zero samples, std/mean 0.8-1.2, on both
// backends); the tutorial's HS source gives none and 0.31-0.41
// (tests/benchmarks/RESULTS.md, tests/benchmarks/probeFlip.py). Bounds: 5 % and 0.6.
void expectWallPressureWithoutFlip(const TutorialRun& run) {
    const metrics::Series wall = metrics::readSeries(run.dir, "wallPressure", "p");
    for (const auto& [from, to] : {std::pair{0.4, 0.7}, std::pair{0.7, 0.9}}) {
        const std::vector<double> p = metrics::samplesWithin(wall, 0, from, to);
        ASSERT_GT(p.size(), 100u) << "the run must reach " << to << " s";
        const metrics::SampleStatistics w = metrics::sampleStatistics(p);
        std::printf("  wall probe over (%.1f, %.1f] s: mean %.0f Pa, std/mean %.2f, %.1f %% zero samples (%d)\n", from,
                    to, w.mean, w.noise, 100 * w.zeroFraction, w.samples);
        EXPECT_LT(w.zeroFraction, 0.05);
        EXPECT_LT(w.noise, 0.6);
        EXPECT_GT(w.mean, 500);  // the water at the wall is about 0.1 m deep or more by then
    }
}

}  // namespace

class DamBreak2D : public testing::TestWithParam<std::string> {};

// To 0.9 s: the front is compared to T = 3 (0.26 s), the height to tau = 2.5
// (0.3 s, metrics::heightTauEnd), the wall pressure after the impact over
// 0.4-0.9 s.
TEST_P(DamBreak2D, FollowsMartinAndMoyceAndItsWallPressureDoesNotFlip) {
    const TutorialRun run = runTutorial("damBreak2D", GetParam(), "writeInterval 0.005;\nendTime 0.9;\n");
    ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
    expectWithinBounds(compareWithMartinMoyce(run));
    expectWallPressureWithoutFlip(run);
}

// A column collapse written only from the contract, of another size and
// resolution (a = 0.1 m, l0 = a/25), with gamma 0.02, numberDensity surface
// detection and CG: it must run to its end, keep every particle, give the
// same agreement and the right pressure under the column as it is released.
TEST_P(DamBreak2D, AColumnOfAnotherSizeWrittenFromTheContract) {
    const std::string header = "FoamFile { version 2.0; format ascii; class dictionary; object x; }\n";
    const auto dir = writeCase(
        "columnCollapse-" + GetParam(),
        {{"system/controlDict",
          header + "startFrom startTime;\nstartTime 0;\nendTime 0.24;\ndeltaT 1e-4;\nadjustTimeStep yes;\n"
                   "maxCo 0.2;\nmaxDeltaT 4e-4;\nwriteControl adjustableRunTime;\nwriteInterval 0.004;\n"
                   "writeFormat ascii;\nbackend { type cpu; device auto; platform auto; precision double; }\n"
                   "functions { floor { type probes; fields (p); probeLocations ((0.05 0.006 0)); } }\n"},
         {"system/mpsSchemes",
          header + "kernel improved;\nradii { numberDensity 2.1; gradient 2.1; laplacian 3.1; }\n"
                   "pressureSource { type mixed; gamma 0.02; }\n"
                   "surfaceDetection { type numberDensity; beta 0.97; }\npressureGradient { type minimum; }\n"
                   "collision { enabled yes; distance 0.5; coefficient 0.2; }\n"},
         {"system/mpsSolution", header + "solvers { p { solver CG; preconditioner Jacobi; tolerance 1e-8; "
                                         "relTol 0; maxIter 2000; } }\n"},
         {"system/particleDict", header + "dimensions 2;\nspacing 0.004;\nregions\n{\n"
                                          "    water { type fluid; shape box; min (0 0); max (0.1 0.2); }\n"
                                          "    tank { type wall; shape container; min (0 0); max (0.5 0.3); "
                                          "wallLayers 2; dummyLayers 2; }\n"
                                          "}\n"},
         {"constant/transportProperties", header + "rho 1000;\nnu 1e-6;\n"},
         {"constant/g", header + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n"}});
    const TutorialRun run = runCase(dir, GetParam());
    ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
    EXPECT_NEAR(run.states.back().time, 0.24, 1e-12);
    expectWithinBounds(compareWithMartinMoyce(run));
    // The floor pressure in the first steps, before the column has moved,
    // against the potential-flow solution at t = 0+.
    const metrics::Series floor = metrics::readSeries(dir, "floor", "p");
    double sum = 0;
    int count = 0;
    for (std::size_t row = 0; row < floor.time.size(); ++row)
        if (floor.time[row] >= 0.002 && floor.time[row] <= 0.006) sum += floor.columns[0][row], ++count;
    ASSERT_GT(count, 5);
    const double expected = initialDamBreakPressure(0.05, 0.006, 0.1, 0.2, 1000, 9.81);
    std::printf(
        "  floor probe (0.05, 0.006), t in [0.002, 0.006] s: %.1f Pa; potential flow at t = 0+: %.1f Pa "
        "(column at rest: %.1f Pa)\n",
        sum / count, expected, 1000 * 9.81 * (0.2 - 0.006));
    EXPECT_NEAR(sum / count, expected, 0.05 * expected);
}

INSTANTIATE_TEST_SUITE_P(OnEveryBackend, DamBreak2D, testing::ValuesIn(validationBackends()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

// SPHERIC Test 2 coarse, for CI: damBreak3D at l0 = 0.04 m (9,750 fluid
// particles, the box four particles high) to 0.55 s, just past the first
// impact on the box (0.39 s measured). With the tutorial's radii (the
// gradient and the Laplacian over 3.5 l0) the front arrives 0.053 s late on
// PoCL, H2 is 0.012 m RMS and H4 0.019 m (over 3.1 l0: 0.059 s, 0.011 and
// 0.020 m). With the seed's 2.1 l0 for the gradient it was 0.079 s, 0.021
// and 0.018 m, and with all radii at 3.5 l0 (the number density too) H4 was
// 0.044 m. The bounds fail both: an impact within 0.075 s of the measured
// one, H2 within 0.018 m RMS and H4 within 0.025 m (issue 13's target at
// the tutorial's spacing is 0.02 m).
TEST(DamBreak3DCoarse, ImpactsTheBoxAndFollowsTheMeasuredHeights) {
    const std::string backend = validationBackends().back();  // opencl where built: PoCL in CI
    const TutorialRun run =
        runTutorial("damBreak3D", backend, "endTime 0.55;\nwriteInterval 0.05;\n", "", "spacing 0.04;\n");
    ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
    const metrics::SphericTest2 s = metrics::compareWithSphericTest2(run);
    const double delay = s.p1.impact - s.p1Measured.impact;
    std::printf("damBreak3D at l0 = 0.04 m on %s: P1 impact at %.3f s (measured %.3f s, %+.3f s), peak %.0f Pa "
                "(measured %.0f Pa); H2 RMS %.4f m, H4 RMS %.4f m\n",
                backend.c_str(), s.p1.impact, s.p1Measured.impact, delay, s.p1.peak, s.p1Measured.peak,
                s.h2.rms, s.h4.rms);
    ASSERT_FALSE(std::isnan(s.p1.impact)) << "no impact on the box";
    EXPECT_GT(delay, -0.02);
    EXPECT_LT(delay, 0.075);
    EXPECT_LT(s.h2.rms, 0.018);
    EXPECT_LT(s.h4.rms, 0.025);
}
