#pragma once
// The pressure Poisson equation as a sparse system A p = b in compressed
// rows, one row per particle so its shape never changes:
//  - a fluid or wall particle off the surface: the Laplacian model (Eq. 7) at
//    the Laplacian radius, negated so A is symmetric positive definite:
//      A_ii = c sum_j W_ij,  A_ij = -c W_ij,  b_i = -source_i,  c = 2D/(n0 lambda),
//    over neighbours j that are fluid or wall; a surface neighbour has p = 0,
//    so it adds to the diagonal only;
//  - a surface particle (p = 0, Dirichlet) or a dummy particle (not in the
//    equation): A_ii = 1, b_i = 0.
// A group of rows not connected to any surface particle would leave A
// singular (pressure defined up to a constant); as MPS-Basic does, their
// diagonal is doubled.

#include <cstdint>
#include <vector>

#include "mps/Backend.hpp"
#include "mps/PressureSystem.hpp"
#include "mps/NeighbourList.hpp"

namespace mps {


void assemblePressureEquation(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                              const std::vector<std::int32_t>& surface, const std::vector<double>& source,
                              PressureSystem& system);

}  // namespace mps
