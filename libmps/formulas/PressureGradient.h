/* Pressure-gradient correction of the fluid: u = u* - dt/rho <grad p>,
 * r = r* + dt (u - u*) (Kinematics.h), by the gradient model (Koshizuka &
 * Oka 1996, Eq. 5) over fluid and wall neighbours within the gradient radius
 * (dummies carry no pressure), chosen by pressureGradient in
 * system/mpsSchemes (case/choices/PressureGradientChoices.hpp; on the device
 * the build define PRESSURE_GRADIENT holds its id):
 *  - minimum (Koshizuka & Oka 1996): D/n0 sum_j (p_j - p_min,i) r_ij/|r_ij|^2 W,
 *    p_min,i the lowest pressure of i and those neighbours: repulsive only;
 *  - symmetric: D/n0 sum_j (p_j + p_i) r_ij/|r_ij|^2 W, which conserves
 *    momentum between fluid particles. */
#ifndef MPS_FORMULAS_PRESSURE_GRADIENT_H
#define MPS_FORMULAS_PRESSURE_GRADIENT_H

#ifndef __OPENCL_VERSION__
#include "formulas/Weight.h"
#endif

#define MPS_GRADIENT_MINIMUM 0
#define MPS_GRADIENT_SYMMETRIC 1

/* D / n0 of the gradient model, n0 at the gradient radius */
MPS_INLINE mps_real mps_gradient_scale(int dimensions, mps_real n0) { return dimensions / n0; }

/* Whether the gradient with id `scheme` takes p_min over the neighbours. */
MPS_INLINE bool mps_gradient_uses_minimum(int scheme) { return scheme == MPS_GRADIENT_MINIMUM; }

/* The pressure the neighbours' pressures are taken against: -p_i
 * (symmetric), or p_i to be lowered to p_min,i by mps_lower_reference for
 * every fluid or wall neighbour within the gradient radius (minimum). */
MPS_INLINE mps_real mps_gradient_reference(int scheme, mps_real pi) {
    return mps_gradient_uses_minimum(scheme) ? pi : -pi;
}

MPS_INLINE void mps_lower_reference(mps_real* reference, mps_real pj) {
    if (pj < *reference) *reference = pj;
}

/* The pair term of a fluid or wall neighbour within the gradient radius re:
 * r2 = r_ij^2, (dx, dy, dz) = r_j - r_i. */
MPS_INLINE void mps_gradient_add(mps_acc sum[3], int kernelType, mps_real re, mps_real r2, mps_real dx,
                                 mps_real dy, mps_real dz, mps_real pj, mps_real reference) {
    if (r2 <= 0) return;
    const mps_real f = (pj - reference) / r2 * mps_weight(kernelType, sqrt(r2), re);
    sum[0] += f * dx;
    sum[1] += f * dy;
    sum[2] += f * dz;
}

/* The finish, one component: <grad p> = D/n0 sum, `scale` = mps_gradient_scale. */
MPS_INLINE mps_real mps_pressure_gradient(mps_real scale, mps_acc sum) { return (mps_real)(scale * sum); }

/* The velocity change of the correction, one component: -dt/rho <grad p>. */
MPS_INLINE mps_real mps_velocity_correction(mps_real dt, mps_real rho, mps_real gradient) {
    return -dt / rho * gradient;
}

#endif
