// Each model stage of the OpenCL backend against the same stage of the cpu
// reference, on the same input: a shaken, moving, viscous tank where every
// stage has work to do. A failure names the model, not "position differs
// after 40 steps". Every choice of the model families is run, as their
// tables list them (case/choices/), so a choice added to a table is built
// and compared here without a line of this file changing.

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "OnDevice.hpp"
#include "TestCase.hpp"
#include "case/choices/KernelChoices.hpp"
#include "case/choices/PressureGradientChoices.hpp"
#include "case/choices/PressureLaplacianChoices.hpp"
#include "case/choices/PressureSourceChoices.hpp"
#include "case/choices/SurfaceDetectionChoices.hpp"
#include "formulas/WallGuard.h"
#include "mps/ReferenceBackend.hpp"
#include "mps/WallGuard.hpp"

using namespace mps;
using namespace mps::test;

namespace {

// A water block in a container that shakes sideways, with viscosity and
// collisions on; `schemes` replaces system/mpsSchemes.
CaseSetup shakenTank(int dims, const std::string& schemes = "collision { enabled yes; }\n") {
    auto files = smallCase2D();
    files["system/mpsSchemes"] = schemes;
    files["constant/transportProperties"] = "rho 1000;\nnu 1e-2;\n";
    files["constant/dynamicMotionDict"] =
        "shake { type oscillatingLinear; amplitude (0.02 0 0); omega 12; phase 0; }\n";
    if (dims == 3) {
        files["system/particleDict"] =
            "dimensions 3;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0 0); max (0.08 "
            "0.06 0.05); }\n"
            " tank { type wall; shape container; min (0 0 0); max (0.1 0.06 0.1); motion shake; }\n}\n";
        files["constant/g"] = "value (0 0 -9.81);\n";
    } else {
        files["system/particleDict"] =
            "dimensions 2;\nspacing 0.005;\nregions {\n water { type fluid; shape box; min (0 0); max (0.1 "
            "0.05); }\n"
            " tank { type wall; shape container; min (0 0); max (0.12 0.1); motion shake; }\n}\n";
    }
    return CaseSetup(writeCase("stage-" + std::to_string(dims) + "d", files));
}

// The generated state shaken: fluid positions moved by up to 0.3 l0 (so
// that some pairs come closer than the collision distance), random fluid
// velocities, a hydrostatic pressure with noise on fluid and walls, and the
// walls above the water on the surface.
Particles shaken(const CaseSetup& s) {
    Particles p = s.particles;
    const double l0 = s.k.model.spacing;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> shake(-0.3 * l0, 0.3 * l0), speed(-0.3, 0.3), noise(0, 200);
    const int up = s.k.dimensions == 3 ? 2 : 1;
    for (std::size_t i = 0; i < p.size(); ++i) {
        double* position[3] = {&p.x[i], &p.y[i], &p.z[i]};
        double* velocity[3] = {&p.u[i], &p.v[i], &p.w[i]};
        if (p.type[i] == MPS_FLUID)
            for (int a = 0; a < s.k.dimensions; ++a) {
                *position[a] += shake(random);
                *velocity[a] = speed(random);
            }
        if (mps_has_pressure(p.type[i]))
            p.p[i] = 1000 * 9.81 * std::max(0.0, 0.05 - *position[up]) + noise(random);
        // Walls above the water are dry: on the surface, out of the pressure gradient (their p is noise).
        p.surface[i] = p.type[i] == MPS_WALL && *position[up] > 0.05;
    }
    return p;
}

// Both backends, set to the same input and with their neighbours found.
struct BothBackends {
    ReferenceBackend reference;
    std::unique_ptr<Backend> device;
    double l0;

    BothBackends(const CaseSetup& s, const Particles& input, const std::string& precision)
        : reference(s.k), device(openCl(s, precision)), l0(s.k.model.spacing) {
        for (Backend* b : {static_cast<Backend*>(&reference), device.get()}) {
            b->setState(input);
            b->findNeighbours();
        }
    }
    template <class Stage>
    void run(Stage stage) {
        stage(reference);
        stage(*device);
    }
    std::pair<Particles, Particles> states(const Particles& input) {
        Particles want = input, got = input;
        reference.getState(want);
        device->getState(got);
        return {want, got};
    }
};

void print(const char* stage, const Difference& d) {
    std::printf("%s: largest difference in position %.2e l0, velocity %.2e\n", stage, d.position, d.velocity);
}

// The pressure equation both backends assemble from the shaken state of `s` (reference first).
std::pair<PressureSystem, PressureSystem> assembledOnBoth(const CaseSetup& s, const char* precision) {
    BothBackends both(s, shaken(s), precision);
    both.run([&](Backend& b) {
        b.pressureSource(5e-4);
        b.assemblePressureEquation();
    });
    return {both.reference.lastPressureSystem(), both.device->lastPressureSystem()};
}

// The largest change of velocity from `before` to `after`, m/s.
double largestVelocityChange(const Particles& before, const Particles& after) {
    double most = 0;
    for (std::size_t i = 0; i < before.size(); ++i)
        most = std::max(
            most, std::hypot(after.u[i] - before.u[i], after.v[i] - before.v[i], after.w[i] - before.w[i]));
    return most;
}

// Precision and the tolerance of a stage's result, relative (positions in l0).
struct Precision {
    const char* name;
    double tolerance;
};
// single: inputs rounded to float (1e-7 relative) move every sum by about as much.
const Precision precisions[] = {{"double", 1e-12}, {"single", 1e-5}};

}  // namespace

TEST(DeviceStage, ExplicitStepMatchesTheReference) {
    for (int dims : {2, 3})
        for (const Precision& precision : precisions) {
            SCOPED_TRACE(std::to_string(dims) + "D, " + precision.name);
            const CaseSetup s = shakenTank(dims);
            const Particles input = shaken(s);
            BothBackends both(s, input, precision.name);
            const double dt = 5e-4;
            both.run([&](Backend& b) { b.predict(dt, s.motionAt(0.1)); });
            const auto [want, got] = both.states(input);
            // Viscosity changed the fluid's velocity more than gravity alone, the motion moved the walls.
            EXPECT_GT(largestVelocityChange(input, want), 2 * 9.81 * dt);
            const std::size_t wall =
                std::find(input.motion.begin(), input.motion.end(), 0) - input.motion.begin();
            ASSERT_LT(wall, input.size());
            EXPECT_GT(std::abs(want.x[wall] - input.x[wall]), 0.1 * both.l0);
            const Difference d = compare(want, got, both.l0);
            print("explicit step", d);
            EXPECT_LT(d.position, precision.tolerance);
            EXPECT_LT(d.velocity, precision.tolerance);
        }
}

TEST(DeviceStage, CollisionMatchesTheReference) {
    for (int dims : {2, 3})
        for (const Precision& precision : precisions)
            for (const std::string type : {"restitution", "dynamicStabilization"}) {
                SCOPED_TRACE(std::to_string(dims) + "D, " + precision.name + ", " + type);
                const CaseSetup s = shakenTank(
                    dims, "collision { enabled yes; type " + type + "; distance 0.9; coefficient 0.5; }\n");
                const Particles input = shaken(s);
                BothBackends both(s, input, precision.name);
                both.run([&](Backend& b) { b.collide(5e-4); });
                const auto [want, got] = both.states(input);
                int collided = 0;
                for (std::size_t i = 0; i < input.size(); ++i)
                    collided += want.u[i] != input.u[i] || want.v[i] != input.v[i];
                EXPECT_GT(collided, 20);
                const Difference d = compare(want, got, both.l0);
                print("collision", d);
                EXPECT_LT(d.position, precision.tolerance);
                EXPECT_LT(d.velocity, precision.tolerance);
            }
}

namespace {

// Fluid counted inside the walls of the case's one container (open above,
// or closed), placed by `motions`, by more than the precision's rounding
// (single puts a particle on a face rounded to float).
int fluidInWalls(const CaseSetup& s, const std::vector<MotionState>& motions, const Particles& p,
                 double tolerance) {
    const PlacedSolid tank = placeSolid(s.k.solids[0], motions);
    const double e = tolerance * s.k.model.spacing;
    const double lo[3] = {tank.lo[0] - e, tank.lo[1] - e, tank.lo[2] - e},
                 hi[3] = {tank.hi[0] + e, tank.hi[1] + e, tank.hi[2] + e};
    int count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r[3] = {p.x[i], p.y[i], p.z[i]};
        count += p.type[i] == MPS_FLUID &&
                 mps_in_solid(s.k.dimensions, s.k.solids[0].kind, s.k.solids[0].thickness - 2 * e, lo, hi, r);
    }
    return count;
}

// Moves a fifth of the fluid of `s` by 1.5 l0 to -x and `vertical` times
// 1.5 l0 up (more than `movedInAtLeast` particles then lie in the walls),
// then checks that both backends take it out of the walls alike and leave
// none inside.
void expectKeptOutOfWalls(const CaseSetup& s, const Precision& precision, double vertical, int movedInAtLeast,
                          const char* what) {
    ASSERT_EQ(s.k.solids.size(), 1u);
    const int dims = s.k.dimensions;
    const double l0 = s.k.model.spacing;
    const auto motions = s.motionAt(0.05);  // the tank 11 mm to +x, at 0.2 m/s
    Particles input = shaken(s);
    for (std::size_t i = 0; i < input.size(); i += 5)
        if (input.type[i] == MPS_FLUID) {
            input.x[i] -= 1.5 * l0;
            (dims == 3 ? input.z[i] : input.y[i]) += vertical * 1.5 * l0;
        }
    EXPECT_GT(fluidInWalls(s, motions, input, precision.tolerance), movedInAtLeast);
    BothBackends both(s, input, precision.name);
    both.run([&](Backend& b) {
        b.correctByPressure(1e-5);
        b.keepOutOfWalls(motions);
    });
    const auto [want, got] = both.states(input);
    EXPECT_EQ(fluidInWalls(s, motions, want, precision.tolerance), 0);
    EXPECT_EQ(fluidInWalls(s, motions, got, precision.tolerance), 0);
    const Difference d = compare(want, got, both.l0);
    print(what, d);
    EXPECT_LT(d.position, precision.tolerance);
    EXPECT_LT(d.velocity, precision.tolerance);
}

}  // namespace

// Issue 12, finding 12: fluid moved into the floor, the side walls and the
// corners of the shaken tank (placed by its motion) comes back out the same
// on both backends, and none is left inside.
TEST(DeviceStage, KeepingTheFluidOutOfTheWallsMatchesTheReference) {
    for (int dims : {2, 3})
        for (const Precision& precision : precisions) {
            SCOPED_TRACE(std::to_string(dims) + "D, " + precision.name);
            expectKeptOutOfWalls(shakenTank(dims), precision, -1, 20, "keeping out of the walls");
        }
}

// The same with a lid (shape container; lid yes;): water against the lid of
// the shaken closed tank, a fifth of it moved up into the lid and to -x.
TEST(DeviceStage, KeepingTheFluidOutOfALidMatchesTheReference) {
    for (int dims : {2, 3})
        for (const Precision& precision : precisions) {
            SCOPED_TRACE(std::to_string(dims) + "D, " + precision.name);
            auto files = smallCase2D();
            files["system/mpsSchemes"] = "collision { enabled yes; }\n";
            files["constant/dynamicMotionDict"] =
                "shake { type oscillatingLinear; amplitude (0.02 0 0); omega 12; phase 0; }\n";
            files["system/particleDict"] =
                dims == 3 ? "dimensions 3;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0 0.05); "
                            "max (0.08 0.06 0.1); }\n tank { type wall; shape container; min (0 0 0); max (0.1 0.06 0.1); "
                            "lid yes; motion shake; }\n}\n"
                          : "dimensions 2;\nspacing 0.005;\nregions {\n water { type fluid; shape box; min (0 0.05); "
                            "max (0.1 0.1); }\n tank { type wall; shape container; min (0 0); max (0.12 0.1); lid yes; "
                            "motion shake; }\n}\n";
            if (dims == 3) files["constant/g"] = "value (0 0 -9.81);\n";
            const CaseSetup s(writeCase("stage-lid-" + std::to_string(dims) + "d", files));
            ASSERT_EQ(s.k.solids[0].kind, MPS_SOLID_CLOSED_CONTAINER);
            expectKeptOutOfWalls(s, precision, +1, 10, "keeping out of the lid");
        }
}

TEST(DeviceStage, ShiftingMatchesTheReference) {
    for (int dims : {2, 3})
        for (const Precision& precision : precisions) {
            SCOPED_TRACE(std::to_string(dims) + "D, " + precision.name);
            const CaseSetup s = shakenTank(dims, "shifting { type fickian; coefficient 0.05; }\n");
            const Particles input = shaken(s);
            BothBackends both(s, input, precision.name);
            both.run([&](Backend& b) { b.shift(); });
            const auto [want, got] = both.states(input);
            int shifted = 0;
            for (std::size_t i = 0; i < input.size(); ++i)
                shifted += std::hypot(want.x[i] - input.x[i], want.y[i] - input.y[i], want.z[i] - input.z[i]) >
                           1e-3 * both.l0;
            EXPECT_GT(shifted, 20);
            EXPECT_GT(largestVelocityChange(input, want), 1e-3);
            const Difference d = compare(want, got, both.l0);
            print("shifting", d);
            EXPECT_LT(d.position, precision.tolerance);
            EXPECT_LT(d.velocity, precision.tolerance);
        }
}

TEST(DeviceStage, NumberDensityAndSurfaceMatchTheReference) {
    for (const std::string& kernel : kernelChoices().keywords())
        for (const std::string& surface : surfaceDetectionChoices().keywords()) {
            SCOPED_TRACE("kernel " + kernel + ", surface " + surface);
            const CaseSetup s =
                shakenTank(2, "kernel " + kernel + ";\nsurfaceDetection { type " + surface + "; }\n");
            const Particles input = shaken(s);
            BothBackends both(s, input, "double");
            both.run([&](Backend& b) { b.numberDensityAndSurface(); });
            const auto [want, got] = both.states(input);
            int surfaces = 0;
            double differs = 0;
            for (std::size_t i = 0; i < input.size(); ++i) {
                ASSERT_NEAR(got.n[i], want.n[i], 1e-12 * want.n[i]) << "particle " << i;
                differs = std::max(differs, std::fabs(got.n[i] - want.n[i]) / want.n[i]);
                ASSERT_EQ(got.surface[i], want.surface[i]) << "particle " << i;
                surfaces += want.surface[i];
            }
            std::printf("number density: largest relative difference %.2e, %d surface particles alike\n",
                        differs, surfaces);
            EXPECT_GT(surfaces, 20);
            EXPECT_LT(surfaces, static_cast<int>(s.particles.count(ParticleType::Fluid)));
        }
}

TEST(DeviceStage, PressureSourceMatchesTheReference) {
    // Each source, and the mixed one with a reference step far above the step, where its gamma is ~0.
    std::vector<std::string> sources;
    for (const std::string& source : pressureSourceChoices().keywords()) sources.push_back(source + "; gamma 0.05");
    sources.push_back("mixed; gamma 0.05; referenceDeltaT 1");
    for (const std::string& source : sources)
        for (const Precision& precision : precisions) {
            SCOPED_TRACE("source " + source + ", " + precision.name);
            const auto [want, got] = assembledOnBoth(
                shakenTank(2, "pressureSource { type " + source + "; }\n"), precision.name);
            // The source is the right-hand side of the rows in the equation (b = -source).
            ASSERT_EQ(got.inEquation, want.inEquation);
            double largest = 0;
            for (double b : want.rhs) largest = std::max(largest, std::fabs(b));
            EXPECT_GT(largest, 1e3);
            double differs = 0;
            for (std::size_t i = 0; i < want.rows(); ++i) {
                ASSERT_NEAR(got.rhs[i], want.rhs[i], precision.tolerance * largest) << "row " << i;
                differs = std::max(differs, std::fabs(got.rhs[i] - want.rhs[i]) / largest);
            }
            std::printf("pressure source: largest difference %.2e of the largest\n", differs);
        }
}

TEST(DeviceStage, PressureRowsMatchTheReference) {
    for (const std::string& kernel : kernelChoices().keywords())
        for (const std::string& laplacian : pressureLaplacianChoices().keywords())
        for (const Precision& precision : precisions) {
            SCOPED_TRACE("kernel " + kernel + ", pressure Laplacian " + laplacian + ", " + precision.name);
            const auto [want, got] = assembledOnBoth(
                shakenTank(2, "kernel " + kernel + ";\npressureLaplacian { type " + laplacian + "; }\n"),
                precision.name);
            ASSERT_EQ(got.rowStart, want.rowStart);
            ASSERT_EQ(got.column, want.column);
            ASSERT_EQ(got.inEquation, want.inEquation);
            EXPECT_EQ(got.unconnectedRows, want.unconnectedRows);
            int inEquation = 0;
            double differs = 0;
            for (std::size_t i = 0; i < want.rows(); ++i) {
                inEquation += want.inEquation[i];
                double scale = 0;  // the diagonal, or the largest entry of a p = 0 row
                for (int e = want.rowStart[i]; e < want.rowStart[i + 1]; ++e)
                    scale = std::max(scale, std::fabs(want.value[e]));
                for (int e = want.rowStart[i]; e < want.rowStart[i + 1]; ++e) {
                    ASSERT_NEAR(got.value[e], want.value[e], precision.tolerance * scale) << "row " << i;
                    differs = std::max(differs, std::fabs(got.value[e] - want.value[e]) / scale);
                }
            }
            std::printf("pressure rows: largest difference %.2e of the row's largest entry\n", differs);
            EXPECT_GT(inEquation, 100);
        }
}

// A closed tank full of water has no surface particle: every row of the equation is cut off from the surface
// and takes the doubled diagonal (formulas/PressureEquation.h), on the device as on the reference, in both
// precisions. In single the rows' diagonals are rounded to float: the reach's seed must come from the sums
// before that rounding, or rows that touch no surface pass for ones that do.
TEST(DeviceStage, RowsOfAClosedFullTankAreAllCutOffFromTheSurface) {
    auto files = smallCase2D();
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.005;\nregions {\n water { type fluid; shape box; min (0 0); max (0.06 "
        "0.04); }\n tank { type wall; shape container; min (0 0); max (0.06 0.04); lid yes; }\n}\n";
    const CaseSetup s(writeCase("stage-closed-full", files));
    for (const Precision& precision : precisions) {
        SCOPED_TRACE(precision.name);
        BothBackends both(s, s.particles, precision.name);
        both.run([&](Backend& b) {
            b.pressureSource(5e-4);
            b.assemblePressureEquation();
        });
        const PressureSystem want = both.reference.lastPressureSystem(), got = both.device->lastPressureSystem();
        int inEquation = 0;
        for (int in : want.inEquation) inEquation += in;
        EXPECT_GT(inEquation, 50);
        EXPECT_EQ(want.unconnectedRows, static_cast<std::size_t>(inEquation));
        EXPECT_EQ(got.unconnectedRows, want.unconnectedRows);
    }
}

// surfacePressure extrapolated: the surface rows' values from the shaken
// pressure (formulas/SurfacePressure.h), and the interior rows' right sides
// that take them in, as the reference has them.
TEST(DeviceStage, SurfacePressureMatchesTheReference) {
    for (int dims : {2, 3})
        for (const Precision& precision : precisions) {
            SCOPED_TRACE(std::to_string(dims) + "D, " + precision.name);
            const auto [want, got] =
                assembledOnBoth(shakenTank(dims, "surfacePressure { type extrapolated; }\n"), precision.name);
            ASSERT_EQ(got.inEquation, want.inEquation);
            double largest[2] = {0, 0};  // of the surface values and of the other rows' right sides
            for (std::size_t i = 0; i < want.rows(); ++i)
                largest[want.inEquation[i]] = std::max(largest[want.inEquation[i]], std::fabs(want.rhs[i]));
            EXPECT_GT(largest[0], 10.0);  // Pa: the surface takes values
            double differs[2] = {0, 0};
            for (std::size_t i = 0; i < want.rows(); ++i) {
                const int in = want.inEquation[i];
                ASSERT_NEAR(got.rhs[i], want.rhs[i], precision.tolerance * largest[in]) << "row " << i;
                differs[in] = std::max(differs[in], std::fabs(got.rhs[i] - want.rhs[i]) / largest[in]);
            }
            std::printf("surface pressure: largest difference %.2e of the largest value, %.2e of the largest "
                        "right side\n",
                        differs[0], differs[1]);
        }
}

TEST(DeviceStage, PressureCorrectionMatchesTheReference) {
    for (int dims : {2, 3})
        for (const std::string& gradient : pressureGradientChoices().keywords())
            for (const Precision& precision : precisions) {
                SCOPED_TRACE(std::to_string(dims) + "D, gradient " + gradient + ", " + precision.name);
                const CaseSetup s = shakenTank(dims, "pressureGradient { type " + gradient + "; }\n");
                const Particles input = shaken(s);
                BothBackends both(s, input, precision.name);
                const double dt = 5e-4;
                both.run([&](Backend& b) { b.correctByPressure(dt); });
                const auto [want, got] = both.states(input);
                EXPECT_GT(largestVelocityChange(input, want), 1e-3);
                const Difference d = compare(want, got, both.l0);
                print("pressure correction", d);
                EXPECT_LT(d.position, precision.tolerance);
                EXPECT_LT(d.velocity, precision.tolerance);
            }
}
