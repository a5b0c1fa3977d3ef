/* The pressure Poisson equation as a sparse system A p = b, one row per
 * particle so its shape never changes:
 *  - a fluid or wall particle off the surface: the pressure Laplacian
 *    (Laplacian.h: weights w, coefficient c) at the Laplacian radius,
 *    negated so A is symmetric positive definite:
 *      A_ii = c sum_j w_ij,  A_ij = -c w_ij,  b_i = -source_i,
 *    over neighbours j that are fluid or wall; a surface neighbour's p is
 *    known, p_s,j (SurfacePressure.h; 0 unless surfacePressure extrapolates),
 *    so it adds to the diagonal and c w_ij p_s,j to b_i, which keeps A
 *    symmetric;
 *  - a surface particle (Dirichlet): A_ii = 1, b_i = p_s,i;
 *  - a dummy particle (not in the equation): A_ii = 1, b_i = 0.
 * A group of rows not connected to any surface particle would leave A
 * singular (pressure defined up to a constant); as MPS-Basic does, their
 * diagonal is doubled. */
#ifndef MPS_FORMULAS_PRESSURE_EQUATION_H
#define MPS_FORMULAS_PRESSURE_EQUATION_H

#ifndef __OPENCL_VERSION__
#include "formulas/ParticleTypes.h"
#include "formulas/Laplacian.h"
#endif

/* The factor on the diagonal of a row cut off from every surface particle. */
#define MPS_UNCONNECTED_DIAGONAL_FACTOR 2

/* Whether a particle's row is the Laplacian (else a Dirichlet row: p = p_s on the surface, 0 on a dummy). */
MPS_INLINE bool mps_in_equation(int type, int surface) { return mps_has_pressure(type) && !surface; }

/* c w(r_ij) of a fluid or wall neighbour within the Laplacian radius re, by
 * the pressure Laplacian with id `scheme` (Laplacian.h), r2 = r_ij^2, c its
 * coefficient: added to the diagonal, and negated off it where j is not on
 * the surface. */
MPS_INLINE mps_real mps_laplacian_entry(int scheme, int kernelType, int dimensions, mps_real re,
                                        mps_real coefficient, mps_real r2) {
    return coefficient * mps_laplacian_weight(scheme, kernelType, dimensions, sqrt(r2), re);
}

/* The finish of a row in the equation: one with no fluid or wall neighbour
 * at all has nothing to balance, so p = 0 there. */
MPS_INLINE void mps_close_row(mps_acc* diagonal, mps_real* rhs) {
    if (*diagonal <= 0) {
        *diagonal = 1;
        *rhs = 0;
    }
}

/* A row touches a surface particle where its diagonal exceeds the sum of its off-diagonals (-sum A_ij). */
MPS_INLINE bool mps_row_touches_surface(mps_acc diagonal, mps_acc offDiagonalSum) {
    return diagonal - offDiagonalSum > 1e-9 * diagonal;
}

#endif
