// The MPS models on the interior of a lattice, where they are exact: the
// gradient model (Eq. 5) reproduces the gradient of a linear field and the
// Laplacian model (Eq. 7-8) the Laplacian of a quadratic one, because the
// lattice sums of odd powers of r_ij vanish and lambda is defined by the
// same sum. Near the edges the neighbourhood is truncated and they are not.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Lattice.hpp"
#include "mps/CellList.hpp"
#include "mps/ExplicitStep.hpp"
#include "mps/KernelWeight.hpp"
#include "mps/NeighbourList.hpp"
#include "formulas/Laplacian.h"
#include "mps/PressureEquation.hpp"
#include "mps/PressureGradient.hpp"
#include "mps/PressureSource.hpp"
#include "mps/SurfaceDetection.hpp"

using namespace mps;
using namespace mps::test;

namespace {

struct Block {
    int dims, nx, ny, nz;
    double l0;
    StepConstants k;
    Particles p;
    CellList cells;
    NeighbourList list;

    Block(int d, int n, double spacing, const SchemeSettings& schemes = {})
        : dims(d),
          nx(n),
          ny(n),
          nz(d == 3 ? n : 1),
          l0(spacing),
          k(latticeConstants(d, spacing, schemes)),
          p(latticeBlock(d, n, n, n, spacing)) {
        search();
    }
    // The neighbour list again, after the particles were moved or added.
    void search() {
        cells.build(p, k.model.largestRadius());
        list.build(cells, p, k.model.largestRadius());
    }
    std::size_t centre() const { return latticeIndex(nx / 2, ny / 2, dims == 3 ? nz / 2 : 0, nx, ny); }
};

// <lap phi>_i = 2D/(n0 lambda) sum_j (phi_j - phi_i) W, as the pressure equation and viscosity use it.
double laplacian(const Block& b, const std::vector<double>& phi, std::size_t i) {
    const MpsModel& m = b.k.model;
    double sum = 0;
    for (const std::uint32_t* j = b.list.begin(i); j != b.list.end(i); ++j) {
        const double r = std::sqrt(std::pow(b.p.x[*j] - b.p.x[i], 2) + std::pow(b.p.y[*j] - b.p.y[i], 2) +
                                   std::pow(b.p.z[*j] - b.p.z[i], 2));
        sum += (phi[*j] - phi[i]) * kernelWeight(m.kernel, r, m.reLaplacian);
    }
    return 2.0 * b.dims / (m.n0Laplacian * m.lambda) * sum;
}

}  // namespace

TEST(MpsOperators, GradientOfALinearFieldIsExactInTheInterior) {
    for (const char* type : {"minimum", "symmetric", "corrected"})
        for (int dims : {2, 3}) {
            SchemeSettings s;
            s.pressureGradient = type;
            Block b(dims, dims == 3 ? 9 : 15, 0.01, s);
            const double a[3] = {120, -40, dims == 3 ? 75.0 : 0.0};
            for (std::size_t i = 0; i < b.p.size(); ++i)
                b.p.p[i] = 3000 + a[0] * b.p.x[i] + a[1] * b.p.y[i] + a[2] * b.p.z[i];
            double g[3];
            pressureGradient(b.k, b.list, b.p, b.centre(), g);
            // Rounding only: sums of ~30 terms of size 2 p / l0 = 6e5 (symmetric form).
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(g[c], a[c], 1e-8) << type << " " << dims << "D component " << c;
        }
}

// Khayyer & Gotoh's corrective matrix makes the gradient of a linear field
// exact at every particle of a disordered set, the edges included, where the
// uncorrected model is off by a large part of it.
TEST(MpsOperators, CorrectedGradientOfALinearFieldIsExactOnADisorderedSet) {
    for (int dims : {2, 3}) {
        SchemeSettings corrected, uncorrected;
        corrected.pressureGradient = "corrected";
        Block b(dims, dims == 3 ? 9 : 15, 0.01, corrected);
        std::mt19937 random(5);
        std::uniform_real_distribution<double> shake(-0.3 * b.l0, 0.3 * b.l0);
        for (std::size_t i = 0; i < b.p.size(); ++i) {
            b.p.x[i] += shake(random);
            b.p.y[i] += shake(random);
            if (dims == 3) b.p.z[i] += shake(random);
        }
        b.search();
        const double a[3] = {120, -40, dims == 3 ? 75.0 : 0.0};
        for (std::size_t i = 0; i < b.p.size(); ++i)
            b.p.p[i] = 3000 + a[0] * b.p.x[i] + a[1] * b.p.y[i] + a[2] * b.p.z[i];
        const StepConstants plain = latticeConstants(dims, b.l0, uncorrected);
        double worstCorrected = 0, worstPlain = 0;
        for (std::size_t i = 0; i < b.p.size(); ++i) {
            double g[3], h[3];
            pressureGradient(b.k, b.list, b.p, i, g);
            pressureGradient(plain, b.list, b.p, i, h);
            for (int c = 0; c < 3; ++c) {
                worstCorrected = std::max(worstCorrected, std::abs(g[c] - a[c]));
                worstPlain = std::max(worstPlain, std::abs(h[c] - a[c]));
            }
        }
        // Rounding only: the matrix solve of sums of ~30 terms of size p / l0 = 3e5.
        EXPECT_LT(worstCorrected, 1e-7) << dims << "D";
        EXPECT_GT(worstPlain, 20.0) << dims << "D";
    }
}

TEST(MpsOperators, CorrectedGradientOfAParticleWithNeighboursOnALineIsTheUncorrectedOne) {
    SchemeSettings corrected;
    corrected.pressureGradient = "corrected";
    Block b(2, 3, 0.01, corrected);
    Particles line;
    line.dimensions = 2;
    for (int k = 0; k < 3; ++k) line.add(k * b.l0, 0, 0, ParticleType::Fluid, -1);
    for (int k = 0; k < 3; ++k) line.p[k] = 50.0 * k;
    b.p = line;
    b.search();
    double g[3];
    pressureGradient(b.k, b.list, b.p, 1, g);
    // C_i does not exist (no neighbour off the x axis): D/n0 sum_j (p_j - p_i) x_ij / x_ij^2 W.
    const double w = kernelWeight(b.k.model.kernel, b.l0, b.k.model.reGradient);
    EXPECT_NEAR(g[0], 2.0 / b.k.model.n0Gradient * 2 * 50.0 / b.l0 * w, 1e-9);
    EXPECT_EQ(g[1], 0.0);
}

// Still water against a wall that rises above it: the fluid's pressure is
// rho g (h - y), 0 on its top row (y = h), and the wall particles below the
// water line carry the same field; those above it are on the surface with
// p = 0, as the solver leaves them. The corrected gradient skips those dry
// walls, so at the top corner, where the surface meets the wall, it is the
// hydrostatic one; taken in, their p = 0 above the line (where the field
// would be negative) tilts it towards the wall.
TEST(MpsOperators, CorrectedGradientAtTheContactLineSkipsTheDryWall) {
    SchemeSettings corrected;
    corrected.pressureGradient = "corrected";
    Block b(2, 3, 0.01, corrected);
    const double l0 = b.l0, h = 9 * l0, rhoG = 1000 * 9.81;
    Particles tank;
    tank.dimensions = 2;
    for (int j = 0; j <= 9; ++j)
        for (int i = 0; i < 8; ++i) tank.add((i + 0.5) * l0, j * l0, 0, ParticleType::Fluid, -1);
    for (int j = 0; j <= 14; ++j)
        for (int i = 1; i <= 2; ++i) tank.add((0.5 - i) * l0, j * l0, 0, ParticleType::Wall, -1);
    std::size_t corner = 0;
    for (std::size_t k = 0; k < tank.size(); ++k) {
        const bool dry = tank.type[k] == MPS_WALL && tank.y[k] > h + 0.5 * l0;
        tank.p[k] = dry ? 0 : rhoG * (h - tank.y[k]);
        tank.surface[k] = dry || (tank.type[k] == MPS_FLUID && tank.y[k] > h - 0.5 * l0);
        if (tank.type[k] == MPS_FLUID && tank.y[k] > h - 0.5 * l0 && tank.x[k] < l0) corner = k;
    }
    b.p = tank;
    b.search();
    double g[3];
    pressureGradient(b.k, b.list, b.p, corner, g);
    EXPECT_NEAR(g[0], 0, 1e-9 * rhoG);
    EXPECT_NEAR(g[1], -rhoG, 1e-9 * rhoG);
    for (std::size_t k = 0; k < tank.size(); ++k) b.p.surface[k] = 0;  // the dry walls taken in
    pressureGradient(b.k, b.list, b.p, corner, g);
    // 7 % of rho g towards the wall (-728 Pa/m): the force -grad p pushes the corner away from it.
    EXPECT_LT(g[0], -0.05 * rhoG);
}

// The gradient takes p_min in the same walk as its sums (formulas/PressureGradient.h, mps_gradient_sums): on a
// disordered set with a field that is not linear it is still Koshizuka & Oka's D/n0 sum (p_j - p_min) r_ij/r^2 W,
// written here pair by pair with p_min found first.
TEST(MpsOperators, MinimumGradientInOneWalkIsThePairwiseSumAgainstPMin) {
    for (int dims : {2, 3}) {
        Block b(dims, dims == 3 ? 9 : 15, 0.01);
        std::mt19937 random(11);
        std::uniform_real_distribution<double> shake(-0.3 * b.l0, 0.3 * b.l0), noise(-200, 200);
        for (std::size_t i = 0; i < b.p.size(); ++i) {
            b.p.x[i] += shake(random);
            b.p.y[i] += shake(random);
            if (dims == 3) b.p.z[i] += shake(random);
        }
        b.search();
        for (std::size_t i = 0; i < b.p.size(); ++i) b.p.p[i] = 3000 - 9810 * b.p.y[i] + noise(random);
        const MpsModel& m = b.k.model;
        double worst = 0, largest = 0;
        for (std::size_t i = 0; i < b.p.size(); ++i) {
            double pMin = b.p.p[i];
            for (const std::uint32_t* j = b.list.begin(i); j != b.list.end(i); ++j) {
                const double r = std::sqrt(std::pow(b.p.x[*j] - b.p.x[i], 2) + std::pow(b.p.y[*j] - b.p.y[i], 2) +
                                           std::pow(b.p.z[*j] - b.p.z[i], 2));
                if (r < m.reGradient) pMin = std::min(pMin, b.p.p[*j]);
            }
            double want[3] = {0, 0, 0};
            for (const std::uint32_t* j = b.list.begin(i); j != b.list.end(i); ++j) {
                const double d[3] = {b.p.x[*j] - b.p.x[i], b.p.y[*j] - b.p.y[i], b.p.z[*j] - b.p.z[i]};
                const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                if (r2 >= m.reGradient * m.reGradient || r2 <= 0) continue;
                const double f = (b.p.p[*j] - pMin) / r2 * kernelWeight(m.kernel, std::sqrt(r2), m.reGradient);
                for (int c = 0; c < 3; ++c) want[c] += dims / m.n0Gradient * f * d[c];
            }
            double g[3];
            pressureGradient(b.k, b.list, b.p, i, g);
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(g[c] - want[c]));
                largest = std::max(largest, std::abs(want[c]));
            }
        }
        // Rounding only: sums of ~30 terms of size p / l0 = 3e5 against gradients of ~1e4 to 1e5 Pa/m.
        EXPECT_LT(worst, 1e-6) << dims << "D";
        EXPECT_GT(largest, 1e4) << dims << "D";
    }
}

TEST(MpsOperators, GradientNearAnEdgeIsNotExact) {
    Block b(2, 15, 0.01);
    for (std::size_t i = 0; i < b.p.size(); ++i) b.p.p[i] = 100 * b.p.x[i];
    double g[3];
    pressureGradient(b.k, b.list, b.p, latticeIndex(0, 7, 0, 15, 15), g);  // left edge: one-sided
    EXPECT_GT(std::abs(g[0] - 100), 10.0);
}

TEST(MpsOperators, LaplacianOfAQuadraticFieldIsExactInTheInterior) {
    for (int dims : {2, 3}) {
        Block b(dims, dims == 3 ? 11 : 17, 0.01);
        std::vector<double> phi(b.p.size()), phiX(b.p.size());
        for (std::size_t i = 0; i < b.p.size(); ++i) {
            phi[i] = b.p.x[i] * b.p.x[i] + b.p.y[i] * b.p.y[i] + b.p.z[i] * b.p.z[i];  // lap = 2D
            phiX[i] = 5 * b.p.x[i] * b.p.x[i] + 2 * b.p.x[i];                          // lap = 10
        }
        EXPECT_NEAR(laplacian(b, phi, b.centre()), 2.0 * dims, 1e-9) << dims << "D";
        EXPECT_NEAR(laplacian(b, phiX, b.centre()), 10.0, 1e-9) << dims << "D";
    }
}

// The higher-order Laplacian's weight is the kernel's W'' + (D - 3) W' / r:
// checked against finite differences of W itself, both kernels, 2D and 3D.
TEST(MpsOperators, HigherOrderLaplacianWeightIsMadeOfTheKernelsDerivatives) {
    const double re = 3.1;
    for (int kernel : {MPS_KERNEL_IMPROVED, MPS_KERNEL_ORIGINAL})
        for (int dims : {2, 3})
            for (double r : {0.4, 1.0, 1.7, 2.5, 3.0}) {
                const double h = 1e-4, w0 = mps_weight(kernel, r, re);
                const double slope = (mps_weight(kernel, r + h, re) - mps_weight(kernel, r - h, re)) / (2 * h);
                const double curvature =
                    (mps_weight(kernel, r + h, re) - 2 * w0 + mps_weight(kernel, r - h, re)) / (h * h);
                EXPECT_NEAR(mps_weight_slope(kernel, r, re), slope, 1e-6 * std::abs(slope)) << kernel << " " << r;
                const double want = curvature + (dims - 3) * slope / r;
                EXPECT_NEAR(mps_laplacian_weight(MPS_LAPLACIAN_HIGHER_ORDER, kernel, dims, r, re), want,
                            1e-5 * std::abs(want))
                    << kernel << " " << dims << "D r " << r;
                EXPECT_EQ(mps_laplacian_weight(MPS_LAPLACIAN_STANDARD, kernel, dims, r, re), w0);
            }
    EXPECT_EQ(mps_weight_slope(MPS_KERNEL_IMPROVED, 3.2, re), 0);
    EXPECT_EQ(mps_laplacian_weight(MPS_LAPLACIAN_HIGHER_ORDER, MPS_KERNEL_IMPROVED, 2, 3.2, re), 0);
}

// The pressure equation's rows, by either Laplacian and at either radius, are
// exact for a quadratic field on the interior of the lattice: the higher-order
// model's coefficient is scaled on the lattice (formulas/Laplacian.h), as
// lambda scales the standard one's.
TEST(MpsOperators, ThePressureEquationsLaplacianOfAQuadraticFieldIsExactOnTheLattice) {
    for (const char* laplacian : {"standard", "higherOrder"})
        for (int dims : {2, 3})
            for (double radius : {2.1, 3.1}) {
                SchemeSettings s;
                s.pressureLaplacian = laplacian;
                s.radiusLaplacian = radius;
                Block b(dims, dims == 3 ? 9 : 15, 0.01, s);
                std::vector<std::int32_t> surface(b.p.size(), 0);  // one face, out of the centre's reach
                for (std::size_t j = 0; j < b.p.size(); ++j) surface[j] = b.p.x[j] < 0.5 * b.l0;
                PressureSystem sys;
                assemblePressureEquation(b.k, b.list, b.p, surface, std::vector<double>(b.p.size(), 0), {}, sys);
                const std::size_t i = b.centre();
                double lap = 0, nearest = 0, diagonal = 0;  // -(A phi)_i, and two entries of the row
                for (int e = sys.rowStart[i]; e < sys.rowStart[i + 1]; ++e) {
                    const std::size_t j = sys.column[e];
                    const double phi = std::pow(b.p.x[j], 2) + std::pow(b.p.y[j], 2) + std::pow(b.p.z[j], 2);
                    lap -= sys.value[e] * phi;
                    if (j == i) diagonal = sys.value[e];
                    if (j == i + 1) nearest = -sys.value[e];
                }
                EXPECT_NEAR(lap, 2.0 * dims, 1e-9 * 2 * dims) << laplacian << " " << dims << "D " << radius;
                // Not the same weights: the nearest neighbour's share of the diagonal, W(l0) / n0 for the
                // standard model, differs.
                const double share = nearest / diagonal;
                const double standardShare =
                    kernelWeight(b.k.model.kernel, b.l0, b.k.model.reLaplacian) / b.k.model.n0Laplacian;
                if (std::string(laplacian) == "standard")
                    EXPECT_NEAR(share, standardShare, 1e-12);
                else
                    EXPECT_GT(std::abs(share / standardShare - 1), 0.04) << dims << "D " << radius;  // 5-16 %
            }
}

TEST(MpsOperators, ViscosityOfAShearFlowIsItsLaplacian) {
    // u = (c y^2, 0): nu lap u = (2 c nu, 0); gravity off to see it alone.
    Block b(2, 17, 0.01);
    b.k.gravity = {0, 0, 0};
    b.k.model.nu = 1e-3;
    const double c = 50;
    for (std::size_t i = 0; i < b.p.size(); ++i) b.p.u[i] = c * b.p.y[i] * b.p.y[i];
    const std::size_t i = b.centre();
    const double u0 = b.p.u[i], dt = 1e-4;
    std::vector<double> scratch[3];
    explicitStep(b.k, b.list, dt, b.p, scratch);
    EXPECT_NEAR((b.p.u[i] - u0) / dt, 2 * c * b.k.model.nu, 1e-9);
    EXPECT_NEAR(b.p.x[i], (b.nx / 2) * b.l0 + dt * b.p.u[i], 1e-15);
}

TEST(MpsOperators, DivergenceOfALinearVelocityIsExactInTheInterior) {
    Block b(3, 9, 0.01);
    for (std::size_t i = 0; i < b.p.size(); ++i) {
        b.p.u[i] = 2 * b.p.x[i];
        b.p.v[i] = -0.5 * b.p.y[i];
        b.p.w[i] = 3 * b.p.z[i] + b.p.x[i];
    }
    EXPECT_NEAR(velocityDivergence(b.k, b.list, b.p, b.centre()), 4.5, 1e-10);
}

TEST(SurfaceDetection, InteriorIsFullAndTheEdgesAreSurface) {
    for (const char* type : {"numberDensity", "asymmetry"}) {
        SchemeSettings s;
        s.surfaceDetection = type;
        Block b(2, 12, 0.01, s);
        std::vector<double> n;
        numberDensityAndSurface(b.k, b.list, b.p, n, b.p.surface);
        const auto at = [&](int i, int j) { return latticeIndex(i, j, 0, 12, 12); };
        EXPECT_NEAR(n[at(6, 6)], b.k.model.n0NumberDensity, 1e-12);
        EXPECT_EQ(b.p.surface[at(6, 6)], 0) << type;
        EXPECT_EQ(b.p.surface[at(6, 11)], 1) << type;  // top row
        EXPECT_EQ(b.p.surface[at(0, 6)], 1) << type;   // left column
        EXPECT_EQ(b.p.surface[at(6, 9)], 0) << type;   // three rows in: a full neighbourhood
    }
}

TEST(SurfaceDetection, AsymmetryKeepsAnInteriorParticleWithAThinNeighbourhood) {
    // Remove a few particles symmetrically around the centre: n* drops below
    // beta n0 but F stays zero, so only numberDensity calls it surface.
    for (const char* type : {"numberDensity", "asymmetry"}) {
        SchemeSettings s;
        s.surfaceDetection = type;
        Block b(2, 13, 0.01, s);
        const std::size_t c = b.centre();
        for (std::size_t i = 0; i < b.p.size(); ++i) {
            const double dx = b.p.x[i] - b.p.x[c], dy = b.p.y[i] - b.p.y[c];
            if (std::abs(std::abs(dx) - 0.02) < 1e-9 && std::abs(dy) < 1e-9) b.p.x[i] += 10;  // (+-2, 0)
            if (std::abs(std::abs(dy) - 0.02) < 1e-9 && std::abs(dx) < 1e-9) b.p.x[i] += 10;  // (0, +-2)
        }
        b.search();
        std::vector<double> n;
        numberDensityAndSurface(b.k, b.list, b.p, n, b.p.surface);
        EXPECT_LT(n[c], b.k.model.beta * b.k.model.n0NumberDensity);
        EXPECT_GT(n[c], sparseNumberDensity * b.k.model.n0NumberDensity);
        EXPECT_EQ(b.p.surface[c], std::string(type) == "numberDensity" ? 1 : 0) << type;
    }
}

TEST(SurfaceDetection, IsolatedParticleIsSurfaceAndDummiesNever) {
    Block b(2, 1, 0.01);
    b.p.add(5, 5, 0, ParticleType::Dummy, -1);
    b.search();
    std::vector<double> n;
    numberDensityAndSurface(b.k, b.list, b.p, n, b.p.surface);
    EXPECT_EQ(n[0], 0.0);
    EXPECT_EQ(b.p.surface[0], 1);
    EXPECT_EQ(b.p.surface[1], 0);
}
