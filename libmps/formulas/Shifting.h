/* Particle shifting, the regularisation of the particles' arrangement,
 * chosen by `shifting` in system/mpsSchemes (case/choices/ShiftingChoices.hpp;
 * on the device the build define SHIFTING holds its id, HAS_SHIFTING that
 * there is one):
 *  - fickian (Lind et al. 2012, in the MPS form of the gradient model, with
 *    the free-surface treatment of Khayyer et al. 2017): each fluid particle
 *    moves down the gradient of the particle concentration,
 *      dr_i = -A l0^2 <grad C>_i,  <grad C>_i = D/n0 sum_j r_ij / |r_ij|^2 W(r_ij)
 *    over every neighbour within the number-density radius (r_ij = r_j - r_i),
 *    from crowded to sparse, zero on a regular lattice. A particle with
 *    n_i < beta n0 is at the free surface, where <grad C> points into the
 *    fluid: only the part of dr_i along the surface is kept, so the surface
 *    does not spread, the surface's normal that of the neighbour-asymmetry
 *    vector sum_j (r_i - r_j)/r_ij W (SurfaceDetection.h; by its other
 *    weight it is not parallel to <grad C> where the surface is uneven).
 *    |dr_i| is capped at maxShift l0. The velocity is moved
 *    with the particle to first order, u_i += (dr_i . grad) u_i, the
 *    velocity gradient by the gradient model over the same neighbours.
 * A is per step: the arrangement relaxes by about A of its disorder a step. */
#ifndef MPS_FORMULAS_SHIFTING_H
#define MPS_FORMULAS_SHIFTING_H

#ifndef __OPENCL_VERSION__
#include "formulas/Weight.h"
#endif

#define MPS_SHIFTING_NONE 0
#define MPS_SHIFTING_FICKIAN 1

/* The sums of one particle: n_i, sum_j r_ij/r^2 W, the normal's sum_j r_ij/r W
 * (inwards), and sum_j (u_j - u_i) (x) r_ij/r^2 W (row: velocity component). */
typedef struct {
    mps_acc n;
    mps_acc C[3];
    mps_acc normal[3];
    mps_acc U[3][3];
} mps_shift_sum;

/* The pair term of a neighbour within the number-density radius re:
 * r2 = r_ij^2, (dx, dy, dz) = r_j - r_i, (du, dv, dw) = u_j - u_i. */
MPS_INLINE void mps_shift_add(mps_shift_sum* sum, int kernelType, mps_real re, mps_real r2, mps_real dx,
                              mps_real dy, mps_real dz, mps_real du, mps_real dv, mps_real dw) {
    if (r2 <= 0) return;
    const mps_real r = sqrt(r2), w = mps_weight(kernelType, r, re), f = w / r2;
    const mps_real d[3] = {dx, dy, dz}, v[3] = {du, dv, dw};
    sum->n += w;
    for (int a = 0; a < 3; ++a) {
        sum->C[a] += f * d[a];
        sum->normal[a] += w / r * d[a];
        for (int b = 0; b < 3; ++b) sum->U[a][b] += f * v[a] * d[b];
    }
}

/* The finish: the shift dr of a fluid particle from its sums (n0 and the
 * scale D/n0 at the number-density radius, `strength` = A l0^2, `largest` =
 * maxShift l0), and the velocity change du that moves with it. */
MPS_INLINE void mps_shift(const mps_shift_sum* sum, mps_real n0, mps_real scale, mps_real beta,
                          mps_real strength, mps_real largest, mps_real dr[3], mps_real du[3]) {
    mps_real gradC[3];
    for (int a = 0; a < 3; ++a) gradC[a] = (mps_real)(scale * sum->C[a]);
    for (int a = 0; a < 3; ++a) dr[a] = -strength * gradC[a];
    const mps_acc m2 = sum->normal[0] * sum->normal[0] + sum->normal[1] * sum->normal[1] +
                       sum->normal[2] * sum->normal[2];
    if (sum->n < beta * n0 && m2 > 0) {
        /* at the surface: without the part along the normal */
        const mps_real along =
            (mps_real)((dr[0] * sum->normal[0] + dr[1] * sum->normal[1] + dr[2] * sum->normal[2]) / m2);
        for (int a = 0; a < 3; ++a) dr[a] -= along * (mps_real)sum->normal[a];
    }
    const mps_real length = sqrt(dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2]);
    if (length > largest)
        for (int a = 0; a < 3; ++a) dr[a] *= largest / length;
    for (int a = 0; a < 3; ++a)
        du[a] = (mps_real)(scale * (sum->U[a][0] * dr[0] + sum->U[a][1] * dr[1] + sum->U[a][2] * dr[2]));
}

#endif
