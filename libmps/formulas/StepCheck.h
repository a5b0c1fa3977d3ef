/* The test applied to every particle after a step: finite values and inside
 * the simulation domain (z is not checked in 2D). A particle that is not
 * finite, or a wall or dummy particle outside the domain, means the step
 * diverged; a finite fluid particle outside it is lost (a splash over an
 * open top, a jet through a gap), which the run takes out and counts. */
#ifndef MPS_FORMULAS_STEP_CHECK_H
#define MPS_FORMULAS_STEP_CHECK_H

#ifndef __OPENCL_VERSION__
#include "formulas/ParticleTypes.h"
#include "formulas/Real.h"
#endif

/* The speed |u|, whose largest over the fluid sets the Courant number. */
MPS_INLINE mps_real mps_speed(mps_real u, mps_real v, mps_real w) { return sqrt(u * u + v * v + w * w); }

MPS_INLINE bool mps_particle_is_finite(mps_real x, mps_real y, mps_real z, mps_real u, mps_real v,
                                       mps_real w) {
    return isfinite(x) && isfinite(y) && isfinite(z) && isfinite(u) && isfinite(v) && isfinite(w);
}

MPS_INLINE bool mps_particle_is_inside(int dimensions, mps_real x, mps_real y, mps_real z, mps_real minX,
                                       mps_real minY, mps_real minZ, mps_real maxX, mps_real maxY,
                                       mps_real maxZ) {
    const bool inPlane = x >= minX && x <= maxX && y >= minY && y <= maxY;
    return inPlane && (dimensions == 2 || (z >= minZ && z <= maxZ));
}

#define MPS_PARTICLE_GOOD 0
#define MPS_PARTICLE_LOST 1 /* finite fluid outside the domain */
#define MPS_PARTICLE_BAD 2  /* the step diverged */

MPS_INLINE int mps_particle_verdict(int dimensions, int type, mps_real x, mps_real y, mps_real z, mps_real u,
                                    mps_real v, mps_real w, mps_real minX, mps_real minY, mps_real minZ,
                                    mps_real maxX, mps_real maxY, mps_real maxZ) {
    if (!mps_particle_is_finite(x, y, z, u, v, w)) return MPS_PARTICLE_BAD;
    if (mps_particle_is_inside(dimensions, x, y, z, minX, minY, minZ, maxX, maxY, maxZ)) return MPS_PARTICLE_GOOD;
    return type == MPS_FLUID ? MPS_PARTICLE_LOST : MPS_PARTICLE_BAD;
}

#endif
