// Number density and surface detection against sums written out by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "mps/NumberDensity.hpp"

using namespace mps;

namespace {

// A 2D block of nx x ny particles of pitch s.
Particles block(int nx, int ny, double s) {
    Particles p;
    p.dimensions = 2;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) p.add(i * s, j * s, 0, ParticleType::Fluid, -1);
    return p;
}

}  // namespace

TEST(NumberDensity, LatticeReferenceMatchesTheKernelSum) {
    SchemeSettings s;  // improved kernel, re = 2.1 l0
    const double l0 = 0.01, re = 2.1 * l0;
    double n0 = 0;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j) {
            const double r = std::hypot(i * l0, j * l0);
            if ((i || j) && r < re) n0 += re / (0.85 * r + 0.15 * re) - 1;
        }
    EXPECT_NEAR(latticeReference(s, 2, l0).n0, n0, 1e-12);
    s.kernel = "original";
    double n0Original = 0;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j) {
            const double r = std::hypot(i * l0, j * l0);
            if ((i || j) && r < re) n0Original += re / r - 1;
        }
    EXPECT_NEAR(latticeReference(s, 2, l0).n0, n0Original, 1e-12);
}

TEST(NumberDensity, InteriorIsOneAndTheEdgesAreSurface) {
    SchemeSettings s;
    Particles p = block(12, 12, 0.01);
    evaluateNumberDensity(s, 0.01, p);
    const auto at = [&](int i, int j) { return static_cast<std::size_t>(j * 12 + i); };
    EXPECT_NEAR(p.n[at(6, 6)], 1.0, 1e-12);
    EXPECT_EQ(p.surface[at(6, 6)], 0);
    EXPECT_EQ(p.surface[at(6, 11)], 1);  // top row
    EXPECT_EQ(p.surface[at(0, 6)], 1);   // left column
    EXPECT_EQ(p.surface[at(6, 9)], 0);   // three rows in: a full neighbourhood
    EXPECT_LT(p.n[at(6, 11)], 0.97);
}

TEST(NumberDensity, IsolatedParticleIsSurface) {
    SchemeSettings s;
    Particles p = block(1, 1, 0.01);
    evaluateNumberDensity(s, 0.01, p);
    EXPECT_EQ(p.n[0], 0.0);
    EXPECT_EQ(p.surface[0], 1);
}
