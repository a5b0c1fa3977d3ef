/* Collision (Koshizuka's model, in the form of MPS-Basic, Duan et al.): a
 * fluid particle i closer than the collision distance to a particle j and
 * approaching it loses the part (1 + e) m_j / (m_i + m_j) of its normal
 * relative velocity, e the coefficient; all particles have one mass (walls
 * the fluid's density). Every particle sees the velocities before the
 * collisions (a Jacobi update), so momentum between fluid particles is
 * conserved exactly; the position moves by dt times the velocity change
 * (Kinematics.h). */
#ifndef MPS_FORMULAS_COLLISION_H
#define MPS_FORMULAS_COLLISION_H

#ifndef __OPENCL_VERSION__
#include "formulas/Real.h"
#endif

/* (1 + e) m_j / (m_i + m_j), equal masses */
MPS_INLINE mps_real mps_collision_mass_share(mps_real coefficient) {
    return (1 + coefficient) * (mps_real)0.5;
}

/* The pair term of a neighbour within the collision distance, r2 = r_ij^2,
 * (ex, ey, ez) = r_j - r_i, (du, dv, dw) = u_i - u_j: where i approaches j,
 * change -= share (du . e / r) e / r. Coincident particles have no direction
 * to push along. */
MPS_INLINE void mps_collision_add(mps_real change[3], mps_real massShare, mps_real r2, mps_real ex,
                                  mps_real ey, mps_real ez, mps_real du, mps_real dv, mps_real dw) {
    if (r2 <= 0) return;
    const mps_real r = sqrt(r2);
    const mps_real approach = (du * ex + dv * ey + dw * ez) / r;
    if (approach <= 0) return;
    change[0] -= massShare * approach * ex / r;
    change[1] -= massShare * approach * ey / r;
    change[2] -= massShare * approach * ez / r;
}

#endif
