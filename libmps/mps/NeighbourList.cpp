#include "NeighbourList.hpp"

namespace mps {

void NeighbourList::build(const CellList& cells, const Particles& s, double radius) {
    const std::size_t n = s.size();
    rowStart_.resize(n + 1);
    index_.clear();  // keeps its capacity: no allocation once the run has settled
    rowStart_[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        cells.forEachNear(s.x[i], s.y[i], s.z[i], radius, [&](std::uint32_t j) {
            if (j != i) index_.push_back(j);
        });
        rowStart_[i + 1] = index_.size();
    }
}

}  // namespace mps
