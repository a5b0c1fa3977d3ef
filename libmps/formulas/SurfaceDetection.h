/* Number density n*_i = sum_j W(r_ij) (Koshizuka & Oka 1996, Eq. 6) over
 * every neighbour within the number-density radius, and the free-surface
 * flag of fluid and wall particles, where the pressure is set to zero,
 * chosen by surfaceDetection in system/mpsSchemes
 * (case/choices/SurfaceDetectionChoices.hpp; on the device the build define
 * SURFACE_DETECTION holds its id):
 *  - numberDensity (Koshizuka & Oka 1996): n* < beta n0;
 *  - asymmetry (Zhang & Wan 2011, Eq. 11-12): n* < 0.8 n0, or n* < beta n0
 *    and |F| > alpha |F|0, where F = D/n0 sum_j (r_i - r_j)/r_ij W(r_ij) and
 *    |F|0 is F of a particle on a flat surface of the initial lattice. The
 *    asymmetry test keeps particles inside the fluid whose number density
 *    dips below beta n0 without a gap on one side.
 * Dummy particles are never on the surface: they are not in the pressure
 * equation. */
#ifndef MPS_FORMULAS_SURFACE_DETECTION_H
#define MPS_FORMULAS_SURFACE_DETECTION_H

#ifndef __OPENCL_VERSION__
#include "formulas/ParticleTypes.h"
#include "formulas/Weight.h"
#endif

#define MPS_SURFACE_NUMBER_DENSITY 0
#define MPS_SURFACE_ASYMMETRY 1

/* Below this fraction of n0 a particle is on the surface whatever its F (an isolated particle has F = 0). */
#define MPS_SPARSE_NUMBER_DENSITY 0.8

/* n* and the unnormalised F of one particle. */
typedef struct {
    mps_acc n;
    mps_acc F[3];
} mps_density_sum;

/* The pair term of a neighbour within the number-density radius re,
 * r2 = r_ij^2, (dx, dy, dz) = r_i - r_j. */
MPS_INLINE void mps_density_add(mps_density_sum* sum, int kernelType, mps_real re, mps_real r2, mps_real dx,
                                mps_real dy, mps_real dz) {
    const mps_real r = sqrt(r2), w = mps_weight(kernelType, r, re);
    sum->n += w;
    if (r > 0) {
        const mps_real wr = w / r; /* one division for the three components */
        sum->F[0] += dx * wr;
        sum->F[1] += dy * wr;
        sum->F[2] += dz * wr;
    }
}

/* |F| = D/n0 |sum_j (r_i - r_j)/r_ij W(r_ij)| of the sums, n0 at the number-density radius */
MPS_INLINE mps_acc mps_asymmetry(int dimensions, mps_real n0, mps_density_sum sum) {
    return dimensions / n0 * sqrt(sum.F[0] * sum.F[0] + sum.F[1] * sum.F[1] + sum.F[2] * sum.F[2]);
}

/* alpha |F|0, the asymmetry above which a thin particle is on the surface */
MPS_INLINE mps_real mps_asymmetry_threshold(mps_real alpha, mps_real F0) { return alpha * F0; }

/* The finish: whether a particle of `type` with the sums `sum` is on the
 * surface, by the scheme with id `scheme`. */
MPS_INLINE bool mps_on_surface(int scheme, int type, mps_density_sum sum, int dimensions, mps_real n0,
                               mps_real beta, mps_real asymmetryThreshold) {
    if (!mps_has_pressure(type)) return false;
    bool onSurface = sum.n < beta * n0;
    if (scheme == MPS_SURFACE_ASYMMETRY && onSurface && sum.n >= (mps_real)MPS_SPARSE_NUMBER_DENSITY * n0)
        onSurface = mps_asymmetry(dimensions, n0, sum) > asymmetryThreshold;
    return onSurface;
}

#endif
