#pragma once
// What a backend reports of a step: the pressure solve, and the one small
// read-back of the particles' check.

#include <cstddef>

namespace mps {

// How the pressure equation of a step was solved. Residuals are
// |b - A p| / |b|, initial from the previous step's pressure.
struct PressureSolveReport {
    bool solved = false;  // false where the backend has no pressure step
    double initialResidual = 0;
    double finalResidual = 0;
    int iterations = 0;
    bool converged = true;
    std::size_t matrixEntries = 0;  // nonzeros of A
};

struct StepReport {
    double maxFluidSpeed = 0;  // for the Courant number
    int badParticle = -1;      // index of a particle that is non-finite or left the domain
    PressureSolveReport pressure;
};

}  // namespace mps
