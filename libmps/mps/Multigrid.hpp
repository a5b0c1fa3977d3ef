#pragma once
// The multigrid preconditioner of the pressure equation (`preconditioner
// multigrid;`, settings in MultigridSettings): unsmoothed aggregation on the
// cells of the largest radius (formulas/Multigrid.h), built from the
// assembled matrix at every step. Level 0 is the particles' rows; level 1
// sums the rows of the equation (not the Dirichlet ones) by the cell of their
// particle; each coarser level merges 2^D cells, until one cell is left or
// maxLevels is reached. Coarse operators are Galerkin's, A_l+1 = P^T A_l P
// with P piecewise constant, and a 3^D stencil per cell. One V-cycle applies
// it: weighted Jacobi sweeps from zero, the residual down, the cycle below,
// the correction up scaled by coarseCorrection (piecewise-constant
// prolongation undershoots smooth errors; Blaheta 1986, Notay 2010 scale it by
// 1.5-2), the same sweeps again; on the coarsest level 2 x sweeps sweeps.
// With `cycle coarseFirst` the particles' level turns this round: the
// correction from the residual r itself, the sweeps, the correction again
// (the cells' levels as before). It is as symmetric, and on the device its
// residuals come without a product by A: after a correction the residual is
// t - c A P e, and the one restricted after the sweeps, P^T (t - A s) for
// the sweep s = omega D^-1 t, is P^T t - (A P)^T s (A symmetric).
// Each part is the same linear map every time and the cycle is symmetric,
// so CG can take it. The device runs the same cycle
// (the OpenCL backend's DeviceMultigrid).

#include <array>
#include <vector>

#include "case/MpsSolution.hpp"
#include "mps/CellAggregates.hpp"
#include "mps/PressureSystem.hpp"

namespace mps {

class Multigrid {
  public:
    void setup(const PressureSystem& system, const CellAggregates& aggregates, const MultigridSettings& settings);
    // z = M^-1 r, one V-cycle.
    void apply(const double* r, double* z) const;
    int levels() const { return static_cast<int>(levels_.size()) + 1; }

  private:
    struct Level {
        std::array<int, 3> cells;
        std::vector<double> stencil;  // cells x 3^D
        std::vector<double> inverseDiagonal;
        mutable std::vector<double> r, e, t;
        int count() const { return cells[0] * cells[1] * cells[2]; }
    };
    void cycle(std::size_t l) const;
    void residualOfCells(const Level& L, const std::vector<double>& x, const std::vector<double>& b,
                         std::vector<double>& t) const;
    void residualOfRows(const double* z, const double* r, std::vector<double>& t) const;

    const PressureSystem* system_ = nullptr;
    MultigridSettings settings_;
    int dimensions_ = 2, stencil_ = 9;
    std::vector<int> aggregateOf_;
    std::vector<double> inverseDiagonal_;
    mutable std::vector<double> t_;
    std::vector<Level> levels_;  // level 1 first
};

}  // namespace mps
