#pragma once
// The MPS model of a case in numbers: the choices of system/mpsSchemes and
// system/mpsSolution, the radii in metres, and the reference values (n0 per
// radius, lambda, |F|0) of the initial lattice. Built once at set-up. The
// coefficients the formulas take are made from these numbers by the
// formulas' own functions (libmps/formulas), where each stage needs them.

#include "Vector3.hpp"
#include "case/MpsSchemes.hpp"
#include "case/MpsSolution.hpp"
#include "case/choices/CollisionChoices.hpp"
#include "case/choices/KernelChoices.hpp"
#include "case/choices/PressureGradientChoices.hpp"
#include "case/choices/PressureLaplacianChoices.hpp"
#include "case/choices/PressureSourceChoices.hpp"
#include "case/choices/ShiftingChoices.hpp"
#include "case/choices/SurfaceDetectionChoices.hpp"
#include "case/choices/SurfacePressureChoices.hpp"

namespace mps {

struct Case;

struct MpsModel {
    double spacing = 0;  // l0, m
    double rho = 1000, nu = 0;
    KernelType kernel = KernelType::Improved;
    double reNumberDensity = 0, reGradient = 0, reLaplacian = 0;  // m
    double n0NumberDensity = 0, n0Gradient = 0, n0Laplacian = 0;  // initial lattice, interior particle
    double lambda = 0;                                            // Laplacian model, at reLaplacian
    PressureLaplacianType pressureLaplacian = PressureLaplacianType::Standard;
    double pressureLaplacianCoefficient = 0;  // c of the pressure equation's Laplacian (Laplacian.h), 1/m^2
    double rateNorm = 0;  // of Dn/Dt, at reNumberDensity (formulas/PressureSource.h)
    double F0 = 0;  // |F| of a particle on a flat surface of the lattice, at reNumberDensity
    PressureSourceType source = PressureSourceType::Mixed;
    double gamma = 0.01;
    double referenceDeltaT = 0;  // s; the mixed source's gamma at dt is mps_mixed_gamma(gamma, referenceDeltaT, dt)
    SurfaceDetectionType surface = SurfaceDetectionType::Asymmetry;
    double beta = 0.97, alpha = 0.9;
    SurfacePressureType surfacePressure = SurfacePressureType::Zero;
    double surfaceDistance = 0;  // m, where p = 0 lies beyond a surface particle (extrapolated)
    PressureGradientType gradient = PressureGradientType::Minimum;
    bool clampNegativePressure = true;
    bool collision = true;
    CollisionType collisionType = CollisionType::Restitution;
    double collisionDistance = 0;  // m
    double collisionCoefficient = 0.2;
    ShiftingType shifting = ShiftingType::None;
    double shiftingStrength = 0;  // A l0^2, m^2
    double maxShift = 0;          // m
    double shiftingBeta = 0.97;
    PressureSolverSettings solver;

    double largestRadius() const;
    // Whether the explicit step has a viscous term (on the device: HAS_VISCOSITY).
    bool viscous() const { return nu > 0; }
    // Whether the step shifts the particles (on the device: HAS_SHIFTING).
    bool shifts() const { return shifting != ShiftingType::None; }
    // Whether the surface particles take a pressure other than 0 (formulas/SurfacePressure.h).
    bool extrapolatesSurface() const { return surfacePressure == SurfacePressureType::Extrapolated; }
};

// Reads the numbers from the case and computes the lattice references.
MpsModel makeMpsModel(const Case& c);

}  // namespace mps
