// Issue 11's pressure flip in resonant sloshing: the seed's tank in 2D (0.79
// m long, water 0.144 m deep, x = -A cos(omega t) at the first resonance, A
// = 0.0575 m), at l0 = 0.01 m and the seed's dt, a probe 0.05 m above the
// floor riding the tank. With the seed's radii, the gradient (and with it the
// source's divergence) over 2.1 l0 against the Laplacian over 3.5 l0, its
// pressure over 0.5-1 s is 0 in 14-17 % of the steps (a negative solution
// clamped) and about twice its value in others: std/mean 0.81-0.87 and an
// RMS second difference of 3.0-3.2 times the mean, in single and double.
// With the gradient over the Laplacian's 3.5 l0 0.1 % of the samples are 0,
// std/mean is 0.19, what the sloshing itself gives, and the second
// difference 0.17-0.22 of the mean (tests/benchmarks/RESULTS.md, "the
// pressure flip joins the driver"; runTimeVsError resonantTank2D).
//
// The flip comes back at smaller steps with any radii: with the gradient over
// 3.5 l0 at half the seed's dt the swing is 2.9 times the mean. It is the
// mixed source's density term, whose coefficient gamma rho/dt^2 grows as the
// step shrinks: with `referenceDeltaT 1.5e-4`, gamma (dt/1.5e-4)^2 below that
// step, the swing is back to 0.1-0.2 (RESULTS.md, "the flip is the density
// term's").

#include <gtest/gtest.h>

#include <cstdio>

#include "TestCase.hpp"
#include "ValidationRun.hpp"
#include "metrics/CaseMetrics.hpp"

using namespace mps;
using namespace mps::test;

namespace {

std::map<std::string, std::string> resonantTank(const std::string& radii, const std::string& deltaT = "1.5e-4",
                                                const std::string& sourceExtra = "") {
    return {
        {"system/controlDict",
         "endTime 1.0;\ndeltaT " + deltaT + ";\nwriteControl runTime;\nwriteInterval 1;\nbackend { type cpu; }\n"
         "functions { inside { type probes; fields (p); probeLocations ((0.3 0.05 0)); motion tank; } }\n"},
        {"system/mpsSchemes",
         "kernel improved;\nradii " + radii +
             "\npressureSource { type mixed; gamma 0.01; " + sourceExtra +
             "}\nsurfaceDetection { type asymmetry; beta 0.97; alpha 0.9; }\npressureGradient { type minimum; }\n"
             "collision { enabled yes; distance 0.5; coefficient 0.2; }\n"},
        {"system/mpsSolution", "solvers { p { solver CG; preconditioner Jacobi; tolerance 1e-6; } }\n"},
        {"system/particleDict",
         "dimensions 2;\nspacing 0.01;\nregions {\n"
         "  water { type fluid; shape box; min (0 0); max (0.79 0.144); }\n"
         "  tank { type wall; shape container; min (0 0); max (0.79 1.0); wallLayers 2; dummyLayers 2; "
         "motion tank; }\n}\n"},
        {"constant/dynamicMotionDict",
         "tank { type oscillatingLinear; amplitude (0.0575 0 0); omega 4.49; phase -1.5707963; }\n"},
        {"constant/transportProperties", "rho 1000;\nnu 1e-6;\n"},
        {"constant/g", "value (0 -9.81 0);\n"},
    };
}

// The run's `inside` probe over (0.5, 1] s holds no flip: the validation bounds.
void expectNoFlip(const TutorialRun& run, int samples) {
    ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
    const metrics::SampleStatistics s = metrics::pressureFlipStatistics(run);  // of `inside`, the case's probes
    ASSERT_GT(s.samples, samples) << "the run must reach 1 s";
    std::printf("resonant tank on %s: the inside probe over (0.5, 1] s: mean %.0f Pa, std/mean %.2f, %.1f %% zero "
                "samples, RMS second difference / mean %.3f\n",
                run.backend.c_str(), s.mean, s.noise, 100 * s.zeroFraction, s.swing);
    EXPECT_LT(s.zeroFraction, 0.02);
    EXPECT_LT(s.noise, 0.4);
    EXPECT_LT(s.swing, 0.5);
    EXPECT_GT(s.mean, 600);  // rho g times ~0.09 m of water above it, give or take the wave
}

}  // namespace

class ResonantTank2D : public testing::TestWithParam<std::string> {};

TEST_P(ResonantTank2D, WithTheGradientOverTheLaplaciansRadiusThePressureDoesNotFlip) {
    expectNoFlip(runCase(writeCase("resonant-tank-" + GetParam(),
                                   resonantTank("{ numberDensity 2.1; gradient 3.5; laplacian 3.5; }")),
                         GetParam()),
                 3000);
}

TEST_P(ResonantTank2D, AtHalfTheStepTheReferenceStepKeepsTheDensityTermFromFlippingThePressure) {
    expectNoFlip(runCase(writeCase("resonant-tank-half-step-" + GetParam(),
                                   resonantTank("{ numberDensity 2.1; gradient 3.5; laplacian 3.5; }", "7.5e-5",
                                                "referenceDeltaT 1.5e-4; ")),
                         GetParam()),
                 6000);
}

INSTANTIATE_TEST_SUITE_P(OnEveryBackend, ResonantTank2D, testing::ValuesIn(validationBackends()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });
