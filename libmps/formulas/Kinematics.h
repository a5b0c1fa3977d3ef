/* How a particle's velocity and position change in a step, one component at
 * a time: the prediction of the explicit step, then the velocity changes of
 * the collision and of the pressure gradient, each moving the particle by
 * dt times the change. */
#ifndef MPS_FORMULAS_KINEMATICS_H
#define MPS_FORMULAS_KINEMATICS_H

#ifndef __OPENCL_VERSION__
#include "formulas/Real.h"
#endif

/* u* = u + dt (a + g), r* = r + dt u* */
MPS_INLINE void mps_predict(mps_real* r, mps_real* u, mps_real dt, mps_real acceleration, mps_real g) {
    *u += dt * (acceleration + g);
    *r += dt * *u;
}

/* A wall or dummy particle of a prescribed motion: at its generated position
 * plus the motion's offset d(t) - d(0), with the motion's velocity d'(t). */
MPS_INLINE void mps_follow_motion(mps_real* r, mps_real* u, mps_real home, mps_real offset,
                                  mps_real velocity) {
    *r = home + offset;
    *u = velocity;
}

/* u += du, r += dt du */
MPS_INLINE void mps_change_velocity(mps_real* r, mps_real* u, mps_real dt, mps_real du) {
    *u += du;
    *r += dt * du;
}

#endif
