/* Particle types, as the `type` array and the .vtu `type` field hold them. */
#ifndef MPS_FORMULAS_PARTICLE_TYPES_H
#define MPS_FORMULAS_PARTICLE_TYPES_H

#ifndef __OPENCL_VERSION__
#include "formulas/Real.h"
#endif

#define MPS_FLUID 0
#define MPS_WALL 1  /* in the pressure equation, moved only by its prescribed motion */
#define MPS_DUMMY 2 /* number density only: no pressure, not in the equation */

/* Fluid and wall particles carry a pressure; dummies fill the wall's support and nothing else. */
MPS_INLINE bool mps_has_pressure(int type) { return type != MPS_DUMMY; }

#endif
