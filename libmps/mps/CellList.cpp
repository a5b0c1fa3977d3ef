#include "CellList.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mps {

CellList::CellList(const Particles& particles, double cellSize) : particles_(particles), cellSize_(cellSize) {
    const std::size_t n = particles.size();
    const std::vector<double>* coords[3] = {&particles.x, &particles.y, &particles.z};
    long* counts[3] = {&nx_, &ny_, &nz_};
    for (int k = 0; k < 3; ++k) {
        double lo = 0, hi = 0;
        if (n > 0) {
            auto mm = std::minmax_element(coords[k]->begin(), coords[k]->end());
            lo = *mm.first;
            hi = *mm.second;
        }
        origin_[k] = lo;
        *counts[k] = static_cast<long>(std::floor((hi - lo) / cellSize)) + 1;
    }
    std::vector<std::int64_t> keys(n);
    for (std::size_t i = 0; i < n; ++i)
        keys[i] = key(cellOf(particles.x[i], 0), cellOf(particles.y[i], 1), cellOf(particles.z[i], 2));
    sortedIndex_.resize(n);
    std::iota(sortedIndex_.begin(), sortedIndex_.end(), 0u);
    std::stable_sort(sortedIndex_.begin(), sortedIndex_.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    sortedKeys_.resize(n);
    for (std::size_t i = 0; i < n; ++i) sortedKeys_[i] = keys[sortedIndex_[i]];
}

long CellList::cellOf(double coordinate, int axis) const {
    long c = static_cast<long>(std::floor((coordinate - origin_[axis]) / cellSize_));
    const long limit[3] = {nx_, ny_, nz_};
    return std::clamp(c, 0L, limit[axis] - 1);
}

}  // namespace mps
