#pragma once
// Right-hand side of the pressure Poisson equation <lap p>_i = source_i at the
// predicted state (positions r*, velocities u*):
//  - density (Koshizuka & Oka, Eq. 9): -rho/dt^2 (n* - n0)/n0;
//  - mixed (Tanaka & Masunaga 2010 as written by Lee et al. 2011, Eq. 10):
//    (1 - gamma) rho/dt <div u*> - gamma rho/dt^2 (n* - n0)/n0, the divergence
//    by the gradient model (Eq. 5) over every neighbour within the gradient radius.
// Filled for every particle; only rows in the equation use it.

#include <vector>

#include "mps/Backend.hpp"
#include "mps/NeighbourList.hpp"

namespace mps {

void pressureSource(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                    const std::vector<double>& numberDensity, double dt, std::vector<double>& source);

// <div u>_i = D/n0 sum_j (u_j - u_i).(r_j - r_i) / r_ij^2 W(r_ij).
double velocityDivergence(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                          std::size_t i);

}  // namespace mps
