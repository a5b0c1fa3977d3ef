#pragma once
// For every particle, the particles within a radius of it (itself excluded),
// in compressed rows; built from a CellList, so each row is in cell order.
// The CPU reference builds it twice a step (at the start and after the
// predictor) and every model loops over it, filtering by its own radius.

#include <cstdint>
#include <vector>

#include "mps/CellList.hpp"

namespace mps {

class NeighbourList {
  public:
    void build(const CellList& cells, const Particles& particles, double radius);

    std::size_t size() const { return rowStart_.empty() ? 0 : rowStart_.size() - 1; }
    const std::uint32_t* begin(std::size_t i) const { return index_.data() + rowStart_[i]; }
    const std::uint32_t* end(std::size_t i) const { return index_.data() + rowStart_[i + 1]; }
    std::size_t entries() const { return index_.size(); }

  private:
    std::vector<std::size_t> rowStart_;
    std::vector<std::uint32_t> index_;
};

}  // namespace mps
