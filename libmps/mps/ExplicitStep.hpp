#pragma once
// The explicit part of the MPS step (Koshizuka & Oka 1996): for fluid
// particles u* = u + dt (nu <lap u> + g) and r* = r + dt u*, with the
// Laplacian model (Eq. 7) over every neighbour within the Laplacian radius
// (walls and dummies carry the wall velocity: no slip). Viscosity is left out
// where nu = 0.

#include <vector>

#include "mps/Backend.hpp"
#include "mps/NeighbourList.hpp"

namespace mps {

// `neighbours` is built at the positions of the start of the step;
// `scratch` holds the three velocity components' increments.
void explicitStep(const StepConstants& k, const NeighbourList& neighbours, double dt, Particles& s,
                  std::vector<double> (&scratch)[3]);

// Moves the wall and dummy particles of each motion to their position and
// velocity at the end of the step.
void moveWalls(const std::vector<MotionState>& motions, Particles& s);

}  // namespace mps
