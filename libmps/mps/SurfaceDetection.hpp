#pragma once
// Particle number density n*_i = sum_j W(r_ij) (Eq. 6, every neighbour within
// the number-density radius) and the free-surface flag of fluid and wall
// particles, where the pressure is set to zero:
//  - numberDensity (Koshizuka & Oka 1996): n* < beta n0;
//  - asymmetry (Zhang & Wan 2011, Eq. 11-12): n* < 0.8 n0, or n* < beta n0
//    and |F| > alpha |F|0, where F = D/n0 sum_j (r_i - r_j)/r_ij W(r_ij) and
//    |F|0 is F of a particle on a flat surface of the initial lattice. The
//    asymmetry test keeps particles inside the fluid whose number density
//    dips below beta n0 without a gap on one side.
// Dummy particles are never on the surface: they are not in the pressure equation.

#include <cstdint>
#include <vector>

#include "mps/Backend.hpp"
#include "mps/NeighbourList.hpp"

namespace mps {

// Below this fraction of n0 a particle is on the surface whatever its F (an
// isolated particle has F = 0).
constexpr double sparseNumberDensity = 0.8;

void numberDensityAndSurface(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                             std::vector<double>& numberDensity, std::vector<std::int32_t>& surface);

}  // namespace mps
