#pragma once
// The collision stage of the reference step (formulas/Collision.h): the
// velocity changes of every fluid particle from the velocities before any
// collision, then applied, moving each particle by dt times its change.

#include <vector>

#include "mps/CellList.hpp"
#include "mps/StepConstants.hpp"

namespace mps {

// Returns the number of fluid particles whose velocity changed.
std::size_t collide(const StepConstants& k, const CellList& cells, double dt, Particles& s,
                    std::vector<double> (&scratch)[3]);

}  // namespace mps
