#pragma once
// The explicit part of the reference step (Koshizuka & Oka 1996): for fluid
// particles u* = u + dt (nu <lap u> + g) and r* = r + dt u*, the viscosity by
// formulas/Viscosity.h and the update by formulas/Kinematics.h. Viscosity is
// left out where nu = 0.

#include <vector>

#include "mps/NeighbourList.hpp"
#include "mps/StepConstants.hpp"
#include "particles/Particles.hpp"

namespace mps {

// `neighbours` is built at the positions of the start of the step;
// `scratch` holds the three components of the viscous acceleration.
void explicitStep(const StepConstants& k, const NeighbourList& neighbours, double dt, Particles& s,
                  std::vector<double> (&scratch)[3]);

// Moves the wall and dummy particles of each motion to their position and
// velocity at the end of the step.
void moveWalls(const std::vector<MotionState>& motions, Particles& s);

}  // namespace mps
