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
    double maxFluidSpeed = 0;  // over the fluid inside the domain
    // The same over the fluid particles with another particle within the largest radius: what is left out is
    // spray in free flight, which no operator of the step couples to (courantSpeed in run/TimeControl.hpp).
    double maxCoupledSpeed = 0;
    // Index of a particle that is not finite, or of a wall or dummy particle outside the domain: the step
    // diverged.
    int badParticle = -1;
    // Index of a finite fluid particle outside the domain: lost, which the run takes out (or stops at,
    // with lostParticles stop).
    int lostParticle = -1;
    PressureSolveReport pressure;
};

}  // namespace mps
