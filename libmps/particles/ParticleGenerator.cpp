#include "ParticleGenerator.hpp"

#include <algorithm>
#include <cmath>

#include "formulas/WallGuard.h"

namespace mps {

namespace {

// Cells of pitch s that fit in a length: a tiny tolerance keeps 0.146 / 0.00365
// at 40 despite rounding.
int cellsIn(double length, double s) { return static_cast<int>(std::floor(length / s + 1e-6)); }

// Lattice coordinate i along one axis of a container whose inner extent holds
// `inner` cells: i < 0 are the layers before `lo`, i >= inner the layers after
// `hi`, so both walls sit just outside the inner volume whatever its size.
double containerCoordinate(int i, int inner, double lo, double hi, double s) {
    if (i < inner) return lo + (i + 0.5) * s;
    return hi + (i - inner + 0.5) * s;
}

void addFluidBox(const Case& c, const RegionSettings& r, Particles& out) {
    const double s = c.particles.spacing;
    const int dims = c.particles.dimensions;
    int n[3] = {1, 1, 1};
    for (int k = 0; k < dims; ++k) n[k] = cellsIn(r.max[k] - r.min[k], s);
    for (int kz = 0; kz < n[2]; ++kz)
        for (int jy = 0; jy < n[1]; ++jy)
            for (int ix = 0; ix < n[0]; ++ix) {
                double px = r.min[0] + (ix + 0.5) * s, py = r.min[1] + (jy + 0.5) * s;
                double pz = dims == 3 ? r.min[2] + (kz + 0.5) * s : 0.0;
                out.add(px, py, pz, ParticleType::Fluid, -1);
            }
}

void addContainer(const Case& c, const RegionSettings& r, Particles& out) {
    const double s = c.particles.spacing;
    const int dims = c.particles.dimensions;
    const int layers = r.wallLayers + r.dummyLayers;
    const int up = dims - 1;  // the open side, unless a lid closes it: +y in 2D, +z in 3D
    int inner[3] = {1, 1, 1};
    for (int k = 0; k < dims; ++k)
        inner[k] = std::max(1, static_cast<int>(std::ceil((r.max[k] - r.min[k]) / s - 1e-6)));
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // lattice index ranges [lo, hi)
    for (int k = 0; k < dims; ++k) {
        lo[k] = -layers;
        hi[k] = k == up && !r.lid ? inner[k] : inner[k] + layers;
    }
    const int motion = c.motionIndex(r);
    for (int kz = lo[2]; kz < std::max(hi[2], 1); ++kz)
        for (int jy = lo[1]; jy < hi[1]; ++jy)
            for (int ix = lo[0]; ix < hi[0]; ++ix) {
                int idx[3] = {ix, jy, kz};
                int layer = -1;  // how many cells outside the inner volume, -1 inside
                for (int k = 0; k < dims; ++k) {
                    if (idx[k] < 0) layer = std::max(layer, -idx[k] - 1);
                    if (idx[k] >= inner[k]) layer = std::max(layer, idx[k] - inner[k]);
                }
                if (layer < 0) continue;
                double pos[3] = {0, 0, 0};
                for (int k = 0; k < dims; ++k)
                    pos[k] = containerCoordinate(idx[k], inner[k], r.min[k], r.max[k], s);
                out.add(pos[0], pos[1], pos[2],
                        layer < r.wallLayers ? ParticleType::Wall : ParticleType::Dummy, motion);
            }
}

void addWallBox(const Case& c, const RegionSettings& r, Particles& out) {
    const double s = c.particles.spacing;
    const int dims = c.particles.dimensions;
    int n[3] = {1, 1, 1};
    for (int k = 0; k < dims; ++k) n[k] = std::max(1, cellsIn(r.max[k] - r.min[k], s));
    const int motion = c.motionIndex(r);
    for (int kz = 0; kz < n[2]; ++kz)
        for (int jy = 0; jy < n[1]; ++jy)
            for (int ix = 0; ix < n[0]; ++ix) {
                int idx[3] = {ix, jy, kz};
                int depth = 1 << 30;  // cells from the nearest face
                for (int k = 0; k < dims; ++k) depth = std::min({depth, idx[k], n[k] - 1 - idx[k]});
                double px = r.min[0] + (ix + 0.5) * s, py = r.min[1] + (jy + 0.5) * s;
                double pz = dims == 3 ? r.min[2] + (kz + 0.5) * s : 0.0;
                out.add(px, py, pz, depth < r.wallLayers ? ParticleType::Wall : ParticleType::Dummy, motion);
            }
}

// True if the point lies in the solid volume of wall region r: the solid the
// wall guard keeps the fluid out of (formulas/WallGuard.h), shrunk by a
// rounding margin on every face, so that a lattice point on a face stays
// fluid.
bool insideWall(const Case& c, const RegionSettings& r, const double pos[3]) {
    const double margin = 1e-9 * c.particles.spacing;
    const int kind = wallSolidKind(r);
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
        // A box shrinks; a container's inner volume grows (its solid shrinks) and an open top comes down.
        lo[k] = kind == MPS_SOLID_BOX ? r.min[k] + margin : r.min[k] - margin;
        hi[k] = kind == MPS_SOLID_BOX ? r.max[k] - margin : r.max[k] + margin;
    }
    if (kind == MPS_SOLID_CONTAINER) {
        const int up = c.particles.dimensions - 1;
        hi[up] = r.max[up] - margin;
    }
    return mps_in_solid(c.particles.dimensions, kind, wallSolidThickness(c, r) - 2 * margin, lo, hi, pos);
}

}  // namespace

int wallSolidKind(const RegionSettings& r) {
    return !r.container ? MPS_SOLID_BOX : r.lid ? MPS_SOLID_CLOSED_CONTAINER : MPS_SOLID_CONTAINER;
}

double wallSolidThickness(const Case& c, const RegionSettings& r) {
    return (r.wallLayers + r.dummyLayers) * c.particles.spacing;
}

Particles generateParticles(const Case& c) {
    Particles walls, fluid;
    walls.dimensions = fluid.dimensions = c.particles.dimensions;
    for (const auto& r : c.particles.regions) {
        if (r.fluid) continue;
        if (r.container)
            addContainer(c, r, walls);
        else
            addWallBox(c, r, walls);
    }
    for (const auto& r : c.particles.regions)
        if (r.fluid) addFluidBox(c, r, fluid);

    // Fluid first, then walls; ids follow that order.
    Particles out;
    out.dimensions = c.particles.dimensions;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        double pos[3] = {fluid.x[i], fluid.y[i], fluid.z[i]};
        bool overlaps = false;
        for (const auto& r : c.particles.regions)
            if (!r.fluid && insideWall(c, r, pos)) overlaps = true;
        if (!overlaps) out.add(pos[0], pos[1], pos[2], ParticleType::Fluid, -1);
    }
    for (std::size_t i = 0; i < walls.size(); ++i)
        out.add(walls.x[i], walls.y[i], walls.z[i], static_cast<ParticleType>(walls.type[i]),
                walls.motion[i]);
    return out;
}

void particleBox(const Case& c, const Particles& particles, Vector3& min, Vector3& max) {
    min = {1e300, 1e300, 1e300};
    max = {-1e300, -1e300, -1e300};
    const double* coords[3] = {particles.x.data(), particles.y.data(), particles.z.data()};
    for (std::size_t i = 0; i < particles.size(); ++i) {
        double reach[3] = {0, 0, 0};
        if (particles.motion[i] >= 0)
            for (int k = 0; k < 3; ++k) reach[k] = 2 * std::fabs(c.motions[particles.motion[i]].amplitude[k]);
        for (int k = 0; k < 3; ++k) {
            min[k] = std::min(min[k], coords[k][i] - reach[k]);
            max[k] = std::max(max[k], coords[k][i] + reach[k]);
        }
    }
    if (particles.size() == 0) min = max = {0, 0, 0};
    if (c.particles.dimensions == 2) min[2] = max[2] = 0;
}

void simulationDomain(const Case& c, const Particles& particles, Vector3& min, Vector3& max) {
    if (c.particles.hasDomain) {
        min = c.particles.domainMin;
        max = c.particles.domainMax;
        return;
    }
    particleBox(c, particles, min, max);
    double largest = 0;
    for (int k = 0; k < c.particles.dimensions; ++k) largest = std::max(largest, max[k] - min[k]);
    for (int k = 0; k < 3; ++k) {
        min[k] -= largest;
        max[k] += largest;
    }
    if (c.particles.dimensions == 2) min[2] = max[2] = 0;
}

}  // namespace mps
