/* The Laplacian model (Koshizuka & Oka 1996, Eq. 7), of the velocity in the
 * viscosity and of the pressure in the pressure equation:
 *   <lap phi>_i = 2D / (n0 lambda) sum_j (phi_j - phi_i) W(r_ij)
 * over the neighbours within the Laplacian radius, n0 and lambda of the
 * initial lattice at that radius (LatticeReference.hpp). */
#ifndef MPS_FORMULAS_LAPLACIAN_H
#define MPS_FORMULAS_LAPLACIAN_H

#ifndef __OPENCL_VERSION__
#include "formulas/Real.h"
#endif

/* 2D / (n0 lambda) */
MPS_INLINE mps_real mps_laplacian_coefficient(int dimensions, mps_real n0, mps_real lambda) {
    return (mps_real)2 * dimensions / (n0 * lambda);
}

#endif
