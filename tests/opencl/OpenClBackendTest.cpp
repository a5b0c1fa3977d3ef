// The OpenCL backend against the cpu reference on the same input, stage by
// stage and for whole steps, on the default device (in CI: PoCL's CPU
// device), in double and single precision.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "Lattice.hpp"
#include "formulas/Multigrid.h"
#include "OnDevice.hpp"
#include "OpenClDevices.hpp"
#include "ProgramOptions.hpp"
#include "TestCase.hpp"
#include "io/RestartState.hpp"
#include "mps/PressureSolver.hpp"
#include "mps/ReferenceBackend.hpp"

using namespace mps;
using namespace mps::test;

namespace {

// Runs `steps` steps of `dt` on both backends from the case's initial state.
Difference runBoth(const CaseSetup& s, int steps, double dt, const std::string& precision) {
    ReferenceBackend reference(s.k);
    auto device = openCl(s, precision);
    reference.setState(s.particles);
    device->setState(s.particles);
    for (int step = 1; step <= steps; ++step) {
        const auto motions = s.motionAt(step * dt);
        const StepReport a = reference.advance(dt, motions), b = device->advance(dt, motions);
        EXPECT_EQ(a.badParticle, b.badParticle);
        EXPECT_TRUE(b.pressure.converged);
    }
    Particles want = s.particles, got = s.particles;
    reference.getState(want);
    device->getState(got);
    const Difference d = compare(want, got, s.k.model.spacing);
    std::printf("%s, %d steps, %s: largest difference in position %.2e l0, velocity %.2e, pressure %.2e\n",
                s.c.name.c_str(), steps, precision.c_str(), d.position, d.velocity, d.pressure);
    return d;
}

}  // namespace

TEST(OpenClBackend, ListsDevices) {
    std::ostringstream out;
    listOpenClDevices(out);
    EXPECT_NE(out.str().find("device 0:"), std::string::npos) << out.str();
}

namespace {

// Constants of a lattice of spacing 0.01 m in a domain around a box of 0.25 m...
StepConstants boxConstants(int dims) {
    StepConstants k = test::latticeConstants(dims, 0.01);
    k.domainMin = {-0.05, -0.05, -0.05};
    k.domainMax = {0.45, 0.35, 0.3};
    return k;
}

// ... and `count` fluid particles at random in that box.
Particles randomParticles(int dims, int count, std::mt19937& random) {
    std::uniform_real_distribution<double> coordinate(0, 0.25);
    Particles p;
    p.dimensions = dims;
    for (int i = 0; i < count; ++i)
        p.add(coordinate(random), coordinate(random), dims == 3 ? coordinate(random) : 0, ParticleType::Fluid, -1);
    return p;
}

}  // namespace

TEST(OpenClBackend, NeighbourSetsMatchBruteForce) {
    for (int dims : {2, 3}) {
        const StepConstants k = boxConstants(dims);
        std::mt19937 random(3);
        const Particles p = randomParticles(dims, dims == 3 ? 4000 : 2500, random);
        const double radius = k.model.largestRadius();
        for (int reach : {1, 2}) {  // the GPU and the CPU-device cell sizes
            const auto sets = openClNeighbours(device(), k, p, radius, reach);
            std::size_t pairs = 0;
            for (std::size_t i = 0; i < p.size(); ++i) {
                std::vector<int> brute;
                for (std::size_t j = 0; j < p.size(); ++j)
                    if (j != i && std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]) <= radius)
                        brute.push_back(static_cast<int>(j));
                std::vector<int> found = sets[i];
                std::sort(found.begin(), found.end());
                ASSERT_EQ(found, brute) << dims << "D particle " << i << ", reach " << reach;
                pairs += brute.size();
            }
            EXPECT_GT(pairs, 5 * p.size());
        }
    }
}

// The sorted order holds each particle of p once.
static void expectEachParticleOnce(const CellOrder& order, const Particles& p) {
    ASSERT_EQ(order.ids.size(), p.size());
    std::vector<int> all = order.ids;
    std::sort(all.begin(), all.end());
    std::vector<int> want = p.id;
    std::sort(want.begin(), want.end());
    EXPECT_EQ(all, want);
}

// The cell sort's order: by cell, and by id inside a cell (sortWithinCells on CPU devices, rankWithinCells on GPUs),
// so that a run does not depend on the order in which the atomics filled the cells. Ids shuffled against the
// positions, and two runs of the sort: the same order. (A GPU's layout orders by the column's axis by default:
// CLMPS_COLUMN_ORDER=0 for the cell's order.)
TEST(OpenClBackend, CellSortOrdersEachCellById) {
    const ScopedEnvironment cellOrder("CLMPS_COLUMN_ORDER", "0");
    for (int dims : {2, 3}) {
        const StepConstants k = boxConstants(dims);
        std::mt19937 random(5);
        Particles p = randomParticles(dims, 3000, random);
        std::shuffle(p.id.begin(), p.id.end(), random);
        for (int reach : {1, 2}) {  // the GPU and the CPU-device layouts
            SCOPED_TRACE(std::to_string(dims) + "D, reach " + std::to_string(reach));
            const CellOrder order = openClCellOrder(device(), k, p, reach);
            expectEachParticleOnce(order, p);
            std::size_t cellsWithSeveral = 0;
            for (std::size_t c = 0; c + 1 < order.cellStart.size(); ++c) {
                const auto begin = order.ids.begin() + order.cellStart[c];
                const auto end = order.ids.begin() + order.cellStart[c + 1];
                EXPECT_TRUE(std::is_sorted(begin, end)) << "cell " << c;
                cellsWithSeveral += end - begin > 1;
            }
            EXPECT_GT(cellsWithSeveral, 50u);
            EXPECT_EQ(openClCellOrder(device(), k, p, reach).ids, order.ids);
        }
    }
}

// The same with the cells' particles in the column's order (CLMPS_COLUMN_ORDER=1, a GPU's layout): by z in 3D, y
// in 2D, then id, so that a column's run of cells is in that order end to end (grid.cl's walks search it).
TEST(OpenClBackend, ColumnOrderSortsEachCellByTheColumnsAxis) {
    const ScopedEnvironment columns("CLMPS_COLUMN_ORDER", "1");
    for (int dims : {2, 3}) {
        SCOPED_TRACE(std::to_string(dims) + "D");
        const StepConstants k = boxConstants(dims);
        std::mt19937 random(7);
        Particles p = randomParticles(dims, 3000, random);
        std::shuffle(p.id.begin(), p.id.end(), random);
        std::map<int, double> at;  // the column's axis, by id
        for (std::size_t i = 0; i < p.size(); ++i) at[p.id[i]] = dims == 3 ? p.z[i] : p.y[i];
        const CellOrder order = openClCellOrder(device(), k, p, 1);
        expectEachParticleOnce(order, p);
        const auto before = [&](int a, int b) { return at[a] < at[b] || (at[a] == at[b] && a < b); };
        std::size_t cellsWithSeveral = 0, notById = 0;
        for (std::size_t c = 0; c + 1 < order.cellStart.size(); ++c) {
            const auto begin = order.ids.begin() + order.cellStart[c];
            const auto end = order.ids.begin() + order.cellStart[c + 1];
            EXPECT_TRUE(std::is_sorted(begin, end, before)) << "cell " << c;
            cellsWithSeveral += end - begin > 1;
            notById += !std::is_sorted(begin, end);
        }
        EXPECT_GT(cellsWithSeveral, 50u);
        EXPECT_GT(notById, 10u);  // the order is the axis's, not the ids'
        EXPECT_EQ(openClCellOrder(device(), k, p, 1).ids, order.ids);
    }
}

TEST(OpenClBackend, NumberDensityAndSurfaceMatchTheReference) {
    CaseSetup s(tutorial("damBreak2D"));
    ReferenceBackend reference(s.k);
    reference.setState(s.particles);
    Particles want = s.particles;
    reference.getState(want);
    for (const char* precision : {"double", "single"}) {
        auto device = openCl(s, precision);
        device->setState(s.particles);
        Particles got = s.particles;
        device->getState(got);
        // single: positions rounded to float (1e-8 m, 3e-6 l0) move n by ~1e-6.
        const double tolerance = std::string(precision) == "double" ? 1e-13 : 1e-5;
        int surfaces = 0;
        for (std::size_t i = 0; i < want.size(); ++i) {
            ASSERT_NEAR(got.n[i], want.n[i], tolerance) << precision << " particle " << i;
            ASSERT_EQ(got.surface[i], want.surface[i]) << precision << " particle " << i;
            surfaces += want.surface[i];
        }
        EXPECT_GT(surfaces, 100);
    }
}

static std::map<std::string, std::string> movingTank3D();

// The matrix after a step, in 2D and 3D, in this device's layout and in a GPU's (CLMPS_LAYOUT=gpu: fillRows
// with ROW_LANES work-items a row), there with fillRows's columns cut to the Laplacian's radius (the default) and
// whole (CLMPS_COLUMN_ORDER=2): the same entries in the same order, the values and sources to rounding. (A column
// cut too short leaves entries of its rows unwritten: the test fails, or the download does.)
TEST(OpenClBackend, PressureMatrixMatchesTheReference) {
    for (const char* layout : {"device", "gpu", "gpu, fillRows's columns whole"}) {
        for (const std::filesystem::path& dir :
             {tutorial("damBreak2D"), test::writeCase("opencl-3d-matrix", movingTank3D())}) {
            const CaseSetup s(dir);
            SCOPED_TRACE(s.c.name + ", layout " + layout);
            ReferenceBackend reference(s.k);
            std::unique_ptr<Backend> device;
            if (std::string(layout) != "device") {
                const ScopedEnvironment gpu("CLMPS_LAYOUT", "gpu");
                const ScopedEnvironment runs("CLMPS_COLUMN_ORDER", std::string(layout) == "gpu" ? "1" : "2");
                device = openCl(s);
            } else {
                device = openCl(s);
            }
            reference.setState(s.particles);
            device->setState(s.particles);
            reference.advance(1e-4, s.motionAt(1e-4));
            device->advance(1e-4, s.motionAt(1e-4));
            const PressureSystem want = reference.lastPressureSystem(), got = device->lastPressureSystem();
            ASSERT_EQ(got.rowStart, want.rowStart);
            ASSERT_EQ(got.column, want.column);
            ASSERT_EQ(got.inEquation, want.inEquation);
            double largestRhs = 0;
            for (double b : want.rhs) largestRhs = std::max(largestRhs, std::fabs(b));
            for (std::size_t i = 0; i < want.rows(); ++i) {
                const double diagonal = want.value[want.rowStart[i]];  // any entry of the row sets the scale
                for (int e = want.rowStart[i]; e < want.rowStart[i + 1]; ++e)
                    ASSERT_NEAR(got.value[e], want.value[e], 1e-12 * std::fabs(diagonal) + 1e-12) << "row " << i;
                // The source is rho/dt^2 (n* - n0)/n0 plus the divergence: n* - n0 cancels
                // to ~1e-16 n0, times rho/dt^2 = 1e11.
                ASSERT_NEAR(got.rhs[i], want.rhs[i], 1e-9 * largestRhs) << "row " << i;
            }
        }
    }
}

// The pressure system of a case's first step on the reference, and the multigrid's aggregates from the
// particles where they are after the step: the matrix was made a pressure correction earlier, and its pairs'
// cells are still the same or adjacent (an entry two cells apart would be left out of the coarse operators on
// both backends).
static std::pair<PressureSystem, CellAggregates> firstPressureSystem(const CaseSetup& s, double dt) {
    ReferenceBackend reference(s.k);
    reference.setState(s.particles);
    reference.advance(dt, s.motionAt(dt));
    PressureSystem sys = reference.lastPressureSystem();
    Particles after = s.particles;
    reference.getState(after);
    CellAggregates aggregates =
        aggregateRows(after.x, after.y, after.z, sys.inEquation, s.k.particlesMin, s.k.particlesMax,
                      mps_multigrid_cell_size(s.k.model.largestRadius()), s.k.dimensions);
    return {std::move(sys), std::move(aggregates)};
}

TEST(OpenClBackend, SolversAgreeWithTheDirectSolve) {
    CaseSetup s(tutorial("hydrostaticTank2D"));
    const auto [sys, aggregates] = firstPressureSystem(s, 2e-4);
    // The exact solution: SuiteSparse where clMPS has it, else CG to 1e-14.
    PressureSolverSettings exact;
#ifdef MPS_WITH_SUITESPARSE
    exact.solver = "direct";
#else
    exact.solver = "CG";
#endif
    exact.tolerance = 1e-14;
    exact.maxIter = 10000;
    std::vector<double> want(sys.rows(), 0.0);
    PressureSolver(exact).solve(sys, want);
    double norm = 0;
    for (double v : want) norm += v * v;
    norm = std::sqrt(norm);
    // Lanes per matrix row: the device's choice, and the GPU layouts (1 row in 8 or 32 work-items).
    for (std::size_t lanes : {0, 8, 32})
        for (const char* precision : {"double", "single"})
            for (const char* solver : {"BiCGSTAB", "CG"})
              for (const char* preconditioner : {"Jacobi", "multigrid", "multigrid coarseFirst"}) {
                SCOPED_TRACE(std::to_string(lanes) + " lanes per row, " + preconditioner);
                PressureSolverSettings settings;
                settings.solver = solver;
                settings.preconditioner = std::string(preconditioner).substr(0, std::string(preconditioner).find(' '));
                if (std::string(preconditioner) == "multigrid coarseFirst")
                    settings.multigrid = multigridDefaults("coarseFirst");  // its residuals from A P, no products
                // single: the matrix is stored in float, the solver's vectors in double.
                settings.tolerance = 1e-10;
                settings.maxIter = 5000;
                std::vector<double> p(sys.rows(), 0.0);
                const PressureSolveReport r = openClSolve(device(precision), settings, sys, p, lanes, &aggregates);
                EXPECT_TRUE(r.converged) << precision << " " << solver << " residual " << r.finalResidual;
                if (std::string(preconditioner) != "Jacobi" && std::string(precision) == "double") {
                    // The same preconditioner as the reference's takes as many iterations, give or take
                    // rounding (a cycle that differed, still positive definite, would converge, more slowly).
                    std::vector<double> q(sys.rows(), 0.0);
                    const PressureSolveReport cpu = PressureSolver(settings).solve(sys, q, &aggregates);
                    EXPECT_NEAR(r.iterations, cpu.iterations, 1 + cpu.iterations / 10) << solver;
                }
                EXPECT_NEAR(r.initialResidual, 1.0, 1e-6);
                if (std::string(precision) == "double")
                    EXPECT_NEAR(relativeResidual(sys, p), r.finalResidual, 1e-3 * r.finalResidual + 1e-12);
                else  // the device's residual is of the system rounded to float
                    EXPECT_LT(relativeResidual(sys, p), 1e-4);
                double error = 0;
                for (std::size_t i = 0; i < p.size(); ++i) error += (p[i] - want[i]) * (p[i] - want[i]);
                // cond(A) ~ 1e3 here: the error is at most ~1e3 times the residual; in
                // single the system itself is rounded to float (1e-7 relative).
                const double bound = std::string(precision) == "double" ? 1e3 * settings.tolerance : 1e-4;
                EXPECT_LT(std::sqrt(error) / norm, bound) << precision << " " << solver;
            }
}

// CG with Jacobi in a GPU's layout, in one launch for the whole solve (cgOneGroup, a benchmark switch, off by
// default since an H200 timed it slower; in work-groups of 256 and of 1,024, NVIDIA's default) and in launches
// per iteration (CLMPS_ONE_LAUNCH_ROWS=0): the same solution, and the one launch stops at the iteration that
// converged, where the per-iteration loop reads the residual one iteration behind: it stops there too where the
// residuals' rate foretold it and it waited for that iteration's, else one past it.
TEST(OpenClBackend, CgInOneLaunchAgreesWithTheLaunchesPerIteration) {
    const auto [sys, aggregates] = firstPressureSystem(CaseSetup(tutorial("hydrostaticTank2D")), 2e-4);
    PressureSolverSettings settings;
    settings.solver = "CG";
    settings.preconditioner = "Jacobi";
    settings.tolerance = 1e-10;
    settings.maxIter = 5000;
    std::vector<double> want(sys.rows(), 0.0);
    const PressureSolveReport cpu = PressureSolver(settings).solve(sys, want);
    double norm = 0;
    for (double v : want) norm += v * v;
    for (const char* group : {"256", "1024"})
      for (std::size_t lanes : {8, 32})
        for (const char* precision : {"double", "single"}) {
            SCOPED_TRACE(std::to_string(lanes) + " lanes per row, " + precision + ", one group of " + group);
            const ScopedEnvironment items("CLMPS_ONE_GROUP", group);
            PressureSolveReport report[2];
            std::vector<double> p[2];
            for (int one = 0; one < 2; ++one) {
                const ScopedEnvironment rows("CLMPS_ONE_LAUNCH_ROWS", one ? std::to_string(sys.rows()) : "0");
                p[one].assign(sys.rows(), 0.0);
                report[one] = openClSolve(device(precision), settings, sys, p[one], lanes, &aggregates);
                EXPECT_TRUE(report[one].converged) << one << " residual " << report[one].finalResidual;
            }
            EXPECT_GE(report[0].iterations, report[1].iterations);
            EXPECT_LE(report[0].iterations, report[1].iterations + 1);
            if (std::string(precision) == "double") {
                EXPECT_NEAR(report[1].iterations, cpu.iterations, 1 + cpu.iterations / 20);
                EXPECT_NEAR(relativeResidual(sys, p[1]), report[1].finalResidual, 1e-3 * report[1].finalResidual);
            }
            double error = 0;
            for (std::size_t i = 0; i < sys.rows(); ++i) error += (p[1][i] - want[i]) * (p[1][i] - want[i]);
            EXPECT_LT(std::sqrt(error / norm), std::string(precision) == "double" ? 1e-7 : 1e-4);
        }
}

// The multigrid's launches per level (a GPU's, on a large case) on a 3D hierarchy, with one sweep a cycle the
// fused ones (multigridStartResidual, multigridProlongSweep): every level in them (8 lanes a row set no level
// into the one work-group's launch), and level 1 in them above the rest in the one work-group's launch (32 lanes,
// the threshold at level 2's size). The same cycle as the reference's takes as many iterations; one that is
// weaker, still positive definite (a post-sweep of half the omega), takes 1.5-2 times as many (here and in the
// 2D solves of SolversAgreeWithTheDirectSolve).
TEST(OpenClBackend, MultigridLevelLaunchesIn3DTakeTheReferencesIterations) {
    const auto [sys, aggregates] =
        firstPressureSystem(CaseSetup(test::writeCase("opencl-3d-multigrid-levels", movingTank3D())), 5e-4);
    std::size_t level2 = 1;
    for (int n : aggregates.cells) level2 *= static_cast<std::size_t>(n + 1) / 2;
    ASSERT_GT(level2, 1u);
    const ScopedEnvironment threshold("CLMPS_MULTIGRID_ONE_LAUNCH_CELLS", std::to_string(level2));
    for (const char* group : {"256", "1024"})  // the one-launch cycle's work-items: elsewhere's, NVIDIA's
    for (const std::size_t lanes : {8, 32})
      for (const char* cycle : {"smoothFirst", "coarseFirst"}) {
        SCOPED_TRACE(std::to_string(lanes) + " lanes, " + cycle + ", one group of " + group);
        const ScopedEnvironment items("CLMPS_ONE_GROUP", group);
        PressureSolverSettings settings;
        settings.solver = "CG";
        settings.preconditioner = "multigrid";
        settings.multigrid = multigridDefaults(cycle);
        settings.tolerance = 1e-10;
        settings.maxIter = 5000;
        std::vector<double> p(sys.rows(), 0.0), q(sys.rows(), 0.0);
        const PressureSolveReport r = openClSolve(device("double"), settings, sys, p, lanes, &aggregates);
        const PressureSolveReport cpu = PressureSolver(settings).solve(sys, q, &aggregates);
        EXPECT_TRUE(r.converged);
        EXPECT_GT(cpu.iterations, 5);
        EXPECT_NEAR(r.iterations, cpu.iterations, 1 + cpu.iterations / 10);
        EXPECT_NEAR(relativeResidual(sys, p), r.finalResidual, 1e-3 * r.finalResidual + 1e-12);
    }
}

// A tutorial with its pressure solved to `tolerance` instead of its own
// (1e-3 and 1e-4, from RESULTS.md's run time against error: enough for the
// flow, too loose to compare two backends' last digits).
static CaseSetup solvedTo(double tolerance, CaseSetup s) {
    s.k.model.solver.tolerance = tolerance;
    return s;
}

// Whole steps of the tutorials. Both solve the pressure to 1e-8 but stop at
// different iterates (different sums, Eigen vs the device programs), so they
// differ by up to ~1e-8 cond(A) in p; positions move by dt^2/rho grad p.
// The dam break's BiCGSTAB over radii of 3.5 l0 ends 6e-9 l0 apart after
// 40 steps (2e-10 with the radii of 2.1 and 3.1 it had before).
TEST(OpenClBackend, DamBreakStepsMatchTheReferenceInDouble) {
    const Difference d = runBoth(solvedTo(1e-8, CaseSetup(tutorial("damBreak2D"))), 40, 2e-4, "double");
    EXPECT_LT(d.position, 2e-8);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
}

TEST(OpenClBackend, HydrostaticStepsMatchTheReferenceInDouble) {
    const Difference d =
        runBoth(solvedTo(1e-8, CaseSetup(tutorial("hydrostaticTank2D"))), 40, 2e-4, "double");
    EXPECT_LT(d.position, 1e-9);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
}

// The collision walks the cells sorted at the step's start while no particle can have moved farther than their
// slack (OpenClBackend::collide): two particles of the still tank sent at each other at 4 m/s, so that they
// close within the collision distance at the third step, collide on the device as on the reference.
TEST(OpenClBackend, ParticlesThatMovedSinceTheSortStillCollide) {
    CaseSetup s = solvedTo(1e-8, CaseSetup(tutorial("hydrostaticTank2D")));
    const double l0 = s.k.model.spacing, dt = 2e-4;
    std::size_t a = 0, b = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {  // a fluid particle near (0.2, 0.1), and its right one
        const double d = std::hypot(s.particles.x[i] - 0.2, s.particles.y[i] - 0.1);
        if (s.particles.type[i] == static_cast<int>(ParticleType::Fluid) && d < best) best = d, a = i;
    }
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        if (std::fabs(s.particles.x[i] - s.particles.x[a] - l0) < 1e-9 &&
            std::fabs(s.particles.y[i] - s.particles.y[a]) < 1e-9)
            b = i;
    ASSERT_NE(b, 0u);
    s.particles.x[b] = s.particles.x[a] + 0.95 * l0;
    s.particles.u[a] = 2;
    s.particles.u[b] = -2;
    const double closing = 4 * dt / l0, distance = s.k.model.collisionDistance / l0;
    ASSERT_LT(0.95 - 3 * closing, distance);  // within it at the third step,
    ASSERT_GT(0.95 - 2 * closing, distance);  // not before
    const Difference d = runBoth(s, 4, dt, "double");
    EXPECT_LT(d.position, 1e-9);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
    {
        // The same pair one above the other in a GPU's layout, where each cell's particles are in the order of
        // the column's axis (y) and the walk searches the columns' runs by positions they have moved from.
        CaseSetup up = s;
        Particles& q = up.particles;
        q.x[b] = q.x[a] + l0;
        q.u[a] = q.u[b] = 0;
        std::size_t c = 0;
        for (std::size_t i = 0; i < q.size(); ++i)
            if (std::fabs(q.x[i] - q.x[a]) < 1e-9 && std::fabs(q.y[i] - q.y[a] - l0) < 1e-9) c = i;
        ASSERT_NE(c, 0u);
        q.y[c] = q.y[a] + 0.95 * l0;
        q.v[a] = 2;
        q.v[c] = -2;
        const ScopedEnvironment gpu("CLMPS_LAYOUT", "gpu");
        const Difference g = runBoth(up, 4, dt, "double");
        EXPECT_LT(g.position, 1e-9);
        EXPECT_LT(g.velocity, 1e-6);
        EXPECT_LT(g.pressure, 1e-5);
    }
    // A particle at 40 m/s moves 1.6 spacings a step, past the slack: the sort is made, and the particles it
    // runs into see it (without the sort they would look for it in the cell it left).
    s.particles.u[b] = 0;
    s.particles.x[b] = s.particles.x[a] + l0;
    s.particles.u[a] = 40;
    // (The two backends' solves part at 4.5e-6 l0 in this violent start; without the sort they part at 12 l0.)
    const Difference fast = runBoth(s, 3, dt, "double");
    EXPECT_LT(fast.position, 1e-4);
    EXPECT_LT(fast.velocity, 1e-5);
}

// On CPU devices the walks after the number density take the particles near each one from a list of at most
// NEAR_CAPACITY (grid.cl); one with more walks the cells. Here a disc of the still tank is squeezed to half
// its radius, so that the particles in its middle have about four times the lattice's neighbours, and the
// steps must still match the reference's as the tank's own do.
TEST(OpenClBackend, ParticlesWithMoreNeighboursThanTheListHoldsWalkTheCells) {
    CaseSetup s = solvedTo(1e-8, CaseSetup(tutorial("hydrostaticTank2D")));
    const double l0 = s.k.model.spacing, cx = 0.2, cy = 0.1, radius = 8 * l0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const double dx = s.particles.x[i] - cx, dy = s.particles.y[i] - cy;
        if (s.particles.type[i] == static_cast<int>(ParticleType::Fluid) && std::hypot(dx, dy) < radius) {
            s.particles.x[i] = cx + 0.5 * dx;
            s.particles.y[i] = cy + 0.5 * dy;
        }
    }
    const double reach = s.k.model.largestRadius();
    int over = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        int near = 0;
        for (std::size_t j = 0; j < s.particles.size(); ++j)
            near += std::hypot(s.particles.x[j] - s.particles.x[i], s.particles.y[j] - s.particles.y[i]) < reach;
        over += near > nearCapacityFor(s.k);
    }
    std::printf("%d particles with more than %d near\n", over, nearCapacityFor(s.k));
    EXPECT_GT(over, 20);
    const Difference d = runBoth(s, 3, 1e-5, "double");
    EXPECT_LT(d.position, 1e-9);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
}

// In single precision positions are rounded to float every step (3e-6 l0 at
// x ~ 0.3 m) and the matrix to 1e-7: after 40 steps ~1e-4 l0.
TEST(OpenClBackend, DamBreakStepsMatchTheReferenceInSingle) {
    const Difference d = runBoth(solvedTo(1e-8, CaseSetup(tutorial("damBreak2D"))), 40, 2e-4, "single");
    EXPECT_LT(d.position, 1e-3);
    EXPECT_LT(d.velocity, 1e-2);
    EXPECT_LT(d.pressure, 1e-2);
}

// A small 3D tank shaken sideways and up and down.
std::map<std::string, std::string> movingTank3D() {
    auto files = test::smallCase2D();
    files["system/particleDict"] =
        "dimensions 3;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0 0); max (0.08 "
        "0.06 0.05); }\n"
        " tank { type wall; shape container; min (0 0 0); max (0.1 0.06 0.1); motion shake; }\n}\n";
    files["constant/g"] = "value (0 0 -9.81);\n";
    files["constant/dynamicMotionDict"] =
        "shake { type oscillatingLinear; amplitude (0.02 0 0.004); omega 12; phase -1.5707963; }\n";
    return files;
}

TEST(OpenClBackend, MovingTankIn3DMatchesTheReference) {
    const Difference d = runBoth(CaseSetup(test::writeCase("opencl-3d", movingTank3D())), 30, 5e-4, "double");
    EXPECT_LT(d.position, 1e-9);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
}

// `operator matrixFree;` (DevicePressureOperator.hpp): the products compute
// the rows again from the particles, in fillRows's order. The same steps as
// the reference within the CSR product's bounds, in 2D (double and single)
// and in 3D with a moving wall; and on the device the same steps as the CSR
// product.
static CaseSetup matrixFree(CaseSetup s) {
    s.k.model.solver.matrixOperator = "matrixFree";
    return s;
}

TEST(OpenClBackend, MatrixFreeStepsMatchTheReference) {
    const CaseSetup damBreak = matrixFree(solvedTo(1e-8, CaseSetup(tutorial("damBreak2D"))));
    const Difference d = runBoth(damBreak, 40, 2e-4, "double");
    EXPECT_LT(d.position, 2e-8);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
    const Difference f = runBoth(damBreak, 40, 2e-4, "single");
    EXPECT_LT(f.position, 1e-3);
    EXPECT_LT(f.velocity, 1e-2);
    EXPECT_LT(f.pressure, 1e-2);
    const Difference t =
        runBoth(matrixFree(CaseSetup(test::writeCase("opencl-3d-matrix-free", movingTank3D()))), 30, 5e-4, "double");
    EXPECT_LT(t.position, 1e-9);
    EXPECT_LT(t.velocity, 1e-6);
    EXPECT_LT(t.pressure, 1e-5);
}

// `preconditioner multigrid;` (DeviceMultigrid.hpp, mps/Multigrid.hpp) on both backends: the same steps as
// the reference within the bounds of the Jacobi tests above, with CG in 2D (double and single; the dam break
// with the matrix-free product) and BiCGSTAB in 3D with a moving wall.
static CaseSetup multigrid(CaseSetup s, const std::string& solver) {
    s.k.model.solver.preconditioner = "multigrid";
    s.k.model.solver.solver = solver;
    return s;
}

TEST(OpenClBackend, MultigridStepsMatchTheReference) {
    const CaseSetup damBreak = multigrid(solvedTo(1e-8, CaseSetup(tutorial("damBreak2D"))), "CG");
    const Difference d = runBoth(damBreak, 40, 2e-4, "double");
    EXPECT_LT(d.position, 2e-8);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
    const Difference f = runBoth(matrixFree(damBreak), 40, 2e-4, "single");
    EXPECT_LT(f.position, 1e-3);
    EXPECT_LT(f.velocity, 1e-2);
    EXPECT_LT(f.pressure, 1e-2);
    const Difference t = runBoth(
        multigrid(CaseSetup(test::writeCase("opencl-3d-multigrid", movingTank3D())), "BiCGSTAB"), 30, 5e-4, "double");
    EXPECT_LT(t.position, 1e-9);
    EXPECT_LT(t.velocity, 1e-6);
    EXPECT_LT(t.pressure, 1e-5);
}

// A GPU's layout (ROW_LANES lanes a row, cells of one reach, barrier trees, the multigrid's per-level
// launches; ProgramOptions.cpp) taken on this device with CLMPS_LAYOUT=gpu, so that the GPU's code runs in CI:
// whole steps as the reference's, within the bounds above (a row is added in ROW_LANES parts). Also with the
// near lists in the GPU's blocks of 32 (CLMPS_NEAR_LISTS=1), and the coarse-first cycle.
TEST(OpenClBackend, StepsInTheGpuLayoutMatchTheReference) {
    const ScopedEnvironment gpu("CLMPS_LAYOUT", "gpu");
    const CaseSetup damBreak = multigrid(solvedTo(1e-8, CaseSetup(tutorial("damBreak2D"))), "CG");
    const Difference d = runBoth(damBreak, 40, 2e-4, "double");
    EXPECT_LT(d.position, 2e-8);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
    const Difference f = runBoth(solvedTo(1e-8, CaseSetup(tutorial("damBreak2D"))), 40, 2e-4, "single");
    EXPECT_LT(f.position, 1e-3);
    EXPECT_LT(f.velocity, 1e-2);
    EXPECT_LT(f.pressure, 1e-2);
    CaseSetup tank = multigrid(CaseSetup(test::writeCase("opencl-3d-gpu-layout", movingTank3D())), "CG");
    tank.k.model.solver.multigrid = multigridDefaults("coarseFirst");
    // With the lists, then with every level of the 3D hierarchy in its own launches, as a large case's (the
    // fused ones of one sweep), then with the cells' particles in the cell's order (0) and with fillRows walking
    // its columns whole (2): by default (1) every walk searches the columns' runs for the part within its radius.
    for (const auto& [variable, value] : {std::pair{"CLMPS_NEAR_LISTS", "1"},
                                          std::pair{"CLMPS_MULTIGRID_ONE_LAUNCH_CELLS", "0"},
                                          std::pair{"CLMPS_COLUMN_ORDER", "0"}, std::pair{"CLMPS_COLUMN_ORDER", "2"}}) {
        SCOPED_TRACE(std::string(variable) + "=" + value);
        const ScopedEnvironment setting(variable, value);
        const Difference t = runBoth(tank, 30, 5e-4, "double");
        EXPECT_LT(t.position, 1e-9);
        EXPECT_LT(t.velocity, 1e-6);
        EXPECT_LT(t.pressure, 1e-5);
    }
}

// multigrid.cl packs a row's cell in 10 bits an axis: a box of more cells is an error on the solver's entry when
// the backend starts, before anything runs.
TEST(OpenClBackend, MultigridRefusesABoxOfTooManyCells) {
    CaseSetup s(tutorial("hydrostaticTank2D"));
    s.k.model.solver.preconditioner = "multigrid";
    s.k.particlesMax[0] = s.k.particlesMin[0] + 1100 * s.k.model.largestRadius();
    std::ostringstream log;
    try {
        makeOpenClBackend(device(), s.k, {false}, log);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("system/mpsSolution"), std::string::npos) << what;
        EXPECT_NE(what.find("more than 1023; use preconditioner Jacobi"), std::string::npos) << what;
    }
}

// With the launch profile on (its table goes to standard error when a
// backend's program closes), so that the test sees that the products were
// the matrix-free ones. On CPU devices (one work-item a row in the CSR
// product) the steps are the same to the bit; on GPUs the CSR product adds a
// row's entries in ROW_LANES parts, so the solves stop at other iterates:
// the bounds are those of the reference tests.
TEST(OpenClBackend, MatrixFreeStepsMatchTheCsrOnesOnTheDevice) {
    const CaseSetup csr = solvedTo(1e-8, CaseSetup(tutorial("hydrostaticTank2D")));
    const CaseSetup rowsAgain = matrixFree(csr);
    Particles want = csr.particles, got = csr.particles;
    int iterationsA = 0, iterationsB = 0;
    setenv("CLMPS_PROFILE_KERNELS", "1", 1);
    testing::internal::CaptureStderr();
    {
        auto a = openCl(csr), b = openCl(rowsAgain);
        a->setState(csr.particles);
        b->setState(csr.particles);
        for (int step = 1; step <= 40; ++step) {
            const StepReport ra = a->advance(2e-4, {}), rb = b->advance(2e-4, {});
            if (!(ra.pressure.converged && rb.pressure.converged)) {  // not ASSERT: stderr is being captured
                ADD_FAILURE() << "the solve did not converge at step " << step;
                break;
            }
            iterationsA += ra.pressure.iterations;
            iterationsB += rb.pressure.iterations;
        }
        a->getState(want);
        b->getState(got);
    }
    const std::string profiles = testing::internal::GetCapturedStderr();
    unsetenv("CLMPS_PROFILE_KERNELS");
    EXPECT_NE(profiles.find("multiplyMatrixFree"), std::string::npos) << profiles;
    EXPECT_NE(profiles.find("residualMatrixFree"), std::string::npos);
    const Difference d = compare(want, got, csr.k.model.spacing);
    std::printf("hydrostaticTank2D, 40 steps, CSR against matrixFree: %d and %d iterations, largest difference in "
                "position %.2e l0, velocity %.2e, pressure %.2e\n",
                iterationsA, iterationsB, d.position, d.velocity, d.pressure);
    EXPECT_LT(d.position, 1e-9);
    EXPECT_LT(d.velocity, 1e-6);
    EXPECT_LT(d.pressure, 1e-5);
}

// A wall particle outside the domain is bad (the step diverged); a fluid one is lost (taken out).
TEST(OpenClBackend, FlagsTheFirstParticleThatLeavesTheDomain) {
    CaseSetup s(tutorial("hydrostaticTank2D"));
    const auto first = [&](int type) {
        return static_cast<std::size_t>(std::find(s.particles.type.begin(), s.particles.type.end(), type) -
                                        s.particles.type.begin());
    };
    const std::size_t wall = first(MPS_WALL), fluid = first(MPS_FLUID);
    s.particles.y[wall + 7] = s.k.domainMin[1] - 1e-6;  // outside (a wall without motion stays there)
    s.particles.y[wall + 3] = s.k.domainMin[1] - 1e-6;
    for (std::size_t i : {fluid + 5, fluid + 2})  // leave through the top in the first step
        s.particles.y[i] = s.k.domainMax[1] - 1e-9, s.particles.v[i] = 1;
    auto device = openCl(s);
    ReferenceBackend reference(s.k);
    reference.setState(s.particles);
    device->setState(s.particles);
    device->keepGoodState();
    const StepReport got = device->advance(2e-4, {}), want = reference.advance(2e-4, {});
    EXPECT_EQ(got.badParticle, static_cast<int>(wall + 3));
    EXPECT_EQ(got.lostParticle, static_cast<int>(fluid + 2));
    EXPECT_EQ(want.badParticle, got.badParticle);
    EXPECT_EQ(want.lostParticle, got.lostParticle);
    EXPECT_LT(got.maxFluidSpeed, 0.5);  // the lost particles' speed is not the flow's
    device->restoreGoodState();
    Particles back = s.particles;
    device->getState(back);
    EXPECT_EQ(back.y[wall + 7], s.particles.y[wall + 7]);
}

// A drop thrown from the water with no other particle within the largest radius is spray: its speed is the
// fluid's fastest, not the coupled fluid's (which the Courant limit takes whole; courantSpeed in
// run/TimeControl.hpp).
TEST(OpenClBackend, TellsSprayFromTheCoupledFluid) {
    CaseSetup s(tutorial("hydrostaticTank2D"));
    const std::size_t drop =
        std::find(s.particles.type.begin(), s.particles.type.end(), MPS_FLUID) - s.particles.type.begin();
    const double top = *std::max_element(s.particles.y.begin(), s.particles.y.end());
    s.particles.x[drop] = 0.5 * (s.k.domainMin[0] + s.k.domainMax[0]);
    s.particles.y[drop] = top + 0.5 * (s.k.domainMax[1] - top);  // far above the tank's walls
    s.particles.u[drop] = 1, s.particles.v[drop] = 3;
    auto device = openCl(s);
    ReferenceBackend reference(s.k);
    reference.setState(s.particles);
    device->setState(s.particles);
    const StepReport got = device->advance(2e-4, {}), want = reference.advance(2e-4, {});
    const double fall = std::hypot(1.0, 3 - 9.81 * 2e-4);
    EXPECT_NEAR(want.maxFluidSpeed, fall, 1e-9);
    EXPECT_NEAR(got.maxFluidSpeed, fall, 1e-5);
    EXPECT_LT(want.maxCoupledSpeed, 0.05);  // the still water's
    EXPECT_NEAR(got.maxCoupledSpeed, want.maxCoupledSpeed, 1e-4);
}

// Spray is a fluid particle with no other within the largest radius, whatever the number density's: two drops
// 3 l0 apart (past the number density's 2.1 l0, within the Laplacian's 3.5 l0) are coupled to each other, a third
// far from them is not. In this device's layout and in a GPU's, where numberDensity walks its own radius and walks
// a particle with no other within it again over the largest.
TEST(OpenClBackend, TellsSprayByTheLargestRadius) {
    auto files = smallCase2D();
    files["system/mpsSchemes"] += "radii { numberDensity 2.1; gradient 2.1; laplacian 3.5; }\n";
    files["system/particleDict"] += "domain { min (-0.1 -0.1); max (0.3 0.5); }\n";
    for (const char* layout : {"device", "gpu"}) {
        SCOPED_TRACE(std::string("layout ") + layout);
        CaseSetup s(writeCase(std::string("opencl-spray-") + layout, files));
        std::vector<std::size_t> fluid;
        for (std::size_t i = 0; i < s.particles.size(); ++i)
            if (s.particles.type[i] == MPS_FLUID) fluid.push_back(i);
        const double l0 = s.k.model.spacing;
        // One above the other: a GPU's walks search a column along y (grid.cl's COLUMN_ORDER) within their radius.
        const double pair[2][2] = {{0.05, 0.3}, {0.05, 0.3 + 3 * l0}}, lone[2] = {0.2, 0.4};
        for (int d = 0; d < 3; ++d) {
            const std::size_t i = fluid[d];
            s.particles.x[i] = d < 2 ? pair[d][0] : lone[0];
            s.particles.y[i] = d < 2 ? pair[d][1] : lone[1];
            s.particles.u[i] = 0;
            s.particles.v[i] = d < 2 ? 2 : 3;  // the lone drop is the fastest
        }
        std::unique_ptr<Backend> device;
        {
            const ScopedEnvironment gpu("CLMPS_LAYOUT", std::string(layout) == "gpu" ? "gpu" : "device");
            device = openCl(s);
        }
        ReferenceBackend reference(s.k);
        reference.setState(s.particles);
        device->setState(s.particles);
        const StepReport got = device->advance(2e-4, {}), want = reference.advance(2e-4, {});
        EXPECT_NEAR(want.maxFluidSpeed, 3 - 9.81 * 2e-4, 1e-6);
        EXPECT_NEAR(got.maxFluidSpeed, want.maxFluidSpeed, 1e-5);
        EXPECT_NEAR(want.maxCoupledSpeed, 2 - 9.81 * 2e-4, 1e-3);  // the pair's, not the lone drop's
        EXPECT_NEAR(got.maxCoupledSpeed, want.maxCoupledSpeed, 1e-5);
    }
}

// Issue 12, finding 12: a run on the device takes the same fluid particles out
// at the same steps as the reference, and goes on with the rest.
TEST(OpenClBackend, TakesOutTheSameLostParticlesAsTheReference) {
    std::vector<std::vector<double>> rows[2];
    for (int b = 0; b < 2; ++b) {
        auto files = spillingCase2D();
        files["system/controlDict"] += "maxLostFraction 1;\nendTime 0.14;\n";
        auto dir = writeCase(b ? "opencl-spill" : "cpu-spill", files);
        Case c = readCase(dir);
        std::ostringstream log;
        const int status = runSimulation(c, [&](const StepConstants& k, std::ostream& l) -> std::unique_ptr<Backend> {
            if (b == 0) return std::make_unique<ReferenceBackend>(k);
            return makeOpenClBackend(device(), k, {false}, l);
        }, log);
        ASSERT_EQ(status, Success) << log.str();
        std::istringstream lost(readText(dir / "postProcessing/lostParticles/0/lostParticles"));
        for (std::string line; std::getline(lost, line);) {
            if (line.empty() || line[0] == '#') continue;
            std::istringstream row(line);
            rows[b].emplace_back();
            for (double v; row >> v;) rows[b].back().push_back(v);
        }
    }
    ASSERT_GE(rows[0].size(), 10u);
    ASSERT_EQ(rows[0].size(), rows[1].size());
    for (std::size_t r = 0; r < rows[0].size(); ++r) {
        EXPECT_EQ(rows[0][r][0], rows[1][r][0]);  // time
        EXPECT_EQ(rows[0][r][1], rows[1][r][1]);  // id
        for (int k = 2; k < 8; ++k) EXPECT_NEAR(rows[0][r][k], rows[1][r][k], 1e-6);
    }
}

// Issue 14: the device takes lost particles out of its own buffers (DeviceLostParticles) instead of a state
// downloaded and set again, and that is the same run bit for bit: the same rows found, then the same state
// for the steps after, in 2D and in a shaken 3D tank with multigrid (its motion arrays and its solver's rows
// shrunk too), in single (the device's rows are its own values) and in double.
TEST(OpenClBackend, TakingLostParticlesOutOnTheDeviceIsTheStateSetWithoutThem) {
    std::vector<CaseSetup> cases{CaseSetup(tutorial("hydrostaticTank2D")),
                                 multigrid(CaseSetup(test::writeCase("opencl-3d-lost", movingTank3D())), "CG")};
    for (CaseSetup& c : cases) {
        CaseSetup* s = &c;
        const int up = s->k.dimensions - 1;  // the vertical axis
        std::vector<std::size_t> thrown;  // fluid particles a step takes through the top
        for (std::size_t i = 0; i < s->particles.size() && thrown.size() < 4; i += 7)
            if (s->particles.type[i] == MPS_FLUID) thrown.push_back(i);
        for (std::size_t i : thrown) {
            (up == 1 ? s->particles.y : s->particles.z)[i] = s->k.domainMax[up] - 1e-9;
            (up == 1 ? s->particles.v : s->particles.w)[i] = 1;
        }
        for (const std::string precision : {"single", "double"}) {
            SCOPED_TRACE(s->c.name + ", " + precision);
            const double dt = 2e-4;
            auto inPlace = openCl(*s, precision), setAgain = openCl(*s, precision);
            inPlace->setState(s->particles);
            setAgain->setState(s->particles);
            ASSERT_GE(inPlace->advance(dt, s->motionAt(dt)).lostParticle, 0);
            setAgain->advance(dt, s->motionAt(dt));
            Particles a = s->particles, b = s->particles;
            const std::vector<LeavingParticle> found = inPlace->findLeaving(a);
            const std::vector<LeavingParticle> want = setAgain->Backend::findLeaving(b);  // download, check
            ASSERT_EQ(found.size(), thrown.size());
            ASSERT_EQ(want.size(), thrown.size());
            for (std::size_t r = 0; r < want.size(); ++r) {
                EXPECT_EQ(found[r].index, thrown[r]);
                EXPECT_EQ(want[r].index, thrown[r]);
                EXPECT_EQ(found[r].z, want[r].z);
                EXPECT_EQ(found[r].w, want[r].w);
            }
            for (Particles* host : {&a, &b}) host->remove(thrown);  // ascending
            inPlace->takeOutLeaving(a);
            setAgain->setState(b);  // as Backend::takeOutLeaving
            EXPECT_EQ(inPlace->lastPressureSystem().rows(), 0u);  // the last system was of the particles before
            inPlace->keepGoodState();
            setAgain->keepGoodState();
            for (int step = 2; step <= 6; ++step) {
                const StepReport x = inPlace->advance(dt, s->motionAt(step * dt));
                const StepReport y = setAgain->advance(dt, s->motionAt(step * dt));
                EXPECT_EQ(x.pressure.iterations, y.pressure.iterations);
                EXPECT_EQ(x.lostParticle, -1);
            }
            EXPECT_EQ(inPlace->lastPressureSystem().column, setAgain->lastPressureSystem().column);
            // The state five steps on, then the good state kept after the take-out, restored.
            for (int round = 0; round < 2; ++round) {
                if (round == 1) {
                    inPlace->restoreGoodState();
                    setAgain->restoreGoodState();
                }
                Particles gotA = a, gotB = b;
                inPlace->getState(gotA);
                setAgain->getState(gotB);
                ASSERT_EQ(gotA.size(), s->particles.size() - thrown.size());
                std::size_t differ = 0;
                for (std::size_t i = 0; i < gotA.size(); ++i)
                    differ += gotA.x[i] != gotB.x[i] || gotA.y[i] != gotB.y[i] || gotA.z[i] != gotB.z[i] ||
                              gotA.u[i] != gotB.u[i] || gotA.v[i] != gotB.v[i] || gotA.w[i] != gotB.w[i] ||
                              gotA.p[i] != gotB.p[i] || gotA.n[i] != gotB.n[i] ||
                              gotA.surface[i] != gotB.surface[i] || gotA.id[i] != gotB.id[i];
                EXPECT_EQ(differ, 0u) << (round ? "restored" : "five steps on");
            }
        }
    }
}

// A restart goes on bit for bit on the device too, in a shaken tank whose
// pairs collide in every step (collision distance 0.9 l0). It failed when a
// run stopped at its end time took its last two steps as two halves of a
// rounding less than two steps (TimeControl), so that the state it wrote was
// not the one the run that went on reached. (The writes are by run time, so
// that the run that goes on lands on 0.01 s exactly, as the stopped one does:
// a fixed step's time adds up rounding.) The resumed device also takes the
// last step's speed and the walls' place (Backend::resume), so that it leaves
// out the collision's sort where the run that went on left it out; this case
// does not tell the two apart, its sums being the same in either order.
TEST(OpenClBackend, ARestartWhileParticlesCollideGoesOnBitForBit) {
    auto files = test::smallCase2D();
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0); max (0.08 0.05); }\n"
        " tank { type wall; shape container; min (0 0); max (0.1 0.1); motion shake; }\n}\n";
    files["constant/dynamicMotionDict"] =
        "shake { type oscillatingLinear; amplitude (0.01 0.002 0); omega 30; phase -1.5707963; }\n";
    files["system/mpsSchemes"] += "collision { enabled yes; distance 0.9; coefficient 0.2; }\n";
    const auto control = [](double end) {
        return "startFrom latestTime;\nendTime " + std::to_string(end) +
               ";\ndeltaT 5e-4;\nwriteControl runTime;\nwriteInterval 0.005;\nbackend { type opencl; }\n";
    };
    const auto run = [](const std::filesystem::path& dir) {
        Case c = readCase(dir);
        std::ostringstream log;
        const int status = runSimulation(c, [&](const StepConstants& k, std::ostream& l) {
            return makeOpenClBackend(device(), k, {true}, l);
        }, log);
        EXPECT_EQ(status, Success) << log.str();
    };
    files["system/controlDict"] = control(0.03);  // 60 steps
    const auto whole = test::writeCase("opencl-restart-whole", files);
    run(whole);
    files["system/controlDict"] = control(0.01);  // 20 steps, then on to 60
    const auto split = test::writeCase("opencl-restart-split", files);
    run(split);
    std::ofstream(split / "system/controlDict", std::ios::trunc) << control(0.03);
    run(split);
    const RestartState a = readRestart(*latestRestart(whole)), b = readRestart(*latestRestart(split));
    ASSERT_EQ(a.step, 60);
    ASSERT_EQ(b.step, 60);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.particles.size(); ++i)
        differ += a.particles.x[i] != b.particles.x[i] || a.particles.y[i] != b.particles.y[i] ||
                  a.particles.u[i] != b.particles.u[i] || a.particles.p[i] != b.particles.p[i];
    EXPECT_EQ(differ, 0u);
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

// The benchmarks' count switches: a value that is not a whole number stops the solve with the variable named.
TEST(OpenClBackend, MalformedCountSwitchIsAClearError) {
    const auto [sys, aggregates] = firstPressureSystem(CaseSetup(tutorial("hydrostaticTank2D")), 2e-4);
    PressureSolverSettings settings;
    settings.solver = "CG";
    for (const char* variable : {"CLMPS_ONE_LAUNCH_ROWS", "CLMPS_MULTIGRID_ONE_LAUNCH_CELLS"})
        for (const char* value : {"12x", "-1", ""}) {
            SCOPED_TRACE(std::string(variable) + "=" + value);
            const ScopedEnvironment bad(variable, value);
            settings.preconditioner = std::string(variable) == "CLMPS_ONE_LAUNCH_ROWS" ? "Jacobi" : "multigrid";
            std::vector<double> p(sys.rows(), 0.0);
            try {
                openClSolve(device("double"), settings, sys, p, 8, &aggregates);
                FAIL();
            } catch (const std::runtime_error& e) {
                EXPECT_NE(std::string(e.what()).find(std::string(variable) + "=" + value + ": a whole number"),
                          std::string::npos)
                    << e.what();
            }
        }
}

// The work-group switches of a GPU's layout: a size that is not a power of two, or past what the program allows,
// is an error naming the switch, not a build that fails or a launch of another size.
TEST(OpenClBackend, WorkGroupSwitchOutOfRangeIsAClearError) {
    const auto [sys, aggregates] = firstPressureSystem(CaseSetup(tutorial("hydrostaticTank2D")), 2e-4);
    PressureSolverSettings settings;
    settings.solver = "CG";
    settings.preconditioner = "multigrid";
    for (const auto& [variable, value] : std::vector<std::pair<std::string, std::string>>{
             {"CLMPS_FILL_ROWS_A_GROUP", "3"}, {"CLMPS_FILL_ROWS_A_GROUP", "64"}, {"CLMPS_FILL_ROWS_A_GROUP", "0"},
             {"CLMPS_ONE_GROUP", "100"}, {"CLMPS_ONE_GROUP", "16"}, {"CLMPS_ONE_GROUP", "2048"}}) {
        SCOPED_TRACE(variable + "=" + value);
        const ScopedEnvironment bad(variable.c_str(), value.c_str());
        std::vector<double> p(sys.rows(), 0.0);
        try {
            openClSolve(device("double"), settings, sys, p, 32, &aggregates);
            FAIL();
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(variable + "=" + value + ": "), std::string::npos) << e.what();
        }
    }
}

TEST(OpenClBackend, UnknownDeviceIsAClearError) {
    CaseSetup s(tutorial("hydrostaticTank2D"));
    BackendSettings settings;
    settings.device = 99;
    std::ostringstream log;
    try {
        makeOpenClBackend(settings, s.k, {false}, log);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown OpenCL device 99; valid: 0"), std::string::npos)
            << e.what();
    }
}

TEST(OpenClBackend, GatherFindsTheSameParticlesAsTheReference) {
    // A 50 x 50 block of pitch 0.01, walls on its left half, pressure = 10 x index.
    Particles block;
    block.dimensions = 2;
    for (int j = 0; j < 50; ++j)
        for (int i = 0; i < 50; ++i)
            block.add(i * 0.01, j * 0.01, 0, i < 25 ? ParticleType::Wall : ParticleType::Fluid, -1);
    for (std::size_t i = 0; i < block.size(); ++i) block.p[i] = 10.0 * i;
    StepConstants constants = test::latticeConstants(2, 0.01);
    constants.domainMin = {-0.1, -0.1, -0.1};
    constants.domainMax = {0.6, 0.6, 0.1};
    ReferenceBackend reference(constants);
    reference.setState(block);
    std::ostringstream log;
    auto opencl = makeOpenClBackend(device(), constants, {false}, log);
    opencl->setState(block);  // sorts the particles by cell: gather reports them by id
    for (bool horizontal : {false, true}) {
        // Radius large enough to overflow the first slot capacity in the column query.
        const SampleQuery query{
            {{0.245, 0.205, 0}, {5.0, 5.0, 0}, {0.0, 0.3, 0}}, horizontal ? 0.15 : 0.021, horizontal};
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

TEST(OpenClBackend, ProgramBuildFailureNamesProgramOptionsDeviceAndLog) {
    DeviceChoice choice = chooseDevice(BackendSettings{});
    cl::Context context(choice.device);
    try {
        // check.cl alone lacks the formulas' definitions.
        buildProgram(context, choice.device, "broken", {"programs/check.cl"}, "-cl-std=CL1.2 -DREAL=float");
        FAIL();
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(
                      "OpenCL program build failed: program 'broken', options '-cl-std=CL1.2 -DREAL=float', "
                      "device '" +
                      deviceName(choice.device) + "'"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("--- build log ---"), std::string::npos);
        EXPECT_NE(message.find("WORK_GROUP"), std::string::npos) << message;  // the compiler's own words
    }
}
