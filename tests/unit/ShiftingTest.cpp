// Particle shifting (formulas/Shifting.h): it leaves a regular lattice in
// place, moves a crowded particle away from its crowd, relaxes a disordered
// arrangement, moves a free-surface particle along the surface and not out
// of the fluid, and carries the velocity with the particle.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Lattice.hpp"
#include "mps/CellList.hpp"
#include "mps/Shifting.hpp"

using namespace mps;
using namespace mps::test;

namespace {

SchemeSettings fickian(double coefficient = 0.01) {
    SchemeSettings s;
    s.shifting = "fickian";
    s.shiftingCoefficient = coefficient;
    return s;
}

// One shift of every particle of `p`.
void shiftOnce(const StepConstants& k, Particles& p) {
    const CellList cells(p, k.model.largestRadius());
    std::vector<double> scratch[3];
    shiftParticles(k, cells, p, scratch);
}

// The spread (standard deviation) of n_i / n0 over the particles at least `margin` from the block's edges.
double interiorDensitySpread(const StepConstants& k, const Particles& p, double lo, double hi) {
    const double re = k.model.reNumberDensity;
    std::vector<double> n;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.x[i] < lo || p.x[i] > hi || p.y[i] < lo || p.y[i] > hi) continue;
        double sum = 0;
        for (std::size_t j = 0; j < p.size(); ++j) {
            const double r = std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
            if (j != i && r < re) sum += re / (0.85 * r + 0.15 * re) - 1;
        }
        n.push_back(sum / k.model.n0NumberDensity);
    }
    double mean = 0, var = 0;
    for (double v : n) mean += v / n.size();
    for (double v : n) var += (v - mean) * (v - mean) / n.size();
    return std::sqrt(var);
}

}  // namespace

TEST(Shifting, ARegularLatticeStaysInPlaceInsideAndOnItsEdges) {
    for (int dims : {2, 3}) {
        const double l0 = 0.01;
        const int side = dims == 3 ? 9 : 13;
        const StepConstants k = latticeConstants(dims, l0, fickian(0.1));
        Particles p = latticeBlock(dims, side, side, side, l0);
        const Particles before = p;
        shiftOnce(k, p);
        double inside = 0, edges = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double moved = std::max({std::abs(p.x[i] - before.x[i]), std::abs(p.y[i] - before.y[i]),
                                           std::abs(p.z[i] - before.z[i])});
            // Distance of each coordinate from the block's faces: how many are on a face, how many far inside.
            int onFace = 0, farInside = 0;
            for (int a = 0; a < dims; ++a) {
                const double c = a == 0 ? before.x[i] : a == 1 ? before.y[i] : before.z[i];
                const double fromFace = std::min(c, (side - 1) * l0 - c);
                onFace += fromFace < 0.5 * l0;
                farInside += fromFace > k.model.reNumberDensity;
            }
            if (farInside == dims) inside = std::max(inside, moved);
            if (onFace == 1 && farInside == dims - 1) edges = std::max(edges, moved);
        }
        // Inside by symmetry; on a face, away from its edges, the part along the surface is zero by symmetry. (The
        // row below the surface lacks the neighbours at 2 l0 and is pushed towards the surface until it
        // balances: by A W(2 l0) D/(2 n0) l0 a step at first, 1e-3 l0 here.)
        EXPECT_LT(inside, 1e-15) << dims << "D";
        EXPECT_LT(edges, 1e-15) << dims << "D";
    }
}

TEST(Shifting, ACrowdedParticleMovesAwayFromItsCrowdByAtMostMaxShift) {
    const double l0 = 0.01;
    const StepConstants k = latticeConstants(2, l0, fickian(0.01));
    Particles p = latticeBlock(2, 13, 13, 1, l0);
    const std::size_t i = latticeIndex(6, 6, 0, 13, 13);
    p.x[i] += 0.3 * l0;  // towards its right neighbour
    const double start = p.x[i];
    shiftOnce(k, p);
    EXPECT_LT(p.x[i] - start, -1e-4 * l0);
    EXPECT_NEAR(p.y[i], 6 * l0, 1e-15);

    const StepConstants capped = latticeConstants(2, l0, fickian(0.5));
    Particles q = latticeBlock(2, 13, 13, 1, l0);
    q.x[i] += 0.45 * l0;
    const double from = q.x[i];
    shiftOnce(capped, q);
    EXPECT_NEAR(q.x[i] - from, -capped.model.maxShift, 1e-12 * l0);
}

TEST(Shifting, ADisorderedArrangementRelaxes) {
    const double l0 = 0.01;
    const StepConstants k = latticeConstants(2, l0, fickian(0.01));
    Particles p = latticeBlock(2, 21, 21, 1, l0);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> shake(-0.2 * l0, 0.2 * l0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.x[i] += shake(random);
        p.y[i] += shake(random);
    }
    const double before = interiorDensitySpread(k, p, 5 * l0, 15 * l0);
    for (int step = 0; step < 100; ++step) shiftOnce(k, p);
    const double after = interiorDensitySpread(k, p, 5 * l0, 15 * l0);
    std::printf("spread of n/n0 inside: %.4f before, %.4f after 100 shifts\n", before, after);
    EXPECT_GT(before, 0.02);
    EXPECT_LT(after, 0.5 * before);
}

TEST(Shifting, AFreeSurfaceParticleMovesAlongTheSurface) {
    const double l0 = 0.01;
    const StepConstants k = latticeConstants(2, l0, fickian(0.05));
    Particles p = latticeBlock(2, 21, 10, 1, l0);
    const std::size_t top = latticeIndex(10, 9, 0, 21, 10);
    p.x[top] += 0.3 * l0;
    const double x0 = p.x[top], y0 = p.y[top];
    shiftOnce(k, p);
    const double dx = p.x[top] - x0, dy = p.y[top] - y0;
    std::printf("surface particle moved by (%.3g, %.3g) l0\n", dx / l0, dy / l0);
    // Back along the surface, towards its gap, and not out of the fluid (the normal of the asymmetry vector
    // leans towards the gap, so it moves a little inwards too).
    EXPECT_LT(dx, -1e-3 * l0);
    EXPECT_LT(dy, 1e-9 * l0);
}

TEST(Shifting, TheVelocityMovesWithTheParticle) {
    const double l0 = 0.01, shear = 3.0;  // u = shear y
    const StepConstants k = latticeConstants(2, l0, fickian(0.05));
    Particles p = latticeBlock(2, 13, 13, 1, l0);
    for (std::size_t i = 0; i < p.size(); ++i) p.u[i] = shear * p.y[i];
    const std::size_t i = latticeIndex(6, 6, 0, 13, 13);
    p.x[i] += 0.2 * l0;
    p.y[i] += 0.2 * l0;
    p.u[i] = shear * p.y[i];
    const double y0 = p.y[i], u0 = p.u[i];
    shiftOnce(k, p);
    const double dy = p.y[i] - y0;
    ASSERT_LT(dy, -1e-3 * l0);
    // The gradient model at a displaced particle is not exact: within a fifth.
    EXPECT_NEAR(p.u[i] - u0, shear * dy, 0.2 * std::abs(shear * dy));
}
