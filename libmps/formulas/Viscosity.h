/* Viscosity: nu <lap u>_i by the Laplacian model (Laplacian.h) over every
 * neighbour within the Laplacian radius (walls and dummies carry the wall
 * velocity: no slip), for fluid particles in the explicit step. */
#ifndef MPS_FORMULAS_VISCOSITY_H
#define MPS_FORMULAS_VISCOSITY_H

#ifndef __OPENCL_VERSION__
#include "formulas/Weight.h"
#endif

/* nu 2D / (n0 lambda): nu times the Laplacian coefficient, multiplied in this
 * order (as the reference always has) */
MPS_INLINE mps_real mps_viscosity_coefficient(mps_real nu, int dimensions, mps_real n0, mps_real lambda) {
    return nu * 2 * dimensions / (n0 * lambda);
}

/* The pair term of a neighbour within the Laplacian radius re, r2 = r_ij^2:
 * lap += (u_j - u_i) W(r_ij), (du, dv, dw) = u_j - u_i. */
MPS_INLINE void mps_viscosity_add(mps_acc lap[3], int kernelType, mps_real re, mps_real r2, mps_real du,
                                  mps_real dv, mps_real dw) {
    const mps_real w = mps_weight(kernelType, sqrt(r2), re);
    lap[0] += du * w;
    lap[1] += dv * w;
    lap[2] += dw * w;
}

/* The finish, one component: the acceleration nu <lap u>. */
MPS_INLINE mps_real mps_viscous_acceleration(mps_real coefficient, mps_acc lap) {
    return (mps_real)(coefficient * lap);
}

#endif
