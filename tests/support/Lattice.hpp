#pragma once
// Particle lattices and model constants for the unit tests of the MPS models.

#include "case/Case.hpp"
#include "mps/Backend.hpp"
#include "mps/NeighbourList.hpp"
#include "particles/Particles.hpp"

namespace mps::test {

// Constants of a case with the default mpsSchemes (or `schemes`), spacing l0.
StepConstants latticeConstants(int dimensions, double l0, const SchemeSettings& schemes = {});

// A block of nx x ny (x nz in 3D) particles of `type` on a lattice of pitch l0,
// the first at the origin.
Particles latticeBlock(int dimensions, int nx, int ny, int nz, double l0,
                       ParticleType type = ParticleType::Fluid);

// The neighbours of every particle within the model's largest radius.
NeighbourList neighboursOf(const Particles& p, const StepConstants& k);

// Index of lattice point (i, j, k) in latticeBlock's order.
inline std::size_t latticeIndex(int i, int j, int k, int nx, int ny) {
    return static_cast<std::size_t>((k * ny + j) * nx + i);
}

}  // namespace mps::test
