#pragma once
// The divergence test applied to every particle after a step: finite values
// and inside the simulation domain (z is not checked in 2D).

#include <cmath>

#include "mps/Backend.hpp"

namespace mps {

inline bool particleIsGood(const StepConstants& c, double x, double y, double z, double u, double v, double w) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(u) || !std::isfinite(v) ||
        !std::isfinite(w))
        return false;
    if (x < c.domainMin[0] || x > c.domainMax[0] || y < c.domainMin[1] || y > c.domainMax[1]) return false;
    return c.dimensions == 2 || (z >= c.domainMin[2] && z <= c.domainMax[2]);
}

}  // namespace mps
