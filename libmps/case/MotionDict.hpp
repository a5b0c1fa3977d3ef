#pragma once
// constant/dynamicMotionDict: prescribed motions of wall regions.

#include <string>
#include <vector>

#include "Vector3.hpp"
#include "dictionary/Dictionary.hpp"

namespace mps {

// oscillatingLinear: d(t) = amplitude * sin(omega t + phase).
struct MotionSettings {
    std::string name;
    Vector3 amplitude{};
    double omega = 0;
    double phase = 0;

    Vector3 displacement(double t) const;
    Vector3 velocity(double t) const;
};

std::vector<MotionSettings> readMotionDict(const Dictionary& dict);

}  // namespace mps
