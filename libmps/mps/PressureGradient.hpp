#pragma once
// Pressure-gradient correction of the fluid: u = u* - dt/rho <grad p>,
// r = r* + dt (u - u*), the gradient model (Eq. 5) over fluid and wall
// neighbours within the gradient radius (dummies carry no pressure):
//  - minimum (Koshizuka & Oka 1996): D/n0 sum_j (p_j - p_min,i) r_ij/|r_ij|^2 W,
//    p_min,i the lowest pressure of i and those neighbours: repulsive only;
//  - symmetric: D/n0 sum_j (p_j + p_i) r_ij/|r_ij|^2 W, which conserves momentum
//    between fluid particles.

#include <vector>

#include "mps/Backend.hpp"
#include "mps/NeighbourList.hpp"

namespace mps {

// <grad p>_i of one particle.
void pressureGradient(const StepConstants& k, const NeighbourList& neighbours, const Particles& s, std::size_t i,
                      double gradient[3]);

// Applies the correction to every fluid particle; `scratch` holds the gradients.
void correctByPressure(const StepConstants& k, const NeighbourList& neighbours, double dt, Particles& s,
                       std::vector<double> (&scratch)[3]);

}  // namespace mps
