#pragma once
// What every backend does: hold the particle state and advance it one step.
// The physics (libmps) drives a Backend without knowing which one it is.

#include <memory>
#include <string>
#include <vector>

#include "Vector3.hpp"
#include "io/PhaseTimers.hpp"
#include "mps/MpsModel.hpp"
#include "mps/ParticleSampler.hpp"
#include "mps/PressureSystem.hpp"
#include "particles/Particles.hpp"

namespace mps {

// Case constants a step needs; numbers, not structure, so they can change
// without a kernel rebuild.
struct StepConstants {
    int dimensions = 3;
    Vector3 gravity{0, 0, -9.81};
    Vector3 domainMin{}, domainMax{};
    MpsModel model;
};

// Where each prescribed motion puts its particles at the end of a step:
// offset d(t) - d(0) from their generated position, and velocity d'(t).
struct MotionState {
    Vector3 offset{};
    Vector3 velocity{};
};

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

// What a step reports back: the one small read-back per step.
struct StepReport {
    double maxFluidSpeed = 0;  // for the Courant number
    int badParticle = -1;      // index of a particle that is non-finite or left the domain
    PressureSolveReport pressure;
};

class Backend : public ParticleSampler {
public:
    virtual ~Backend() = default;

    // e.g. "cpu reference, double" or "OpenCL: NVIDIA H100 (NVIDIA CUDA), single".
    virtual std::string description() const = 0;
    virtual void setState(const Particles& particles) = 0;
    // Fills position, velocity, pressure, n and surface; type, id and home positions are unchanged.
    virtual void getState(Particles& particles) = 0;

    // Advances from t to t + dt; `motions` holds each motion's state at t + dt.
    virtual StepReport advance(double dt, const std::vector<MotionState>& motions) = 0;

    // A copy of the state kept on the backend, so a diverging run can write
    // the last state that passed its checks.
    virtual void keepGoodState() = 0;
    virtual void restoreGoodState() = 0;

    // Time per phase of the step, where the backend measures it (else null).
    virtual const PhaseTimers* stepPhases() const { return nullptr; }

    // The last step's pressure system, rows and columns by particle id
    // (generation index), columns ascending: for tests and diagnostics.
    virtual PressureSystem lastPressureSystem() { return {}; }
};

}  // namespace mps
