#include "CellAggregates.hpp"

#include <cmath>

#include "formulas/Multigrid.h"

namespace mps {

namespace {

// As the device's grid.cl: below the box, or not finite, is cell 0; above it the last.
int cellCoordinate(double c, double origin, double cellSize, int n) {
    const double f = std::floor((c - origin) / cellSize);
    if (!(f >= 0)) return 0;
    return f < n ? static_cast<int>(f) : n - 1;
}

}  // namespace

std::array<double, 3> cellsAcross(const Vector3& boxMin, const Vector3& boxMax, double cellSize, int dimensions) {
    std::array<double, 3> n{1, 1, 1};
    for (int d = 0; d < dimensions; ++d) n[d] = std::floor((boxMax[d] - boxMin[d]) / cellSize) + 1;
    return n;
}

CellAggregates aggregateRows(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<double>& z, const std::vector<std::int32_t>& inEquation,
                             const Vector3& boxMin, const Vector3& boxMax, double cellSize, int dimensions) {
    CellAggregates a;
    a.dimensions = dimensions;
    const std::array<double, 3> across = cellsAcross(boxMin, boxMax, cellSize, dimensions);
    for (int d = 0; d < 3; ++d) a.cells[d] = static_cast<int>(across[d]);
    a.ofRow.resize(x.size());
    const std::vector<double>* position[3] = {&x, &y, &z};
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!inEquation[i]) {
            a.ofRow[i] = -1;
            continue;
        }
        int c[3] = {0, 0, 0};
        for (int d = 0; d < dimensions; ++d)
            c[d] = cellCoordinate((*position[d])[i], boxMin[d], cellSize, a.cells[d]);
        a.ofRow[i] = mps_cell_at(c[0], c[1], c[2], a.cells[1], a.cells[2]);
    }
    return a;
}

}  // namespace mps
