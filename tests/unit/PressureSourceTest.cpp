// The sources of the pressure equation (formulas/PressureSource.h) that
// Khayyer & Gotoh added: the higher-order source is the time derivative of
// the number density itself, so it must match a finite difference of n over
// a small move of a disordered set, at the edges too, and on the lattice it
// is the projection's rho/dt div u; the error-compensating terms act only
// while the density moves away from n0.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Lattice.hpp"
#include "formulas/PressureSource.h"
#include "mps/NeighbourList.hpp"
#include "mps/PressureSource.hpp"
#include "mps/SurfaceDetection.hpp"

using namespace mps;
using namespace mps::test;

namespace {

std::vector<double> numberDensities(const StepConstants& k, const Particles& p) {
    std::vector<double> n;
    std::vector<std::int32_t> surface;
    numberDensityAndSurface(k, neighboursOf(p, k), p, n, surface);
    return n;
}

// p moved by its velocities over `dt`.
Particles advanced(Particles p, double dt) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.x[i] += dt * p.u[i];
        p.y[i] += dt * p.v[i];
        p.z[i] += dt * p.w[i];
    }
    return p;
}

}  // namespace

TEST(PressureSource, TheHigherOrderRateIsTheTimeDerivativeOfTheNumberDensity) {
    for (int kernel : {0, 1})
        for (int dims : {2, 3}) {
            SchemeSettings s;
            s.kernel = kernel == 0 ? "improved" : "original";
            s.pressureSource = "higherOrder";
            const double l0 = 0.01;
            const StepConstants k = latticeConstants(dims, l0, s);
            const int side = dims == 3 ? 7 : 13;
            Particles p = latticeBlock(dims, side, side, side, l0);
            std::mt19937 random(11);
            std::uniform_real_distribution<double> shake(-0.25 * l0, 0.25 * l0), speed(-0.2, 0.2);
            for (std::size_t i = 0; i < p.size(); ++i) {
                p.x[i] += shake(random);
                p.y[i] += shake(random);
                if (dims == 3) p.z[i] += shake(random);
                p.u[i] = speed(random);
                p.v[i] = speed(random);
                if (dims == 3) p.w[i] = speed(random);
            }
            const double h = 1e-6;  // s: moves of 2e-7 m, 2e-5 l0
            const std::vector<double> ahead = numberDensities(k, advanced(p, h)),
                                      behind = numberDensities(k, advanced(p, -h));
            const NeighbourList list = neighboursOf(p, k);
            double worst = 0, typical = 0;
            for (std::size_t i = 0; i < p.size(); ++i) {
                const double want = (ahead[i] - behind[i]) / (2 * h);
                const double got = numberDensityRate(k, list, p, i);
                worst = std::max(worst, std::abs(got - want));
                typical = std::max(typical, std::abs(want));
            }
            // n/l0 ~ 500 per metre of relative motion at 0.2 m/s: rates of ~100 /s, differences to O(h^2).
            EXPECT_GT(typical, 10.0) << dims << "D";
            EXPECT_LT(worst, 1e-5 * typical) << s.kernel << " " << dims << "D";
        }
}

TEST(PressureSource, TheHigherOrderSourceOfAUniformCompressionIsTheProjectionsOnTheLattice) {
    SchemeSettings s;
    s.pressureSource = "higherOrder";
    const double l0 = 0.01, dt = 1e-3;
    const StepConstants k = latticeConstants(2, l0, s);
    Particles p = latticeBlock(2, 9, 9, 1, l0);
    for (std::size_t i = 0; i < p.size(); ++i) {  // a uniform compression, u = -0.5 x (div u = -1 /s)
        p.u[i] = -0.5 * (p.x[i] - 0.04);
        p.v[i] = -0.5 * (p.y[i] - 0.04);
    }
    const NeighbourList list = neighboursOf(p, k);
    std::vector<double> source;
    pressureSource(k, list, p, numberDensities(k, p), dt, source);
    const std::size_t centre = latticeIndex(4, 4, 0, 9, 9);
    const double rate = numberDensityRate(k, list, p, centre);
    EXPECT_GT(rate, 0);  // compressed: n grows
    EXPECT_DOUBLE_EQ(source[centre], -k.model.rho / dt * rate / k.model.rateNorm);
    // e' = -div u = 1 /s on the lattice: the source of the projection rho/dt div u
    EXPECT_NEAR(source[centre], -k.model.rho / dt * 1.0, 1e-9 * k.model.rho / dt);
}

// ECS (Khayyer & Gotoh 2011): -rho/dt (e' + |e| e' + |e'| e), e = (n - n0)/n0, e' its rate.
TEST(PressureSource, ErrorCompensationActsOnlyWhileTheDensityMovesAwayFromN0) {
    const double rho = 1000, dt = 1e-3, n0 = 5, norm = 6, f = mps_rate_source_factor(rho, dt);
    auto ecs = [&](double e, double rate) {
        return mps_pressure_source(MPS_SOURCE_ERROR_COMPENSATING, MPS_FLUID, n0 * (1 + e), n0, 0, 0, 0, 0, f, norm,
                                   rate * norm);
    };
    auto hs = [&](double e, double rate) {
        return mps_pressure_source(MPS_SOURCE_HIGHER_ORDER, MPS_FLUID, n0 * (1 + e), n0, 0, 0, 0, 0, f, norm,
                                   rate * norm);
    };
    EXPECT_DOUBLE_EQ(hs(0.02, 3), -rho / dt * 3);
    EXPECT_DOUBLE_EQ(ecs(0, 3), hs(0, 3));             // at n0: the rate alone
    EXPECT_DOUBLE_EQ(ecs(0.02, 0), 0);                 // still: nothing, whatever the error
    EXPECT_NEAR(ecs(0.02, -3), hs(0.02, -3), 1e-9);    // compressed and relaxing: left alone
    EXPECT_NEAR(ecs(-0.02, 3), hs(-0.02, 3), 1e-9);    // expanded and recovering: left alone
    EXPECT_DOUBLE_EQ(ecs(0.02, 3), hs(0.02, 3) * (1 + 2 * 0.02));    // compressing further: resisted more
    EXPECT_DOUBLE_EQ(ecs(-0.02, -3), hs(-0.02, -3) * (1 + 2 * 0.02));
    // Dummies are not in the equation: the density term, as for every source.
    EXPECT_DOUBLE_EQ(mps_pressure_source(MPS_SOURCE_ERROR_COMPENSATING, MPS_DUMMY, 1.1 * n0, n0, -2, 0, 0, 0, f, norm,
                                         7),
                     -2 * 0.1);
}

TEST(PressureSource, TheReferenceStepHoldsTheMixedSourcesDensityCoefficient) {
    // Without a reference step gamma is the case's at every dt.
    EXPECT_EQ(mps_mixed_gamma(0.01, 0, 1e-5), 0.01);
    // At and above the reference step, the case's gamma; below it, gamma rho/dt^2 is that of the reference step.
    EXPECT_EQ(mps_mixed_gamma(0.01, 1.5e-4, 1.5e-4), 0.01);
    EXPECT_EQ(mps_mixed_gamma(0.01, 1.5e-4, 3e-4), 0.01);
    for (double dt : {1e-4, 7.5e-5, 1e-6}) {
        const double gamma = mps_mixed_gamma(0.01, 1.5e-4, dt);
        EXPECT_NEAR(gamma / (dt * dt), 0.01 / (1.5e-4 * 1.5e-4), 1e-9 * 0.01 / (1.5e-4 * 1.5e-4)) << dt;
    }
}

TEST(PressureSource, TheMixedSourceTakesTheGammaOfItsStep) {
    // The reference's source with referenceDeltaT at half that step is the fixed-gamma source with gamma / 4.
    SchemeSettings s, quarter;
    s.referenceDeltaT = 2e-4;
    quarter.gamma = s.gamma / 4;
    const double l0 = 0.01, dt = 1e-4;
    const StepConstants k = latticeConstants(2, l0, s), kq = latticeConstants(2, l0, quarter);
    Particles p = latticeBlock(2, 9, 9, 1, l0);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> shake(-0.2 * l0, 0.2 * l0), speed(-0.2, 0.2);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.x[i] += shake(random);
        p.y[i] += shake(random);
        p.u[i] = speed(random);
        p.v[i] = speed(random);
    }
    std::vector<double> held, fixed;
    pressureSource(k, neighboursOf(p, k), p, numberDensities(k, p), dt, held);
    pressureSource(kq, neighboursOf(p, kq), p, numberDensities(kq, p), dt, fixed);
    double largest = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(held[i], fixed[i], 1e-9 * std::fabs(fixed[i]) + 1e-9) << i;
        largest = std::max(largest, std::fabs(held[i] - fixed[i]));
    }
    // And it differs from the case's gamma at that step: the test can tell the two apart.
    std::vector<double> plain;
    SchemeSettings unheld;
    const StepConstants ku = latticeConstants(2, l0, unheld);
    pressureSource(ku, neighboursOf(p, ku), p, numberDensities(ku, p), dt, plain);
    double apart = 0;
    for (std::size_t i = 0; i < p.size(); ++i) apart = std::max(apart, std::fabs(plain[i] - held[i]));
    EXPECT_GT(apart, 1e3 * (largest + 1e-9));
}
