// Kernel weights, n0, lambda and |F|0 against sums over the lattice written
// out here, and the neighbour counts every MPS text quotes.

#include <gtest/gtest.h>

#include <cmath>

#include "mps/KernelWeight.hpp"
#include "mps/LatticeReference.hpp"

using namespace mps;

TEST(KernelWeight, ImprovedIsFiniteAtZeroAndVanishesAtTheRadius) {
    const double re = 2.1;
    EXPECT_DOUBLE_EQ(kernelWeight(KernelType::Improved, 0, re), 1 / 0.15 - 1);
    EXPECT_DOUBLE_EQ(kernelWeight(KernelType::Improved, 1, re), re / (0.85 + 0.15 * re) - 1);
    EXPECT_DOUBLE_EQ(kernelWeight(KernelType::Improved, re, re), 0);
    EXPECT_DOUBLE_EQ(kernelWeight(KernelType::Original, 1, re), re - 1);
    EXPECT_DOUBLE_EQ(kernelWeight(KernelType::Original, 3, re), 0);
}

TEST(LatticeReference, ThreeDimensionsAtTwoPointOneHasThirtyTwoNeighbours) {
    const double l0 = 0.005, re = 2.1 * l0;
    double n0 = 0, wr2 = 0;
    int count = 0;
    // r^2 / l0^2 in {1, 2, 3, 4}: 6 + 12 + 8 + 6 lattice points.
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j)
            for (int k = -2; k <= 2; ++k) {
                const int m = i * i + j * j + k * k;
                if (m == 0 || m > 4) continue;
                const double r = std::sqrt(m) * l0;
                const double w = re / (0.85 * r + 0.15 * re) - 1;
                ++count;
                n0 += w;
                wr2 += w * r * r;
            }
    const LatticeSums sums = latticeSums(KernelType::Improved, 3, l0, re);
    EXPECT_EQ(count, 32);
    EXPECT_EQ(sums.neighbours, 32);
    EXPECT_NEAR(sums.n0, n0, 1e-12 * n0);
    EXPECT_NEAR(sums.lambda, wr2 / n0, 1e-12 * sums.lambda);
}

TEST(LatticeReference, TwoDimensionsCountsAndLambda) {
    const double l0 = 0.01;
    // 2D: re = 2.1 l0 holds r^2/l0^2 in {1, 2, 4}: 12 points; re = 3.1 l0 adds {5, 8, 9}: 28.
    EXPECT_EQ(latticeSums(KernelType::Improved, 2, l0, 2.1 * l0).neighbours, 12);
    EXPECT_EQ(latticeSums(KernelType::Improved, 2, l0, 3.1 * l0).neighbours, 28);
    // Original kernel, re = 2.1 l0, by hand: 4 (2.1 - 1) + 4 (2.1/sqrt 2 - 1) + 4 (2.1/2 - 1).
    const double n0 = 4 * (2.1 - 1) + 4 * (2.1 / std::sqrt(2.0) - 1) + 4 * (2.1 / 2 - 1);
    const double lambda =
        (4 * (2.1 - 1) * 1 + 4 * (2.1 / std::sqrt(2.0) - 1) * 2 + 4 * (2.1 / 2 - 1) * 4) / n0;
    const LatticeSums sums = latticeSums(KernelType::Original, 2, l0, 2.1 * l0);
    EXPECT_NEAR(sums.n0, n0, 1e-12);
    EXPECT_NEAR(sums.lambda, lambda * l0 * l0, 1e-12 * l0 * l0);
}

TEST(LatticeReference, FlatSurfaceAsymmetryPointsOutOfTheFluid) {
    // F0 = D/n0 |sum over the half-plane below and the own row of (r_i - r_j)/r W|:
    // the own row cancels, so only the rows below count, all pushing up.
    const double l0 = 1, re = 2.1;
    const LatticeSums all = latticeSums(KernelType::Improved, 2, l0, re);
    double Fy = 0;
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= -1; ++j) {
            const double r = std::hypot(i, j);
            if (r < re) Fy += -j / r * (re / (0.85 * r + 0.15 * re) - 1);
        }
    EXPECT_NEAR(all.F0, 2 / all.n0 * Fy, 1e-12);
}
