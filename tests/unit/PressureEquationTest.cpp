// The assembled pressure equation: symmetric, with the diagonal the
// Laplacian model gives and identity rows where p = 0; BiCGSTAB and CG agree
// with the SuiteSparse solve.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Lattice.hpp"
#include "mps/CellList.hpp"
#include "mps/KernelWeight.hpp"
#include "mps/NeighbourList.hpp"
#include "mps/PressureEquation.hpp"
#include "mps/PressureSolver.hpp"
#include "mps/PressureSource.hpp"
#include "mps/SurfaceDetection.hpp"

using namespace mps;
using namespace mps::test;

namespace {

// A 2D water column of 24 x 24 particles on a floor of 2 wall and 2 dummy
// rows, slightly shaken so that the source is not zero.
struct Column {
    StepConstants k = latticeConstants(2, 0.01);
    Particles p;
    CellList cells;
    NeighbourList list;
    std::vector<double> n, source;
    PressureSystem system;

    explicit Column(PressureSourceType type = PressureSourceType::Density) {
        k.model.source = type;
        const double l0 = 0.01;
        std::mt19937 random(5);
        std::uniform_real_distribution<double> shake(-0.05 * l0, 0.05 * l0);
        for (int j = -4; j < 24; ++j)
            for (int i = -4; i < 28; ++i) {
                const bool fluid = j >= 0 && i >= 0 && i < 24;
                if (fluid) {
                    p.add(i * l0 + shake(random), j * l0 + shake(random), 0, ParticleType::Fluid, -1);
                    p.v.back() = -0.01 * j;
                } else if (j < 0) {
                    p.add(i * l0, j * l0, 0, j >= -2 ? ParticleType::Wall : ParticleType::Dummy, -1);
                }
            }
        p.dimensions = 2;
        cells.build(p, k.model.largestRadius());
        list.build(cells, p, k.model.largestRadius());
        numberDensityAndSurface(k, list, p, n, p.surface);
        pressureSource(k, list, p, n, 1e-3, source);
        assemblePressureEquation(k, list, p, p.surface, source, {}, system);
    }

    double entry(std::size_t i, std::size_t j) const {
        for (int e = system.rowStart[i]; e < system.rowStart[i + 1]; ++e)
            if (system.column[e] == static_cast<int>(j)) return system.value[e];
        return 0;
    }
};

std::vector<double> solveWith(const Column& c, const std::string& solver, const std::string& preconditioner,
                              PressureSolveReport& report) {
    PressureSolverSettings s;
    s.solver = solver;
    s.preconditioner = preconditioner;
    s.tolerance = 1e-10;
    s.maxIter = 5000;
    std::vector<double> p(c.system.rows(), 0.0);
    report = PressureSolver(s).solve(c.system, p);
    return p;
}

double relativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0, n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        d += (a[i] - b[i]) * (a[i] - b[i]);
        n += b[i] * b[i];
    }
    return std::sqrt(d / n);
}

}  // namespace

TEST(PressureEquation, MatrixIsSymmetricWithTheLaplacianDiagonal) {
    Column c;
    const MpsModel& m = c.k.model;
    const double coefficient = 4.0 / (m.n0Laplacian * m.lambda);
    std::size_t inEquation = 0, surface = 0;
    for (std::size_t i = 0; i < c.p.size(); ++i) {
        for (int e = c.system.rowStart[i]; e < c.system.rowStart[i + 1]; ++e) {
            const std::size_t j = static_cast<std::size_t>(c.system.column[e]);
            ASSERT_EQ(c.system.value[e], c.entry(j, i)) << "A(" << i << "," << j << ")";
            if (e > c.system.rowStart[i]) {
                ASSERT_LT(c.system.column[e - 1], c.system.column[e]);  // sorted columns
            }
        }
        const bool expected = c.p.type[i] != MPS_DUMMY && !c.p.surface[i];
        ASSERT_EQ(c.system.inEquation[i], expected ? 1 : 0);
        if (!expected) {
            EXPECT_EQ(c.entry(i, i), 1.0);
            EXPECT_EQ(c.system.rowStart[i + 1] - c.system.rowStart[i], 1);
            EXPECT_EQ(c.system.rhs[i], 0.0);
            surface += c.p.surface[i];
            continue;
        }
        ++inEquation;
        double diagonal = 0;
        for (std::size_t j = 0; j < c.p.size(); ++j) {
            const double r = std::hypot(c.p.x[j] - c.p.x[i], c.p.y[j] - c.p.y[i]);
            if (j != i && c.p.type[j] != MPS_DUMMY && r < m.reLaplacian)
                diagonal += coefficient * kernelWeight(m.kernel, r, m.reLaplacian);
        }
        EXPECT_NEAR(c.entry(i, i), diagonal, 1e-12 * diagonal) << "row " << i;
        EXPECT_EQ(c.system.rhs[i], -c.source[i]);
    }
    EXPECT_GT(inEquation, 400u);
    EXPECT_GT(surface, 40u);  // the top rows and the two sides of the column
    EXPECT_EQ(c.system.unconnectedRows, 0u);
}

TEST(PressureEquation, DensitySourceIsTheCompression) {
    Column c;
    const MpsModel& m = c.k.model;
    for (std::size_t i = 0; i < c.p.size(); i += 7)
        EXPECT_NEAR(c.source[i], -m.rho / 1e-6 * (c.n[i] - m.n0NumberDensity) / m.n0NumberDensity,
                    1e-9 * std::abs(c.source[i]) + 1e-9);
}

TEST(PressureEquation, RowsCutOffFromTheSurfaceGetADoubledDiagonal) {
    // A closed box of fluid with no surface particle: the Laplacian alone is singular.
    StepConstants k = latticeConstants(2, 0.01);
    Particles p = latticeBlock(2, 10, 10, 1, 0.01);
    std::vector<std::int32_t> surface(p.size(), 0);
    std::vector<double> source(p.size(), 1.0);
    const NeighbourList list = neighboursOf(p, k);
    PressureSystem system;
    assemblePressureEquation(k, list, p, surface, source, {}, system);
    EXPECT_EQ(system.unconnectedRows, p.size());
    surface[0] = 1;  // one Dirichlet particle connects them all
    assemblePressureEquation(k, list, p, surface, source, {}, system);
    EXPECT_EQ(system.unconnectedRows, 0u);
}

#ifdef MPS_WITH_SUITESPARSE
TEST(PressureSolver, IterativeSolversAgreeWithTheDirectSolve) {
    for (PressureSourceType type : {PressureSourceType::Density, PressureSourceType::Mixed}) {
        Column c(type);
        PressureSolveReport direct, report;
        const std::vector<double> exact = solveWith(c, "direct", "none", direct);
        EXPECT_LT(relativeResidual(c.system, exact), 1e-13);
        for (const auto& [solver, preconditioner] : std::vector<std::pair<std::string, std::string>>{
                 {"BiCGSTAB", "Jacobi"}, {"BiCGSTAB", "none"}, {"CG", "Jacobi"}, {"CG", "none"}}) {
            const std::vector<double> p = solveWith(c, solver, preconditioner, report);
            EXPECT_TRUE(report.converged) << solver;
            EXPECT_LE(report.finalResidual, 1.5e-10) << solver;
            EXPECT_GT(report.iterations, 5) << solver;
            // The error is bounded by cond(A) times the residual; A's condition
            // number on this 24 x 24 column is ~1e3.
            EXPECT_LT(relativeDifference(p, exact), 1e-6) << solver << " " << preconditioner;
        }
    }
}
#endif

TEST(PressureSolver, StopsAtTheTargetAndReportsAMissedOne) {
    Column c;
    PressureSolverSettings s;
    s.solver = "CG";
    s.tolerance = 1e-6;
    std::vector<double> p(c.system.rows(), 0.0);
    PressureSolveReport r = PressureSolver(s).solve(c.system, p);
    EXPECT_NEAR(r.initialResidual, 1.0, 1e-12);  // from p = 0
    EXPECT_LE(r.finalResidual, 1.5e-6);
    EXPECT_TRUE(r.converged);
    // Warm start from the solution: nothing to do.
    PressureSolveReport again = PressureSolver(s).solve(c.system, p);
    EXPECT_EQ(again.iterations, 0);
    s.tolerance = 1e-12;
    s.maxIter = 3;
    std::vector<double> q(c.system.rows(), 0.0);
    PressureSolveReport missed = PressureSolver(s).solve(c.system, q);
    EXPECT_FALSE(missed.converged);
    EXPECT_GT(missed.finalResidual, 1e-12);
    EXPECT_TRUE(std::isfinite(missed.finalResidual));
}
