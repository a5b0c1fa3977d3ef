/* Pressure-gradient correction of the fluid: u = u* - dt/rho <grad p>,
 * r = r* + dt (u - u*) (Kinematics.h), by the gradient model (Koshizuka &
 * Oka 1996, Eq. 5) over fluid and wall neighbours within the gradient radius
 * (dummies carry no pressure) but not over wall particles on the surface
 * (mps_gradient_takes), chosen by pressureGradient in
 * system/mpsSchemes (case/choices/PressureGradientChoices.hpp; on the device
 * the build define PRESSURE_GRADIENT holds its id):
 *  - minimum (Koshizuka & Oka 1996): D/n0 sum_j (p_j - p_min,i) r_ij/|r_ij|^2 W,
 *    p_min,i the lowest pressure of i and those neighbours: repulsive only;
 *  - symmetric: D/n0 sum_j (p_j + p_i) r_ij/|r_ij|^2 W, which conserves
 *    momentum between fluid particles;
 *  - corrected (Khayyer & Gotoh 2011): C_i sum_j (p_j - p_i) r_ij/|r_ij|^2 W
 *    with the corrective matrix C_i = (sum_j W r_ij (x) r_ij / |r_ij|^2)^-1
 *    over the same neighbours, so the gradient of a linear field is exact
 *    whatever the particles' arrangement; on the interior of a lattice C_i is
 *    D/n0 times the identity and this is the model of Eq. 5. Where the
 *    neighbours do not span every direction (a particle with neighbours on a
 *    line) C_i does not exist and the uncorrected D/n0 is taken. */
#ifndef MPS_FORMULAS_PRESSURE_GRADIENT_H
#define MPS_FORMULAS_PRESSURE_GRADIENT_H

#ifndef __OPENCL_VERSION__
#include "formulas/ParticleTypes.h"
#include "formulas/Weight.h"
#endif

#define MPS_GRADIENT_MINIMUM 0
#define MPS_GRADIENT_SYMMETRIC 1
#define MPS_GRADIENT_CORRECTED 2

/* Below this det of the matrix, relative to (its trace / D)^D, the matrix is
 * taken as singular: its eigenvalues differ by more than ~400 times. */
#define MPS_CORRECTION_SINGULAR 1e-2

/* Whether a neighbour of `type` with surface flag `surface` is in the
 * gradient: fluid and wall particles, but not a wall particle on the surface.
 * Such a wall is dry, above the water or away from it; its p = 0 says that
 * no fluid reaches it, not what the fluid's pressure would be there (below
 * zero above the water line, for still water). Taken in, it is a sample of
 * p = 0 where the water's own field has none: a corrected gradient at the
 * contact line then points up towards the wall and pushes the surface
 * particles there away from it, which starts the still tank's spurious
 * motion in its corners (RESULTS.md). */
MPS_INLINE bool mps_gradient_takes(int type, int surface) {
    return mps_has_pressure(type) && !(type == MPS_WALL && surface);
}

/* D / n0 of the gradient model, n0 at the gradient radius */
MPS_INLINE mps_real mps_gradient_scale(int dimensions, mps_real n0) { return dimensions / n0; }

/* Whether the gradient with id `scheme` takes p_min over the neighbours. */
MPS_INLINE bool mps_gradient_uses_minimum(int scheme) { return scheme == MPS_GRADIENT_MINIMUM; }

/* Whether the gradient with id `scheme` sums the corrective matrix. */
MPS_INLINE bool mps_gradient_is_corrected(int scheme) { return scheme == MPS_GRADIENT_CORRECTED; }

/* The pressure the neighbours' pressures are taken against: -p_i
 * (symmetric), p_i (corrected), or p_i to be lowered to p_min,i by
 * mps_lower_reference for every fluid or wall neighbour within the gradient
 * radius (minimum), in the same walk as the sums (mps_gradient_sums). */
MPS_INLINE mps_real mps_gradient_reference(int scheme, mps_real pi) {
    return scheme == MPS_GRADIENT_SYMMETRIC ? -pi : pi;
}

MPS_INLINE void mps_lower_reference(mps_real* reference, mps_real pj) {
    if (pj < *reference) *reference = pj;
}

/* The pair term of a fluid or wall neighbour within the gradient radius re,
 * against a reference known before the walk (SurfacePressure.h): r2 = r_ij^2,
 * (dx, dy, dz) = r_j - r_i. */
MPS_INLINE void mps_gradient_add(mps_acc sum[3], int kernelType, mps_real re, mps_real r2, mps_real dx,
                                 mps_real dy, mps_real dz, mps_real pj, mps_real reference) {
    if (r2 <= 0) return;
    const mps_real f = (pj - reference) / r2 * mps_weight(kernelType, sqrt(r2), re);
    sum[0] += f * dx;
    sum[1] += f * dy;
    sum[2] += f * dz;
}

/* The correction's sums over the same neighbours, of p_j f_ij and of f_ij
 * with f_ij = r_ij / r_ij^2 W: sum_j (p_j - p_ref) f_ij is their difference
 * p - p_ref one (mps_gradient_difference), taken after the walk, when the
 * minimum's p_min is known, so one walk over the neighbours serves every
 * scheme. The products and sums are in mps_acc, so that the difference keeps
 * the digits of the pairwise form where REAL is single. */
typedef struct {
    mps_acc p[3], one[3];
} mps_gradient_sums;

MPS_INLINE void mps_gradient_sums_add(mps_gradient_sums* s, int kernelType, mps_real re, mps_real r2,
                                      mps_real dx, mps_real dy, mps_real dz, mps_real pj) {
    if (r2 <= 0) return;
    const mps_acc f = (mps_acc)(mps_weight(kernelType, sqrt(r2), re) / r2), pf = (mps_acc)pj * f;
    s->p[0] += pf * dx;
    s->p[1] += pf * dy;
    s->p[2] += pf * dz;
    s->one[0] += f * dx;
    s->one[1] += f * dy;
    s->one[2] += f * dz;
}

/* sum_j (p_j - reference) f_ij from the sums. */
MPS_INLINE void mps_gradient_difference(const mps_gradient_sums* s, mps_real reference, mps_acc sum[3]) {
    for (int a = 0; a < 3; ++a) sum[a] = s->p[a] - (mps_acc)reference * s->one[a];
}

/* The corrective matrix's pair term, the same neighbours as mps_gradient_add:
 * m += W r_ij (x) r_ij / r_ij^2, upper triangle xx xy xz yy yz zz. */
MPS_INLINE void mps_correction_add(mps_acc m[6], int kernelType, mps_real re, mps_real r2, mps_real dx,
                                   mps_real dy, mps_real dz) {
    if (r2 <= 0) return;
    const mps_real f = mps_weight(kernelType, sqrt(r2), re) / r2;
    m[0] += f * dx * dx;
    m[1] += f * dx * dy;
    m[2] += f * dx * dz;
    m[3] += f * dy * dy;
    m[4] += f * dy * dz;
    m[5] += f * dz * dz;
}

/* g = m^-1 sum of the D x D matrix m (2D: x and y); false, g untouched, where m is singular. */
MPS_INLINE bool mps_solve_correction(int dimensions, const mps_acc m[6], const mps_acc sum[3], mps_real g[3]) {
    const mps_acc trace = dimensions == 3 ? m[0] + m[3] + m[5] : m[0] + m[3];
    if (!(trace > 0)) return false;
    if (dimensions == 2) {
        const mps_acc det = m[0] * m[3] - m[1] * m[1], scale = trace / 2;
        if (det < (mps_acc)MPS_CORRECTION_SINGULAR * scale * scale) return false;
        g[0] = (mps_real)((m[3] * sum[0] - m[1] * sum[1]) / det);
        g[1] = (mps_real)((m[0] * sum[1] - m[1] * sum[0]) / det);
        g[2] = 0;
        return true;
    }
    /* The cofactors of the symmetric matrix (xx xy xz / xy yy yz / xz yz zz). */
    const mps_acc c00 = m[3] * m[5] - m[4] * m[4], c01 = m[2] * m[4] - m[1] * m[5],
                  c02 = m[1] * m[4] - m[2] * m[3], c11 = m[0] * m[5] - m[2] * m[2],
                  c12 = m[1] * m[2] - m[0] * m[4], c22 = m[0] * m[3] - m[1] * m[1];
    const mps_acc det = m[0] * c00 + m[1] * c01 + m[2] * c02, scale = trace / 3;
    if (det < (mps_acc)MPS_CORRECTION_SINGULAR * scale * scale * scale) return false;
    g[0] = (mps_real)((c00 * sum[0] + c01 * sum[1] + c02 * sum[2]) / det);
    g[1] = (mps_real)((c01 * sum[0] + c11 * sum[1] + c12 * sum[2]) / det);
    g[2] = (mps_real)((c02 * sum[0] + c12 * sum[1] + c22 * sum[2]) / det);
    return true;
}

/* The finish: <grad p> = D/n0 sum (`scale` = mps_gradient_scale), or
 * m^-1 sum where the scheme is corrected and m is not singular. */
MPS_INLINE void mps_pressure_gradient(int scheme, int dimensions, mps_real scale, const mps_acc sum[3],
                                      const mps_acc m[6], mps_real gradient[3]) {
    if (mps_gradient_is_corrected(scheme) && mps_solve_correction(dimensions, m, sum, gradient)) return;
    for (int a = 0; a < 3; ++a) gradient[a] = (mps_real)(scale * sum[a]);
}

/* The velocity change of the correction, one component: -dt/rho <grad p>. */
MPS_INLINE mps_real mps_velocity_correction(mps_real dt, mps_real rho, mps_real gradient) {
    return -dt / rho * gradient;
}

#endif
