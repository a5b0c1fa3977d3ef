#pragma once
// The shifting stage of the reference step (formulas/Shifting.h): the shift
// and velocity change of every fluid particle from the arrangement before
// any shift, then applied.

#include <vector>

#include "mps/CellList.hpp"
#include "mps/StepConstants.hpp"

namespace mps {

// `cells` of the current positions; `scratch` holds the shifts (then the velocity changes) meanwhile.
void shiftParticles(const StepConstants& k, const CellList& cells, Particles& s,
                    std::vector<double> (&scratch)[3]);

}  // namespace mps
