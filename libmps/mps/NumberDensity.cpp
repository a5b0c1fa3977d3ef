#include "NumberDensity.hpp"

#include <cmath>

#include "mps/CellList.hpp"
#include "mps_common.h"

namespace mps {

namespace {
// Zhang & Wan (2011): below 0.8 n0 a particle is on the surface whatever its F
// (an isolated particle has F = 0).
constexpr double sparseFraction = 0.8;
}  // namespace

double kernelWeight(const SchemeSettings& schemes, double r, double re) {
    return schemes.kernel == "original" ? mps_weight_original(r, re) : mps_weight_improved(r, re);
}

LatticeReference latticeReference(const SchemeSettings& schemes, int dimensions, double spacing) {
    LatticeReference ref;
    const double reN = schemes.radiusNumberDensity * spacing;
    const double reL = schemes.radiusLaplacian * spacing;
    const int reach = static_cast<int>(std::ceil(std::max(schemes.radiusNumberDensity, schemes.radiusLaplacian)));
    const int kz = dimensions == 3 ? reach : 0;
    double Fsurface[3] = {0, 0, 0}, lambdaNum = 0, lambdaDen = 0;
    for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j)
            for (int k = -kz; k <= kz; ++k) {
                if (i == 0 && j == 0 && k == 0) continue;
                const double d[3] = {i * spacing, j * spacing, k * spacing};
                const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                const double wN = kernelWeight(schemes, r, reN);
                ref.n0 += wN;
                const int up = dimensions == 3 ? k : j;
                if (up <= 0)  // neighbours of a particle on a flat surface
                    for (int a = 0; a < 3; ++a) Fsurface[a] -= d[a] / r * wN;
                const double wL = kernelWeight(schemes, r, reL);
                lambdaNum += wL * r * r;
                lambdaDen += wL;
            }
    ref.F0 = dimensions / ref.n0 * std::sqrt(Fsurface[0] * Fsurface[0] + Fsurface[1] * Fsurface[1] +
                                               Fsurface[2] * Fsurface[2]);
    ref.lambda = lambdaNum / lambdaDen;
    return ref;
}

void evaluateNumberDensity(const SchemeSettings& schemes, double spacing, Particles& particles) {
    const LatticeReference ref = latticeReference(schemes, particles.dimensions, spacing);
    const double re = schemes.radiusNumberDensity * spacing;
    const CellList cells(particles, re);
    const bool asymmetry = schemes.surfaceDetection == "asymmetry";
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const double xi = particles.x[i], yi = particles.y[i], zi = particles.z[i];
        double n = 0, F[3] = {0, 0, 0};
        cells.forEachNear(xi, yi, zi, re, [&](std::uint32_t j) {
            if (j == i) return;
            const double d[3] = {xi - particles.x[j], yi - particles.y[j], zi - particles.z[j]};
            const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            const double w = kernelWeight(schemes, r, re);
            n += w;
            if (r > 0)
                for (int a = 0; a < 3; ++a) F[a] += d[a] / r * w;
        });
        particles.n[i] = n / ref.n0;
        bool surface = n < schemes.beta * ref.n0;
        if (surface && asymmetry && n >= sparseFraction * ref.n0) {
            // Between sparse and beta n0 only an asymmetric neighbourhood marks the surface.
            const double Fnorm = particles.dimensions / ref.n0 * std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
            surface = Fnorm > schemes.alpha * ref.F0;
        }
        particles.surface[i] = particles.type[i] != static_cast<int>(ParticleType::Dummy) && surface ? 1 : 0;
    }
}

}  // namespace mps
