#pragma once
// Particle number density n = sum_j W(r_ij) and free-surface detection
// (number density, or the neighbour-asymmetry vector F of Zhang & Wan 2011),
// evaluated on the host for the written fields.

#include "case/MpsSchemes.hpp"
#include "particles/Particles.hpp"

namespace mps {

struct LatticeReference {
    double n0 = 0;    // number density of an interior particle of the initial lattice
    double F0 = 0;    // |F| of a particle on a flat free surface of that lattice
    double lambda = 0;  // Laplacian model's lambda (at the Laplacian radius)
};

// Sums over the initial square (cubic) lattice of pitch `spacing`.
LatticeReference latticeReference(const SchemeSettings& schemes, int dimensions, double spacing);

// Kernel weight of the case's kernel at distance r with radius re.
double kernelWeight(const SchemeSettings& schemes, double r, double re);

// Fills particles.n (as n / n0) and particles.surface (fluid and wall particles).
void evaluateNumberDensity(const SchemeSettings& schemes, double spacing, Particles& particles);

}  // namespace mps
