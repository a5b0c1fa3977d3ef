/* Right-hand side of the pressure Poisson equation <lap p>_i = source_i at
 * the predicted state (positions r*, velocities u*), chosen by
 * pressureSource in system/mpsSchemes
 * (case/choices/PressureSourceChoices.hpp; on the device the build define
 * PRESSURE_SOURCE holds its id):
 *  - density (Koshizuka & Oka 1996, Eq. 9): -rho/dt^2 (n* - n0)/n0;
 *  - mixed (Tanaka & Masunaga 2010 as written by Lee et al. 2011, Eq. 10):
 *    (1 - gamma) rho/dt <div u*> - gamma rho/dt^2 (n* - n0)/n0, the
 *    divergence by the gradient model (Eq. 5) over every neighbour within the
 *    gradient radius: <div u>_i = D/n0 sum_j (u_j - u_i).(r_j - r_i) / r_ij^2 W;
 *    with `referenceDeltaT` dt_ref, gamma is the weight at dt_ref and at a
 *    smaller step gamma (dt/dt_ref)^2 (mps_mixed_gamma);
 *  - higherOrder (Khayyer & Gotoh 2009, HS): -rho/dt (1/n0) (Dn/Dt)*, the time
 *    derivative of the number density taken analytically,
 *    Dn/Dt = sum_j W'(r_ij) (r_j - r_i).(u_j - u_i) / r_ij over every
 *    neighbour within the number-density radius (3D: Khayyer & Gotoh 2012);
 *  - errorCompensating (Khayyer & Gotoh 2011, HS + ECS): with e = (n* - n0)/n0
 *    and e' = (1/n0) (Dn/Dt)*, -rho/dt (e' + |e| e' + |e'| e): the two added
 *    terms push the density back towards n0 in proportion to how far it is
 *    off and how fast it moves. The paper takes e and e' at the start of the
 *    step; they are taken at the prediction here, as the other sources are.
 * The papers' e' divides by n0. On the initial lattice that makes e' of a
 * uniform expansion 1.34 times -div u in 2D and 1.03 times in 3D (improved
 * kernel, radius 2.1; 1.12-1.42 in 2D over the kernels and radii 2.1-3.5),
 * and the source as much too strong, which the projection overshoots. So e'
 * divides by the lattice's -sum_j W'(r_j) r_j / D instead (rateNorm,
 * LatticeReference.hpp), which makes e' = -div u there exactly, as lambda
 * makes the Laplacian exact; the sum tends to n0 as the radius grows.
 * Dummy particles, which are not in the equation, get the density term. */
#ifndef MPS_FORMULAS_PRESSURE_SOURCE_H
#define MPS_FORMULAS_PRESSURE_SOURCE_H

#ifndef __OPENCL_VERSION__
#include "formulas/ParticleTypes.h"
#include "formulas/Weight.h"
#endif

#define MPS_SOURCE_DENSITY 0
#define MPS_SOURCE_MIXED 1
#define MPS_SOURCE_HIGHER_ORDER 2
#define MPS_SOURCE_ERROR_COMPENSATING 3

/* -rho / dt^2 */
MPS_INLINE mps_real mps_density_source_factor(mps_real rho, mps_real dt) { return -rho / (dt * dt); }

/* (1 - gamma) rho / dt */
MPS_INLINE mps_real mps_divergence_source_factor(mps_real gamma, mps_real rho, mps_real dt) {
    return (1 - gamma) * rho / dt;
}

/* The mixed source's gamma at the step dt. The density term's coefficient
 * gamma rho/dt^2 grows as the step shrinks, and with it the pressure that the
 * number density's particle-scale noise drives: at a fixed gamma, halving dt
 * quadruples it, until p flips between 0 and twice its value from step to
 * step (RESULTS.md, "the flip is the density term's"). With referenceDeltaT
 * dt_ref > 0 the coefficient is held at most at its value at dt_ref: gamma
 * (dt/dt_ref)^2 below dt_ref, gamma above it. 0 keeps gamma fixed. */
MPS_INLINE mps_real mps_mixed_gamma(mps_real gamma, mps_real referenceDeltaT, mps_real dt) {
    if (referenceDeltaT <= 0 || dt >= referenceDeltaT) return gamma;
    const mps_real ratio = dt / referenceDeltaT;
    return gamma * ratio * ratio;
}

/* -rho / dt, the factor of the rate e' = Dn/Dt / rateNorm */
MPS_INLINE mps_real mps_rate_source_factor(mps_real rho, mps_real dt) { return -rho / dt; }

/* Whether the source of a particle of `type` by the source with id `scheme` needs the velocity divergence. */
MPS_INLINE bool mps_source_needs_divergence(int scheme, int type) {
    return scheme == MPS_SOURCE_MIXED && mps_has_pressure(type);
}

/* Whether it needs Dn/Dt. */
MPS_INLINE bool mps_source_needs_rate(int scheme, int type) {
    return (scheme == MPS_SOURCE_HIGHER_ORDER || scheme == MPS_SOURCE_ERROR_COMPENSATING) &&
           mps_has_pressure(type);
}

/* The pair term of Dn/Dt, a neighbour within the number-density radius re:
 * W'(r) dr/dt with dr/dt = (r_j - r_i).(u_j - u_i) / r, r2 = r_ij^2,
 * (dx, dy, dz) = r_j - r_i, (du, dv, dw) = u_j - u_i. */
MPS_INLINE void mps_density_rate_add(mps_acc* sum, int kernelType, mps_real re, mps_real r2, mps_real dx,
                                     mps_real dy, mps_real dz, mps_real du, mps_real dv, mps_real dw) {
    if (r2 <= 0) return;
    const mps_real r = sqrt(r2);
    *sum += mps_weight_slope(kernelType, r, re) * (du * dx + dv * dy + dw * dz) / r;
}

/* The pair term of the divergence, a neighbour within the gradient radius re:
 * r2 = r_ij^2, (dx, dy, dz) = r_j - r_i, (du, dv, dw) = u_j - u_i. */
MPS_INLINE void mps_divergence_add(mps_acc* sum, int kernelType, mps_real re, mps_real r2, mps_real dx,
                                   mps_real dy, mps_real dz, mps_real du, mps_real dv, mps_real dw) {
    if (r2 <= 0) return;
    *sum += (du * dx + dv * dy + dw * dz) / r2 * mps_weight(kernelType, sqrt(r2), re);
}

/* <div u> = D/n0 sum, `scale` = D/n0 at the gradient radius (mps_gradient_scale). */
MPS_INLINE mps_acc mps_velocity_divergence(mps_real scale, mps_acc sum) { return scale * sum; }

/* The finish: the source of one particle from its n*, its <div u> where
 * mps_source_needs_divergence says so and its Dn/Dt where
 * mps_source_needs_rate does (0 elsewhere). */
MPS_INLINE mps_real mps_pressure_source(int scheme, int type, mps_real nStar, mps_real n0,
                                        mps_real densityFactor, mps_real divergenceFactor, mps_real gamma,
                                        mps_acc divergence, mps_real rateFactor, mps_real rateNorm,
                                        mps_acc rate) {
    const mps_real error = (nStar - n0) / n0, compression = densityFactor * error;
    if (mps_source_needs_rate(scheme, type)) {
        const mps_real e = (mps_real)(rate / rateNorm);
        if (scheme == MPS_SOURCE_HIGHER_ORDER) return rateFactor * e;
        return rateFactor * (e + fabs(error) * e + fabs(e) * error);
    }
    if (!mps_source_needs_divergence(scheme, type)) return compression;
    return (mps_real)(divergenceFactor * divergence) + gamma * compression;
}

#endif
