#pragma once
// The rows of the pressure equation grouped by the cell of their particle: level 1 of the multigrid
// preconditioner (Multigrid.hpp, formulas/Multigrid.h). The OpenCL backend makes the same groups on the device.

#include <array>
#include <cstdint>
#include <vector>

#include "Vector3.hpp"

namespace mps {

// The level-1 cell of every row: -1 for a row not in the equation.
struct CellAggregates {
    int dimensions = 2;
    std::array<int, 3> cells{1, 1, 1};  // of the level-1 grid
    std::vector<int> ofRow;
};

// The cells `cellSize` wide across the box along each axis (1 beyond `dimensions`), as a double so that a caller
// can check a count before it narrows it.
std::array<double, 3> cellsAcross(const Vector3& boxMin, const Vector3& boxMax, double cellSize, int dimensions);

// Cells `cellSize` wide from boxMin over the box (StepConstants' particlesMin, particlesMax: where the
// particles start, not the whole domain, which is mostly empty). A particle outside it joins the nearest cell:
// coordinates are clamped, which moves two particles' cells closer, never apart, so the stencils hold.
CellAggregates aggregateRows(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<double>& z, const std::vector<std::int32_t>& inEquation,
                             const Vector3& boxMin, const Vector3& boxMax, double cellSize, int dimensions);

}  // namespace mps
