#pragma once
// The number density n* and the free-surface flag of every particle, on the
// reference (formulas/SurfaceDetection.h: the schemes and their rules).

#include <cstdint>
#include <vector>

#include "formulas/SurfaceDetection.h"
#include "mps/NeighbourList.hpp"
#include "mps/StepConstants.hpp"
#include "particles/Particles.hpp"

namespace mps {

// Below this fraction of n0 a particle is on the surface whatever its F.
constexpr double sparseNumberDensity = MPS_SPARSE_NUMBER_DENSITY;

void numberDensityAndSurface(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                             std::vector<double>& numberDensity, std::vector<std::int32_t>& surface);

}  // namespace mps
