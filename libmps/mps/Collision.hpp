#pragma once
// Collision model (Koshizuka's, in the form of MPS-Basic, Duan et al.): a
// fluid particle i closer than the collision distance to any particle j and
// approaching it loses the part (1 + e) m_j / (m_i + m_j) of its normal
// relative velocity, e the coefficient, all particles of one mass (walls
// have the fluid's density). Every particle sees the velocities before the
// collisions (a Jacobi update), so momentum between fluid particles is
// conserved exactly; the position moves by dt times the velocity change.

#include <vector>

#include "mps/Backend.hpp"
#include "mps/CellList.hpp"

namespace mps {

// Returns the number of fluid particles whose velocity changed.
std::size_t collide(const StepConstants& k, const CellList& cells, double dt, Particles& s,
                    std::vector<double> (&scratch)[3]);

}  // namespace mps
