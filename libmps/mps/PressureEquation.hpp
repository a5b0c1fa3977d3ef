#pragma once
// The reference's assembly of the pressure equation in compressed rows
// (formulas/PressureEquation.h: the rows and their rules), with the
// doubled diagonal of rows cut off from every surface particle. surfacePressure:
// the surface particles' values (mps/SurfacePressure.hpp), or empty where they are all 0.

#include <cstdint>
#include <vector>

#include "mps/NeighbourList.hpp"
#include "mps/PressureSystem.hpp"
#include "mps/StepConstants.hpp"
#include "particles/Particles.hpp"

namespace mps {

void assemblePressureEquation(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                              const std::vector<std::int32_t>& surface, const std::vector<double>& source,
                              const std::vector<double>& surfacePressure, PressureSystem& system);

}  // namespace mps
