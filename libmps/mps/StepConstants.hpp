#pragma once
// What a backend is given: the case's constants for the run, and for each
// step where every prescribed motion puts its walls.

#include <vector>

#include "Vector3.hpp"
#include "mps/MpsModel.hpp"

namespace mps {

// A wall region as a solid that the fluid is kept out of (formulas/WallGuard.h),
// where it is at t = 0; it moves with its motion.
struct WallSolid {
    int kind = 0;  // MPS_SOLID_BOX, MPS_SOLID_CONTAINER or MPS_SOLID_CLOSED_CONTAINER
    double thickness = 0;  // a container's wall and dummy layers, m
    Vector3 lo{}, hi{};
    int motion = -1;  // index into the step's motions, -1 fixed
};

// Case constants a step needs; numbers, not structure, so they can change
// without a program rebuild.
struct StepConstants {
    int dimensions = 3;
    Vector3 gravity{0, 0, -9.81};
    Vector3 domainMin{}, domainMax{};
    // Where the particles start, swept by their walls' motions (particleBox): the multigrid's cells cover it.
    Vector3 particlesMin{}, particlesMax{};
    MpsModel model;
    std::vector<WallSolid> solids;  // empty: the fluid is not kept out of the walls
};

// Where each prescribed motion puts its particles at the end of a step:
// offset d(t) - d(0) from their generated position, and velocity d'(t).
struct MotionState {
    Vector3 offset{};
    Vector3 velocity{};
};

}  // namespace mps
