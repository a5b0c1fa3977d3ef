#include "MpsModel.hpp"

#include <algorithm>

#include "case/Case.hpp"
#include "mps/LatticeReference.hpp"

namespace mps {

double MpsModel::largestRadius() const { return std::max({reNumberDensity, reGradient, reLaplacian}); }

KernelType kernelTypeOf(const SchemeSettings& schemes) {
    return schemes.kernel == "original" ? KernelType::Original : KernelType::Improved;
}

MpsModel makeMpsModel(const Case& c) {
    const SchemeSettings& s = c.schemes;
    const int D = c.particles.dimensions;
    MpsModel m;
    m.spacing = c.particles.spacing;
    m.rho = c.physics.rho;
    m.nu = c.physics.nu;
    m.kernel = kernelTypeOf(s);
    m.reNumberDensity = s.radiusNumberDensity * m.spacing;
    m.reGradient = s.radiusGradient * m.spacing;
    m.reLaplacian = s.radiusLaplacian * m.spacing;
    const LatticeSums atN = latticeSums(m.kernel, D, m.spacing, m.reNumberDensity);
    const LatticeSums atL = latticeSums(m.kernel, D, m.spacing, m.reLaplacian);
    m.n0NumberDensity = atN.n0;
    m.F0 = atN.F0;
    m.n0Gradient = latticeSums(m.kernel, D, m.spacing, m.reGradient).n0;
    m.n0Laplacian = atL.n0;
    m.lambda = atL.lambda;
    m.source = s.pressureSource == "density" ? PressureSourceType::Density : PressureSourceType::Mixed;
    m.gamma = s.gamma;
    m.surface = s.surfaceDetection == "numberDensity" ? SurfaceDetectionType::NumberDensity
                                                      : SurfaceDetectionType::Asymmetry;
    m.beta = s.beta;
    m.alpha = s.alpha;
    m.gradient = s.pressureGradient == "symmetric" ? PressureGradientType::Symmetric : PressureGradientType::Minimum;
    m.clampNegativePressure = s.clampNegativePressure;
    m.collision = s.collision;
    m.collisionDistance = s.collisionDistance * m.spacing;
    m.collisionCoefficient = s.collisionCoefficient;
    m.solver = c.pressureSolver;
    return m;
}

}  // namespace mps
