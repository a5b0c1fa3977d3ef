// The OpenCL backend against the cpu reference, on every device present (in
// CI: PoCL's CPU device), in double and single precision.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "OpenCl.hpp"
#include "OpenClDevices.hpp"
#include "TestCase.hpp"
#include "mps/ReferenceBackend.hpp"
#include "particles/ParticleGenerator.hpp"

using namespace mps;

namespace {

struct MovingTank {
    Case c;
    Particles particles;
    StepConstants constants;
    MovingTank() {
        auto files = test::smallCase2D();
        files["constant/dynamicMotionDict"] =
            "shake { type oscillatingLinear; amplitude (0.01 0.002 0); omega 4.49; phase -1.5707963; }\n";
        files["system/particleDict"] =
            "dimensions 2;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0); max (0.1 0.05); }\n"
            " tank { type wall; shape container; min (0 0); max (0.1 0.1); motion shake; }\n}\n";
        c = readCase(test::writeCase("opencl-moving-tank", files));
        particles = generateParticles(c);
        for (std::size_t i = 0; i < particles.size(); ++i) particles.u[i] = 0.1 * std::sin(double(i));
        constants.dimensions = 2;
        constants.gravity = c.physics.g;
        simulationDomain(c, particles, constants.domainMin, constants.domainMax);
    }
    std::vector<MotionState> motionAt(double t) const {
        auto d = c.motions[0].displacement(t), d0 = c.motions[0].displacement(0);
        return {{{d[0] - d0[0], d[1] - d0[1], 0}, c.motions[0].velocity(t)}};
    }
};

// Runs `steps` steps of 1 ms on `backend`; returns the last report.
StepReport runSteps(Backend& backend, const MovingTank& tank, int steps) {
    StepReport report;
    for (int k = 1; k <= steps; ++k) report = backend.advance(1e-3, tank.motionAt(k * 1e-3));
    return report;
}

void compareWithReference(const std::string& precision, double tolerance) {
    MovingTank tank;
    ReferenceBackend reference(tank.constants);
    reference.setState(tank.particles);
    StepReport expected = runSteps(reference, tank, 50);
    Particles want = tank.particles, got = tank.particles;
    reference.getState(want);

    BackendSettings settings;
    settings.precision = precision;
    std::ostringstream log;
    auto opencl = makeOpenClBackend(settings, tank.constants, {true}, log);
    opencl->setState(tank.particles);
    StepReport report = runSteps(*opencl, tank, 50);
    opencl->getState(got);

    EXPECT_NEAR(report.maxFluidSpeed, expected.maxFluidSpeed, tolerance * expected.maxFluidSpeed);
    EXPECT_EQ(report.badParticle, -1);
    double worst = 0;
    for (std::size_t i = 0; i < want.size(); ++i)
        for (auto [a, b] : {std::pair{want.x[i], got.x[i]}, {want.y[i], got.y[i]}, {want.u[i], got.u[i]},
                            {want.v[i], got.v[i]}})
            worst = std::max(worst, std::fabs(a - b) / (std::fabs(a) + 1e-3));
    EXPECT_LT(worst, tolerance) << opencl->description();
}

}  // namespace

TEST(OpenClBackend, ListsDevices) {
    std::ostringstream out;
    listOpenClDevices(out);
    EXPECT_NE(out.str().find("device 0:"), std::string::npos) << out.str();
}

TEST(OpenClBackend, DoubleMatchesTheReference) { compareWithReference("double", 1e-12); }

TEST(OpenClBackend, SingleMatchesTheReference) { compareWithReference("single", 1e-5); }

TEST(OpenClBackend, FlagsTheFirstParticleThatLeavesTheDomain) {
    MovingTank tank;
    tank.particles.y[7] = tank.constants.domainMin[1] + 1e-6;  // falls out on the first step
    tank.particles.y[3] = tank.constants.domainMin[1] + 1e-6;
    BackendSettings settings;
    std::ostringstream log;
    auto opencl = makeOpenClBackend(settings, tank.constants, {true}, log);
    opencl->setState(tank.particles);
    opencl->keepGoodState();
    EXPECT_EQ(opencl->advance(1e-3, tank.motionAt(1e-3)).badParticle, 3);
    opencl->restoreGoodState();
    Particles back = tank.particles;
    opencl->getState(back);
    EXPECT_EQ(back.y[7], tank.particles.y[7]);
}

TEST(OpenClBackend, ThreeDimensionsMatchTheReference) {
    auto files = test::smallCase2D();
    files["system/particleDict"] =
        "dimensions 3;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0 0); max (0.05 0.04 0.03); }\n"
        " tank { type wall; shape container; min (0 0 0); max (0.06 0.06 0.06); wallLayers 1; dummyLayers 1; }\n}\n";
    files["constant/g"] = "value (0.5 0 -9.81);\n";
    Case c = readCase(test::writeCase("opencl-3d", files));
    Particles particles = generateParticles(c);
    StepConstants constants;
    constants.dimensions = 3;
    constants.gravity = c.physics.g;
    simulationDomain(c, particles, constants.domainMin, constants.domainMax);
    ReferenceBackend reference(constants);
    reference.setState(particles);
    std::ostringstream log;
    auto opencl = makeOpenClBackend(BackendSettings{}, constants, {false}, log);
    opencl->setState(particles);
    for (int k = 0; k < 20; ++k) {
        StepReport want = reference.advance(1e-3, {}), got = opencl->advance(1e-3, {});
        ASSERT_NEAR(want.maxFluidSpeed, got.maxFluidSpeed, 1e-12);
    }
    Particles want = particles, got = particles;
    reference.getState(want);
    opencl->getState(got);
    for (std::size_t i = 0; i < want.size(); ++i) {
        ASSERT_NEAR(want.x[i], got.x[i], 1e-13);
        ASSERT_NEAR(want.z[i], got.z[i], 1e-13);
        ASSERT_NEAR(want.w[i], got.w[i], 1e-13);
    }
    // A 3D ball and a vertical column.
    for (bool horizontal : {false, true}) {
        const SampleQuery query{{{0.025, 0.015, 0.01}}, 0.021, horizontal};
        auto a = reference.gather(query), b = opencl->gather(query);
        ASSERT_EQ(a[0].size(), b[0].size());
        ASSERT_FALSE(a[0].empty());
        for (std::size_t k = 0; k < a[0].size(); ++k) EXPECT_EQ(a[0][k].index, b[0][k].index);
    }
}

TEST(OpenClBackend, UnknownPlatformIsAClearError) {
    BackendSettings settings;
    settings.platform = "no-such-platform";
    try {
        chooseDevice(settings);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "no OpenCL device on a platform matching 'no-such-platform'");
    }
}

TEST(OpenClBackend, UnknownDeviceIsAClearError) {
    MovingTank tank;
    BackendSettings settings;
    settings.device = 99;
    std::ostringstream log;
    try {
        makeOpenClBackend(settings, tank.constants, {true}, log);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown OpenCL device 99; valid: 0"), std::string::npos) << e.what();
    }
}

TEST(OpenClBackend, GatherFindsTheSameParticlesAsTheReference) {
    // A 50 x 50 block of pitch 0.01, walls on its left half, pressure = 10 x index.
    Particles block;
    block.dimensions = 2;
    for (int j = 0; j < 50; ++j)
        for (int i = 0; i < 50; ++i) block.add(i * 0.01, j * 0.01, 0, i < 25 ? ParticleType::Wall : ParticleType::Fluid, -1);
    for (std::size_t i = 0; i < block.size(); ++i) block.p[i] = 10.0 * i;
    StepConstants constants;
    constants.dimensions = 2;
    ReferenceBackend reference(constants);
    reference.setState(block);
    BackendSettings settings;
    std::ostringstream log;
    auto opencl = makeOpenClBackend(settings, constants, {false}, log);
    opencl->setState(block);
    for (bool horizontal : {false, true}) {
        // Radius large enough to overflow the first slot capacity in the column query.
        const SampleQuery query{{{0.245, 0.205, 0}, {5.0, 5.0, 0}, {0.0, 0.3, 0}}, horizontal ? 0.15 : 0.021,
                                horizontal};
        auto want = reference.gather(query), got = opencl->gather(query);
        ASSERT_EQ(want.size(), got.size());
        for (std::size_t q = 0; q < want.size(); ++q) {
            ASSERT_EQ(want[q].size(), got[q].size()) << "point " << q << " horizontal " << horizontal;
            for (std::size_t k = 0; k < want[q].size(); ++k) {
                EXPECT_EQ(want[q][k].index, got[q][k].index);
                EXPECT_EQ(want[q][k].type, got[q][k].type);
                EXPECT_EQ(want[q][k].y, got[q][k].y);
                EXPECT_EQ(want[q][k].p, got[q][k].p);
            }
        }
        if (horizontal) {
            EXPECT_EQ(got[0].size(), 30u * 50u);  // more than the first slot capacity: the slots grew
            EXPECT_EQ(got[1].size(), 0u);
        } else {
            EXPECT_EQ(got[0].size(), 12u);  // the 12 lattice points within 2.1 spacings of a cell centre
            EXPECT_TRUE(got[1].empty());
        }
    }
}

TEST(OpenClBackend, KernelBuildFailureNamesProgramOptionsDeviceAndLog) {
    DeviceChoice choice = chooseDevice(BackendSettings{});
    cl::Context context(choice.device);
    try {
        // advance.cl alone lacks mps_common.h's definitions.
        buildProgram(context, choice.device, "broken", {"kernels/advance.cl"}, "-cl-std=CL1.2 -DREAL=float");
        FAIL();
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("OpenCL kernel build failed: program 'broken', options '-cl-std=CL1.2 -DREAL=float', "
                               "device '" + deviceName(choice.device) + "'"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("--- build log ---"), std::string::npos);
        EXPECT_NE(message.find("WORK_GROUP"), std::string::npos) << message;  // the compiler's own words
    }
}
