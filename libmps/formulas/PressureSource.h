/* Right-hand side of the pressure Poisson equation <lap p>_i = source_i at
 * the predicted state (positions r*, velocities u*), chosen by
 * pressureSource in system/mpsSchemes
 * (case/choices/PressureSourceChoices.hpp; on the device the build define
 * PRESSURE_SOURCE holds its id):
 *  - density (Koshizuka & Oka 1996, Eq. 9): -rho/dt^2 (n* - n0)/n0;
 *  - mixed (Tanaka & Masunaga 2010 as written by Lee et al. 2011, Eq. 10):
 *    (1 - gamma) rho/dt <div u*> - gamma rho/dt^2 (n* - n0)/n0, the
 *    divergence by the gradient model (Eq. 5) over every neighbour within the
 *    gradient radius: <div u>_i = D/n0 sum_j (u_j - u_i).(r_j - r_i) / r_ij^2 W.
 * Dummy particles, which are not in the equation, get the density term. */
#ifndef MPS_FORMULAS_PRESSURE_SOURCE_H
#define MPS_FORMULAS_PRESSURE_SOURCE_H

#ifndef __OPENCL_VERSION__
#include "formulas/ParticleTypes.h"
#include "formulas/Weight.h"
#endif

#define MPS_SOURCE_DENSITY 0
#define MPS_SOURCE_MIXED 1

/* -rho / dt^2 */
MPS_INLINE mps_real mps_density_source_factor(mps_real rho, mps_real dt) { return -rho / (dt * dt); }

/* (1 - gamma) rho / dt */
MPS_INLINE mps_real mps_divergence_source_factor(mps_real gamma, mps_real rho, mps_real dt) {
    return (1 - gamma) * rho / dt;
}

/* Whether the source of a particle of `type` by the source with id `scheme` needs the velocity divergence. */
MPS_INLINE bool mps_source_needs_divergence(int scheme, int type) {
    return scheme == MPS_SOURCE_MIXED && mps_has_pressure(type);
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

/* The finish: the source of one particle from its n*, and its <div u> where
 * mps_source_needs_divergence says so (0 elsewhere). */
MPS_INLINE mps_real mps_pressure_source(int scheme, int type, mps_real nStar, mps_real n0,
                                        mps_real densityFactor, mps_real divergenceFactor, mps_real gamma,
                                        mps_acc divergence) {
    const mps_real compression = densityFactor * (nStar - n0) / n0;
    if (!mps_source_needs_divergence(scheme, type)) return compression;
    return (mps_real)(divergenceFactor * divergence) + gamma * compression;
}

#endif
