// hydrostaticTank2D: still water 0.2 m deep in a 0.4 m wide tank. After the
// first 0.1 s the mean pressure at each probe must be within 3 % of
// rho g (h - y), no fluid particle may leave the tank, and the spurious
// velocities of the MPS free surface must stay bounded.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "ValidationRun.hpp"
#include "formulas/ParticleTypes.h"

using namespace mps;
using namespace mps::test;

class HydrostaticTank2D : public testing::TestWithParam<std::string> {};

TEST_P(HydrostaticTank2D, ProbesGiveTheHydrostaticPressure) {
    const TutorialRun run = runTutorial("hydrostaticTank2D", GetParam());
    ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
    constexpr double rho = 1000, g = 9.81, h = 0.2, l0 = 0.005;

    // No fluid particle outside the tank's inner volume [0, 0.4] x [0, 0.3] (half a spacing of slack).
    std::size_t outside = 0;
    for (const RestartState& s : run.states)
        for (std::size_t i = 0; i < s.particles.size(); ++i)
            if (s.particles.type[i] == MPS_FLUID &&
                (s.particles.x[i] < -l0 / 2 || s.particles.x[i] > 0.4 + l0 / 2 ||
                 s.particles.y[i] < -l0 / 2 || s.particles.y[i] > 0.3))
                ++outside;
    EXPECT_EQ(outside, 0u);
    EXPECT_NEAR(run.states.back().time, 0.5, 1e-12);

    // The largest fluid speed of every step, from the log.
    double fastest = 0;
    const std::regex speed(R"(max fluid speed ([0-9.eE+-]+) m/s)");
    for (auto it = std::sregex_iterator(run.log.begin(), run.log.end(), speed); it != std::sregex_iterator();
         ++it)
        fastest = std::max(fastest, std::stod((*it)[1]));

    // postProcessing/bottomPressure/0/p: time, then one column per probe.
    std::ifstream in(run.dir / "postProcessing/bottomPressure/0/p");
    ASSERT_TRUE(in.good());
    const double heights[3] = {0.0125, 0.025, 0.1};
    double sum[3] = {0, 0, 0}, lowest[3] = {1e30, 1e30, 1e30}, highest[3] = {0, 0, 0};
    int rows = 0;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        double t, p[3];
        fields >> t >> p[0] >> p[1] >> p[2];
        if (t < 0.1) continue;  // settling: the pressure is built in the first steps, then oscillates
        for (int k = 0; k < 3; ++k) {
            sum[k] += p[k];
            lowest[k] = std::min(lowest[k], p[k]);
            highest[k] = std::max(highest[k], p[k]);
        }
        ++rows;
    }
    ASSERT_GT(rows, 1000);
    std::printf(
        "hydrostaticTank2D on %s, t in [0.1, 0.5] s (%d steps); largest fluid speed %.4f m/s over the run\n",
        run.backend.c_str(), rows, fastest);
    for (int k = 0; k < 3; ++k) {
        const double expected = rho * g * (h - heights[k]), mean = sum[k] / rows;
        std::printf(
            "  probe at y = %.4f m: mean %.1f Pa, expected %.1f Pa (%+.2f %%), range %.1f .. %.1f Pa\n",
            heights[k], mean, expected, 100 * (mean / expected - 1), lowest[k], highest[k]);
        EXPECT_NEAR(mean, expected, 0.03 * expected) << "probe " << k;
    }
    // Fluid at rest; what moves is the MPS free surface, whose particles get
    // half the support of an interior particle (p = 0 on them), and the
    // corners where it meets the walls: 0.16 m/s by 0.5 s in this run.
    // The bound is 0.2 m/s, 14 % of the shallow-water wave speed sqrt(g h) = 1.4 m/s.
    EXPECT_LT(fastest, 0.2);
}

INSTANTIATE_TEST_SUITE_P(OnEveryBackend, HydrostaticTank2D, testing::ValuesIn(validationBackends()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });
