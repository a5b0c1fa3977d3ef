#pragma once
// The pressure-gradient correction of the reference step
// (formulas/PressureGradient.h: the schemes and their terms).

#include <vector>

#include "mps/NeighbourList.hpp"
#include "mps/StepConstants.hpp"
#include "particles/Particles.hpp"

namespace mps {

// <grad p>_i of one particle.
void pressureGradient(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                      std::size_t i, double gradient[3]);

// Applies the correction to every fluid particle; `scratch` holds the gradients.
void correctByPressure(const StepConstants& k, const NeighbourList& neighbours, double dt, Particles& s,
                       std::vector<double> (&scratch)[3]);

}  // namespace mps
