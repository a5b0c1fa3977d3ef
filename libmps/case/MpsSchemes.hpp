#pragma once
// system/mpsSchemes: the particle-interaction models and their parameters,
// as the case names them. The valid keywords of each model family, and
// what each selects, are in its choice table (case/choices/). Radii and the
// collision distance are in spacings (l0).

#include <string>

#include "dictionary/Dictionary.hpp"

namespace mps {

struct SchemeSettings {
    std::string kernel = "improved";  // KernelChoices.hpp
    double radiusNumberDensity = 2.1;
    double radiusGradient = 2.1;
    double radiusLaplacian = 3.1;
    std::string pressureSource = "mixed";  // PressureSourceChoices.hpp
    double gamma = 0.01;
    double referenceDeltaT = 0;  // s: the step at which gamma is given (mps_mixed_gamma); 0: gamma fixed
    std::string surfaceDetection = "asymmetry";  // SurfaceDetectionChoices.hpp
    double beta = 0.97;
    double alpha = 0.9;
    std::string pressureGradient = "minimum";  // PressureGradientChoices.hpp
    std::string surfacePressure = "zero";      // SurfacePressureChoices.hpp
    double surfaceDistance = 0.5;              // l0: where p = 0 lies beyond a surface particle
    std::string pressureLaplacian = "standard";  // PressureLaplacianChoices.hpp
    bool clampNegativePressure = true;         // negativePressure clamp | keep
    std::string shifting = "none";             // ShiftingChoices.hpp
    double shiftingCoefficient = 0.01;         // A, per step
    double maxShift = 0.1;                     // l0
    double shiftingBeta = 0.97;                // n < beta n0: at the surface
    bool collision = true;
    std::string collisionType = "restitution";  // CollisionChoices.hpp
    bool keepFluidOutOfWalls = true;  // formulas/WallGuard.h
    double collisionDistance = 0.5;
    double collisionCoefficient = 0.2;
};

SchemeSettings readMpsSchemes(const Dictionary& dict);

}  // namespace mps
