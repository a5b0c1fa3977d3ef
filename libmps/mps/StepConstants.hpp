#pragma once
// What a backend is given: the case's constants for the run, and for each
// step where every prescribed motion puts its walls.

#include "Vector3.hpp"
#include "mps/MpsModel.hpp"

namespace mps {

// Case constants a step needs; numbers, not structure, so they can change
// without a program rebuild.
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

}  // namespace mps
