#pragma once
// system/mpsSchemes: the particle-interaction models and their parameters.
// Radii and the collision distance are in spacings (l0).

#include <string>

#include "dictionary/Dictionary.hpp"

namespace mps {

struct SchemeSettings {
    std::string kernel = "improved";  // improved: re/(0.85 r + 0.15 re) - 1 ; original: re/r - 1
    double radiusNumberDensity = 2.1;
    double radiusGradient = 2.1;
    double radiusLaplacian = 3.1;
    std::string pressureSource = "mixed";  // density | mixed
    double gamma = 0.01;
    std::string surfaceDetection = "asymmetry";  // numberDensity | asymmetry
    double beta = 0.97;
    double alpha = 0.9;
    std::string pressureGradient = "minimum";  // minimum | symmetric
    bool clampNegativePressure = true;         // negativePressure clamp | keep
    bool collision = true;
    double collisionDistance = 0.5;
    double collisionCoefficient = 0.2;
};

SchemeSettings readMpsSchemes(const Dictionary& dict);

}  // namespace mps
