// surfacePressure extrapolated (formulas/SurfacePressure.h): a surface
// particle takes the pressure that the last step's field, extended linearly,
// has l0/2 below the water's top. On still water that is rho g l0/2 whatever
// the field's offset, and the pressure equation carries the values to its
// interior rows.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "Lattice.hpp"
#include "formulas/PressureGradient.h"
#include "mps/KernelWeight.hpp"
#include "mps/PressureEquation.hpp"
#include "mps/PressureSolver.hpp"
#include "mps/SurfaceDetection.hpp"
#include "mps/SurfacePressure.hpp"

using namespace mps;
using namespace mps::test;

namespace {

constexpr double rhoG = 1000 * 9.81;

SchemeSettings extrapolated() {
    SchemeSettings s;
    s.surfacePressure = "extrapolated";
    return s;
}

// A block of water of n particles a side, its pressure rho g (top - height) + offset, its surface marked.
struct Water {
    int dims, n;
    double l0 = 0.01;
    StepConstants k;
    Particles p;
    NeighbourList list;
    std::vector<double> density;

    Water(int d, int size, double offset, const SchemeSettings& s = extrapolated())
        : dims(d), n(size), k(latticeConstants(d, 0.01, s)), p(latticeBlock(d, size, size, size, 0.01)) {
        list = neighboursOf(p, k);
        numberDensityAndSurface(k, list, p, density, p.surface);
        const double top = (n - 1) * l0;
        for (std::size_t i = 0; i < p.size(); ++i) p.p[i] = rhoG * (top - height(i)) + offset;
    }
    double height(std::size_t i) const { return dims == 3 ? p.z[i] : p.y[i]; }
    // Whether particle i is on the top row, further than the gradient radius from every side.
    bool topAwayFromTheSides(std::size_t i) const {
        const double reach = k.model.reGradient, side = (n - 1) * l0;
        const auto inside = [&](double x) { return x >= reach && x <= side - reach; };
        return std::abs(height(i) - side) < 1e-12 && inside(p.x[i]) && (dims == 2 || inside(p.y[i]));
    }
};

}  // namespace

TEST(SurfacePressure, TheTopRowTakesTheWaterColumnAboveIt) {
    for (int dims : {2, 3})
        for (double offset : {0.0, 500.0}) {
            Water w(dims, dims == 3 ? 9 : 15, offset);
            std::vector<double> value;
            surfacePressure(w.k, w.list, w.p, w.p.surface, value);
            int checked = 0;
            for (std::size_t i = 0; i < w.p.size(); ++i) {
                if (!w.p.surface[i]) {
                    EXPECT_EQ(value[i], 0.0);
                    continue;
                }
                if (!w.topAwayFromTheSides(i)) continue;
                ++checked;
                // d = l0/2 of water above the centre: rho g l0/2 = 49.05 Pa, rounding only.
                EXPECT_NEAR(value[i], rhoG * 0.5 * w.l0, 1e-9) << dims << "D offset " << offset << " i " << i;
            }
            EXPECT_EQ(checked, 9) << dims << "D";  // 9 x 1 in 2D, 3 x 3 in 3D
        }
}

// On a shaken block the normal is no lattice direction and the neighbourhood
// is one-sided and uneven; the corrected gradient is still exact, so the value
// is -d n . grad p with n = F/|F| over the same neighbours.
TEST(SurfacePressure, ADisorderedSurfaceTakesTheExactGradientAlongItsNormal) {
    for (int dims : {2, 3}) {
        Water w(dims, dims == 3 ? 9 : 15, 0);
        std::mt19937 random(7);
        std::uniform_real_distribution<double> shake(-0.2 * w.l0, 0.2 * w.l0);
        for (std::size_t i = 0; i < w.p.size(); ++i) {
            w.p.x[i] += shake(random);
            w.p.y[i] += shake(random);
            if (dims == 3) w.p.z[i] += shake(random);
        }
        w.list = neighboursOf(w.p, w.k);
        numberDensityAndSurface(w.k, w.list, w.p, w.density, w.p.surface);
        const double a[3] = {-300, dims == 3 ? 200.0 : -rhoG, dims == 3 ? -rhoG : 0.0};  // grad p
        for (std::size_t i = 0; i < w.p.size(); ++i)
            w.p.p[i] = 2000 + a[0] * w.p.x[i] + a[1] * w.p.y[i] + a[2] * w.p.z[i];
        std::vector<double> value;
        surfacePressure(w.k, w.list, w.p, w.p.surface, value);
        const MpsModel& m = w.k.model;
        int positive = 0;
        for (std::size_t i = 0; i < w.p.size(); ++i) {
            if (!w.p.surface[i]) continue;
            double F[3] = {0, 0, 0}, highest = 0;
            for (const std::uint32_t* j = w.list.begin(i); j != w.list.end(i); ++j) {
                const double d[3] = {w.p.x[i] - w.p.x[*j], w.p.y[i] - w.p.y[*j], w.p.z[i] - w.p.z[*j]};
                const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                if (r <= 0 || r >= m.reGradient) continue;
                for (int c = 0; c < 3; ++c) F[c] += d[c] / r * kernelWeight(m.kernel, r, m.reGradient);
                highest = std::max(highest, w.p.p[*j]);
            }
            const double norm = std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
            const double expected = -m.surfaceDistance * (a[0] * F[0] + a[1] * F[1] + a[2] * F[2]) / norm;
            EXPECT_NEAR(value[i], std::clamp(expected, 0.0, highest), 1e-7) << dims << "D i " << i;
            if (value[i] > 1) ++positive;
        }
        EXPECT_GT(positive, dims == 3 ? 40 : 10) << dims << "D";  // the top and the upper sides
    }
}

TEST(SurfacePressure, ZeroUnlessExtrapolatedAndOnWallsSplashesAnOutwardRiseAndBelowZero) {
    Water seed(2, 15, 0, SchemeSettings{});
    std::vector<double> value;
    surfacePressure(seed.k, seed.list, seed.p, seed.p.surface, value);
    for (double v : value) EXPECT_EQ(v, 0.0);

    // Pressure rising outwards (p = -rho g (top - y)): the extrapolated value would be negative.
    Water rising(2, 15, 0);
    for (double& p : rising.p.p) p = -p + 5000;
    surfacePressure(rising.k, rising.list, rising.p, rising.p.surface, value);
    for (std::size_t i = 0; i < value.size(); ++i)
        if (rising.topAwayFromTheSides(i)) {
            EXPECT_EQ(value[i], 0.0);
        }

    // Still water with every neighbour below 0 (offset -1000 Pa): the value, rho g l0/2 alone, is more than the
    // highest neighbour's and is cut to it (0: no new maximum).
    Water below(2, 15, -1000);
    surfacePressure(below.k, below.list, below.p, below.p.surface, value);
    for (std::size_t i = 0; i < value.size(); ++i)
        if (below.topAwayFromTheSides(i)) {
            EXPECT_EQ(value[i], 0.0);
        }

    // The same water with its top row made wall: a dry wall keeps p = 0.
    Water walled(2, 15, 0);
    for (std::size_t i = 0; i < walled.p.size(); ++i)
        if (walled.topAwayFromTheSides(i)) walled.p.type[i] = MPS_WALL;
    surfacePressure(walled.k, walled.list, walled.p, walled.p.surface, value);
    for (std::size_t i = 0; i < value.size(); ++i)
        if (walled.topAwayFromTheSides(i)) {
            EXPECT_EQ(value[i], 0.0);
        }

    // A splash: three particles on a line, whose corrective matrix is singular.
    Water line(2, 1, 0);
    line.p = Particles();
    line.p.dimensions = 2;
    for (int k = 0; k < 3; ++k) line.p.add(k * line.l0, 0, 0, ParticleType::Fluid, -1);
    for (int k = 0; k < 3; ++k) line.p.p[k] = 100.0 * k;
    line.list = neighboursOf(line.p, line.k);
    numberDensityAndSurface(line.k, line.list, line.p, line.density, line.p.surface);
    surfacePressure(line.k, line.list, line.p, line.p.surface, value);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_TRUE(line.p.surface[i]);
        EXPECT_EQ(value[i], 0.0);
    }
}

// The values enter the equation as known pressures: with no source and every
// surface particle at P, the solution is P everywhere (the Laplacian of a
// constant is 0), which needs the interior rows next to the surface to carry
// c w_ij P on their right side.
TEST(SurfacePressure, ThePressureEquationCarriesTheValuesInside) {
    Water w(2, 15, 0);
    const double P = 49.05;
    std::vector<double> value(w.p.size(), 0.0), source(w.p.size(), 0.0);
    int surface = 0;
    for (std::size_t i = 0; i < w.p.size(); ++i)
        if (w.p.surface[i]) value[i] = P, ++surface;
    ASSERT_GT(surface, 40);
    PressureSystem system;
    assemblePressureEquation(w.k, w.list, w.p, w.p.surface, source, value, system);
    PressureSolverSettings s;
    s.solver = "CG";
    s.tolerance = 1e-12;
    s.maxIter = 5000;
    std::vector<double> p(w.p.size(), 0.0);
    ASSERT_TRUE(PressureSolver(s).solve(system, p).converged);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(p[i], P, 1e-8 * P) << i;
    // Symmetric still: the known values moved to the right side.
    for (std::size_t i = 0; i < w.p.size(); ++i)
        for (int e = system.rowStart[i]; e < system.rowStart[i + 1]; ++e) {
            const std::size_t j = static_cast<std::size_t>(system.column[e]);
            double back = 0;
            for (int f = system.rowStart[j]; f < system.rowStart[j + 1]; ++f)
                if (system.column[f] == static_cast<int>(i)) back = system.value[f];
            EXPECT_EQ(system.value[e], back) << i << " " << j;
        }
}
