#pragma once
// What every backend does: hold the particle state and advance it one step.
// The physics (libmps) drives a Backend without knowing which one it is.
// The step itself, the order of its stages and the names of its phases,
// belongs to the method and is written once (Backend.cpp); a backend
// implements the stages.

#include <memory>
#include <string>
#include <vector>

#include "io/PhaseTimers.hpp"
#include "mps/ParticleSampler.hpp"
#include "mps/PressureSystem.hpp"
#include "mps/StepConstants.hpp"
#include "mps/StepReport.hpp"
#include "particles/Particles.hpp"

namespace mps {

// A fluid particle found outside the domain (Backend::findLeaving): its index into the state, where it is and how
// fast it goes.
struct LeavingParticle {
    std::size_t index;
    double x, y, z, u, v, w;
};

class Backend : public ParticleSampler {
  public:
    explicit Backend(const StepConstants& constants) : constants_(constants) {}
    virtual ~Backend() = default;

    // e.g. "cpu reference, double" or "OpenCL: NVIDIA H100 (NVIDIA CUDA), single".
    virtual std::string description() const = 0;
    // Takes the state and finds the number density and surface of it; any number of particles (a run
    // that takes lost particles out gives the state again with fewer). Indices in reports are into it.
    virtual void setState(const Particles& particles) = 0;
    // Fills position, velocity, pressure, n and surface; type, id and home positions are unchanged.
    virtual void getState(Particles& particles) = 0;
    // After setState, for a run that goes on from a restart: the motions at its time and the largest fluid
    // speed of the step that ended there. A backend that bounds how far the next step moves the particles by
    // the last step takes them, so that the resumed run makes the choices the run that went on made.
    virtual void resume(const std::vector<MotionState>& motions, double largestSpeed) {
        (void)motions;
        (void)largestSpeed;
    }

    // Advances from t to t + dt; `motions` holds each motion's state at t + dt.
    StepReport advance(double dt, const std::vector<MotionState>& motions);

    // The fluid particles outside the domain in the state (as checkParticles finds them), in the order of their
    // index. `host` is the run's copy of the state, which a backend may bring up to date to find them (the
    // default does: getState, then the check in double).
    virtual std::vector<LeavingParticle> findLeaving(Particles& host);
    // Takes those findLeaving found out of the state: `without` is the run's copy less them. The state is then
    // what setState(without) gives; a backend that keeps the state itself (a device) takes them out of its own
    // and reads nothing of `without` but its types (the default sets it).
    virtual void takeOutLeaving(const Particles& without) { setState(without); }

    // A copy of the state kept on the backend, so a diverging run can write
    // the last state that passed its checks.
    virtual void keepGoodState() = 0;
    virtual void restoreGoodState() = 0;

    // Time per phase of the step.
    const PhaseTimers* stepPhases() const { return &phases_; }

    // The last pressure system, rows and columns by the particles' index in
    // setState's Particles, columns ascending: for tests and diagnostics.
    virtual PressureSystem lastPressureSystem() = 0;

    const StepConstants& constants() const { return constants_; }

    // The stages of one step, in the order advance() calls them. Each reads
    // and writes the state the backend holds; public so that a test can run
    // one stage on every backend from the same state.
    // The neighbour search at the current positions.
    virtual void findNeighbours() = 0;
    // Viscosity and gravity, the prediction r*, u* of the fluid; walls move to their motion.
    virtual void predict(double dt, const std::vector<MotionState>& motions) = 0;
    // Collisions between particles at r* (with a neighbour search of its own).
    virtual void collide(double dt) = 0;
    // Particle shifting of the predicted fluid positions (and their velocities).
    virtual void shift() = 0;
    // n* and the free surface.
    virtual void numberDensityAndSurface() = 0;
    // The source of the pressure equation, then its rows.
    virtual void pressureSource(double dt) = 0;
    virtual void assemblePressureEquation() = 0;
    // The solve from the last pressure, then negative pressures to zero where the model says so.
    virtual PressureSolveReport solvePressure() = 0;
    virtual void clampNegativePressure() = 0;
    // u = u* - dt/rho grad p, r = r* + dt (u - u*).
    virtual void correctByPressure(double dt) = 0;
    // Fluid particles inside a wall solid back onto a face (formulas/WallGuard.h), on the side where they
    // were before correctByPressure, which must be the stage before; `motions` as predict's.
    virtual void keepOutOfWalls(const std::vector<MotionState>& motions) = 0;
    // The fastest fluid speed and the first bad and lost particles (StepReport's first three fields).
    virtual StepReport checkParticles() = 0;

  protected:
    // Waits for the work a stage has queued, so that a phase's time is its own (a device's queue).
    virtual void finishStage() {}

  private:
    StepConstants constants_;
    PhaseTimers phases_;
};

}  // namespace mps
