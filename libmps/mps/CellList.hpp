#pragma once
// Cell-linked list of the cpu reference: cells of the largest radius from
// the particles' lowest corner, cell key per particle -> counting sort by
// key (stable, so the order inside a cell is the particle order) -> start of
// each cell's range. Neighbours of a point are found in the 3^D cells around
// it. Rebuilding reuses storage. The OpenCL backend sorts the particles
// themselves by the same kind of key, over a grid of its own
// (the OpenCL backend's grid.cl).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "particles/Particles.hpp"

namespace mps {

class CellList {
  public:
    CellList() = default;
    CellList(const Particles& particles, double cellSize) { build(particles, cellSize); }

    // Sorts the particles into cells of side `cellSize` (at least the largest
    // radius that will be searched).
    void build(const Particles& particles, double cellSize);

    // Calls visit(j) for every particle j within `radius` (<= cellSize) of
    // (x, y, z), in ascending order of cell, then index.
    template <class Visit>
    void forEachNear(double x, double y, double z, double radius, Visit visit) const;

  private:
    long cellOf(double coordinate, int axis) const;

    const Particles* particles_ = nullptr;
    double cellSize_ = 1;
    double origin_[3] = {0, 0, 0};
    long cells_[3] = {1, 1, 1};
    std::vector<std::uint32_t> key_;        // cell of each particle
    std::vector<std::uint32_t> cellStart_;  // particles of cell c: sorted_[cellStart_[c] .. cellStart_[c+1])
    std::vector<std::uint32_t> sorted_;     // particle indices by cell
};

template <class Visit>
void CellList::forEachNear(double x, double y, double z, double radius, Visit visit) const {
    const Particles& s = *particles_;
    const double r2 = radius * radius;
    const long c[3] = {cellOf(x, 0), cellOf(y, 1), cellOf(z, 2)};
    const long reachZ = s.dimensions == 3 ? 1 : 0;
    for (long ix = std::max(c[0] - 1, 0L); ix <= std::min(c[0] + 1, cells_[0] - 1); ++ix)
        for (long iy = std::max(c[1] - 1, 0L); iy <= std::min(c[1] + 1, cells_[1] - 1); ++iy)
            for (long iz = std::max(c[2] - reachZ, 0L); iz <= std::min(c[2] + reachZ, cells_[2] - 1); ++iz) {
                const std::size_t cell = (ix * cells_[1] + iy) * cells_[2] + iz;
                for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
                    const std::uint32_t j = sorted_[k];
                    const double dx = s.x[j] - x, dy = s.y[j] - y, dz = s.z[j] - z;
                    if (dx * dx + dy * dy + dz * dz <= r2) visit(j);
                }
            }
}

}  // namespace mps
