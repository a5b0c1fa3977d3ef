#pragma once
// The pressure each surface particle's row sets, on the reference
// (formulas/SurfacePressure.h: the choices and their rules).

#include <cstdint>
#include <vector>

#include "mps/NeighbourList.hpp"
#include "mps/StepConstants.hpp"
#include "particles/Particles.hpp"

namespace mps {

// value[i]: particle i's Dirichlet value where it is on the surface, from the last step's pressure s.p; 0 elsewhere.
// Empty for surfacePressure zero, where every value is 0.
void surfacePressure(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                     const std::vector<std::int32_t>& surface, std::vector<double>& value);

}  // namespace mps
