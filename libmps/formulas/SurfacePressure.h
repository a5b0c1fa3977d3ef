/* The pressure a surface particle's row sets (its Dirichlet value,
 * PressureEquation.h), chosen by surfacePressure in system/mpsSchemes
 * (case/choices/SurfacePressureChoices.hpp; on the device the build define
 * SURFACE_PRESSURE holds its id):
 *  - zero (Koshizuka & Oka 1996, the seed): p = 0 at the surface particle's
 *    centre. On a lattice the water's top lies l0/2 beyond the outer
 *    particles' centres, so every pressure below is short by rho |g| l0/2
 *    (24.5 Pa at l0 = 5 mm: -1.3 % at the still tank's bottom probe);
 *  - extrapolated: p = 0 at `distance` l0 beyond the particle's centre along
 *    its outward normal n = F/|F| (F of SurfaceDetection.h, over the same
 *    neighbours as the gradient), which is where the water's top is; the
 *    particle takes the value a linear field with the last step's pressure
 *    gradient has there: p_i = -d n . grad p^n (d = distance l0). The
 *    gradient is corrected (Khayyer & Gotoh 2011, PressureGradient.h), so it
 *    is exact for a linear field on the one-sided neighbourhood of a surface
 *    particle, whatever the case's gradient scheme. The value is kept in
 *    [0, the highest neighbour pressure], so it adds no extremum, and is 0
 *    where the corrective matrix is singular (a splash particle with
 *    neighbours on a line or none) and on wall particles (a dry wall's
 *    p = 0 says that no water reaches it).
 * Measured on still water (tests/benchmarks/RESULTS.md, issue 11's surface
 * pressure): with all three radii at 3.5 l0 (hydrostaticTank2D) the probes
 * read -0.14 to -0.51 % over 5-10 s instead of -1.1 to -2.4 %; with the
 * seed's 2.1 l0 for the gradient (whose probes read +1.3 to +1.5 % with
 * p = 0 at the centres: the field under the surface is steeper than rho g,
 * 1.11 rho g over the top 2 cm) the surface particles' own gradient is
 * steeper still, the values come out 37 Pa instead of 24.5 and the probes
 * +3.2 to +5.1 %.
 * The previous step's pressure is taken because this step's is the unknown:
 * a uniform error in the surface values raises the whole field by as much
 * and leaves its gradient, and so the next values, unchanged, so the lag
 * settles in a step or two (a still tank: from p = 0 at the start, within
 * the first steps). */
#ifndef MPS_FORMULAS_SURFACE_PRESSURE_H
#define MPS_FORMULAS_SURFACE_PRESSURE_H

#ifndef __OPENCL_VERSION__
#include "formulas/ParticleTypes.h"
#include "formulas/PressureGradient.h"
#include "formulas/SurfaceDetection.h"
#endif

#define MPS_SURFACE_PRESSURE_ZERO 0
#define MPS_SURFACE_PRESSURE_EXTRAPOLATED 1

/* The sums of one surface particle i over its neighbours within the
 * gradient radius that the gradient takes (mps_gradient_takes). */
typedef struct {
    mps_acc gradient[3];       /* sum (p_j - p_i) r_ij / r_ij^2 W */
    mps_acc m[6];              /* the corrective matrix, PressureGradient.h */
    mps_density_sum asymmetry; /* its F, sum (r_i - r_j) / r_ij W, is outward (SurfaceDetection.h) */
    mps_real highest;          /* the highest p_j */
} mps_surface_sum;

MPS_INLINE mps_surface_sum mps_surface_sum_zero(void) {
    mps_surface_sum s;
    for (int a = 0; a < 3; ++a) s.gradient[a] = s.asymmetry.F[a] = 0;
    for (int a = 0; a < 6; ++a) s.m[a] = 0;
    s.asymmetry.n = 0;
    s.highest = 0;
    return s;
}

/* The pair term: r2 = r_ij^2, (dx, dy, dz) = r_j - r_i, pi and pj the last step's pressures. */
MPS_INLINE void mps_surface_pressure_add(mps_surface_sum* s, int kernelType, mps_real re, mps_real r2,
                                         mps_real dx, mps_real dy, mps_real dz, mps_real pi, mps_real pj) {
    if (r2 <= 0) return;
    mps_gradient_add(s->gradient, kernelType, re, r2, dx, dy, dz, pj, pi);
    mps_correction_add(s->m, kernelType, re, r2, dx, dy, dz);
    mps_density_add(&s->asymmetry, kernelType, re, r2, -dx, -dy, -dz);
    if (pj > s->highest) s->highest = pj;
}

/* The finish: the value of a surface particle of `type`, d = distance l0 in metres. */
MPS_INLINE mps_real mps_surface_pressure(int type, int dimensions, mps_real d, mps_surface_sum s) {
    if (type != MPS_FLUID) return 0;
    const mps_acc* F = s.asymmetry.F;
    const mps_acc F2 = F[0] * F[0] + F[1] * F[1] + F[2] * F[2];
    mps_real g[3];
    if (!(F2 > 0) || !mps_solve_correction(dimensions, s.m, s.gradient, g)) return 0;
    const mps_real normalDerivative = (mps_real)((g[0] * F[0] + g[1] * F[1] + g[2] * F[2]) / sqrt(F2));
    const mps_real p = -d * normalDerivative;
    return p < 0 ? 0 : (p > s.highest ? s.highest : p);
}

#endif
