#pragma once
// The divergence test of formulas/StepCheck.h, for a particle on the host.

#include "formulas/StepCheck.h"
#include "mps/StepConstants.hpp"

namespace mps {

inline bool particleIsGood(const StepConstants& c, double x, double y, double z, double u, double v,
                           double w) {
    return mps_particle_is_finite(x, y, z, u, v, w) &&
           mps_particle_is_inside(c.dimensions, x, y, z, c.domainMin[0], c.domainMin[1], c.domainMin[2],
                                  c.domainMax[0], c.domainMax[1], c.domainMax[2]);
}

}  // namespace mps
