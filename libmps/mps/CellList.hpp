#pragma once
// Serial cell-list neighbour search for the CPU reference: particles sorted
// by the cell (of side `cellSize`) they lie in; neighbours are found in the
// 3^D cells around a point.

#include <cstdint>
#include <vector>

#include "particles/Particles.hpp"

namespace mps {

class CellList {
public:
    CellList(const Particles& particles, double cellSize);

    // Calls visit(j) for every particle j within `radius` (<= cellSize) of
    // (x, y, z), j in ascending order of cell then index.
    template <class Visit>
    void forEachNear(double x, double y, double z, double radius, Visit visit) const;

private:
    std::int64_t key(long ix, long iy, long iz) const { return (ix * ny_ + iy) * nz_ + iz; }
    long cellOf(double coordinate, int axis) const;

    const Particles& particles_;
    double cellSize_;
    double origin_[3] = {0, 0, 0};
    long nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::int64_t> sortedKeys_;
    std::vector<std::uint32_t> sortedIndex_;
};

template <class Visit>
void CellList::forEachNear(double x, double y, double z, double radius, Visit visit) const {
    const double r2 = radius * radius;
    const long cx = cellOf(x, 0), cy = cellOf(y, 1), cz = cellOf(z, 2);
    const long dz = particles_.dimensions == 3 ? 1 : 0;
    for (long ix = cx - 1; ix <= cx + 1; ++ix)
        for (long iy = cy - 1; iy <= cy + 1; ++iy)
            for (long iz = cz - dz; iz <= cz + dz; ++iz) {
                if (ix < 0 || iy < 0 || iz < 0 || ix >= nx_ || iy >= ny_ || iz >= nz_) continue;
                const std::int64_t k = key(ix, iy, iz);
                auto lo = std::lower_bound(sortedKeys_.begin(), sortedKeys_.end(), k);
                for (auto it = lo; it != sortedKeys_.end() && *it == k; ++it) {
                    std::uint32_t j = sortedIndex_[it - sortedKeys_.begin()];
                    double ddx = particles_.x[j] - x, ddy = particles_.y[j] - y, ddz = particles_.z[j] - z;
                    if (ddx * ddx + ddy * ddy + ddz * ddz <= r2) visit(j);
                }
            }
}

}  // namespace mps
