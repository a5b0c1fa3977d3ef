#include "MpsModel.hpp"

#include <algorithm>

#include "case/Case.hpp"
#include "mps/LatticeReference.hpp"

namespace mps {

double MpsModel::largestRadius() const { return std::max({reNumberDensity, reGradient, reLaplacian}); }

MpsModel makeMpsModel(const Case& c) {
    const SchemeSettings& s = c.schemes;
    const int D = c.particles.dimensions;
    MpsModel m;
    m.spacing = c.particles.spacing;
    m.rho = c.physics.rho;
    m.nu = c.physics.nu;
    m.kernel = kernelChoices().of(s.kernel).value;
    m.reNumberDensity = s.radiusNumberDensity * m.spacing;
    m.reGradient = s.radiusGradient * m.spacing;
    m.reLaplacian = s.radiusLaplacian * m.spacing;
    const LatticeSums atN = latticeSums(m.kernel, D, m.spacing, m.reNumberDensity);
    const LatticeSums atL = latticeSums(m.kernel, D, m.spacing, m.reLaplacian);
    m.n0NumberDensity = atN.n0;
    m.F0 = atN.F0;
    m.rateNorm = atN.rateNorm;
    m.n0Gradient = latticeSums(m.kernel, D, m.spacing, m.reGradient).n0;
    m.n0Laplacian = atL.n0;
    m.lambda = atL.lambda;
    m.pressureLaplacian = pressureLaplacianChoices().of(s.pressureLaplacian).value;
    m.pressureLaplacianCoefficient =
        m.pressureLaplacian == PressureLaplacianType::Standard
            ? mps_laplacian_coefficient(D, m.n0Laplacian, m.lambda)
            : mps_laplacian_coefficient(D, 1, atL.higherOrderR2);
    m.source = pressureSourceChoices().of(s.pressureSource).value;
    m.gamma = s.gamma;
    m.referenceDeltaT = s.referenceDeltaT;
    m.surface = surfaceDetectionChoices().of(s.surfaceDetection).value;
    m.beta = s.beta;
    m.alpha = s.alpha;
    m.surfacePressure = surfacePressureChoices().of(s.surfacePressure).value;
    m.surfaceDistance = s.surfaceDistance * m.spacing;
    m.gradient = pressureGradientChoices().of(s.pressureGradient).value;
    m.clampNegativePressure = s.clampNegativePressure;
    m.collision = s.collision;
    m.collisionType = collisionChoices().of(s.collisionType).value;
    m.collisionDistance = s.collisionDistance * m.spacing;
    m.collisionCoefficient = s.collisionCoefficient;
    m.shifting = shiftingChoices().of(s.shifting).value;
    m.shiftingStrength = s.shiftingCoefficient * m.spacing * m.spacing;
    m.maxShift = s.maxShift * m.spacing;
    m.shiftingBeta = s.shiftingBeta;
    m.solver = c.pressureSolver;
    return m;
}

}  // namespace mps
