#pragma once
// Solves the pressure system with the solver of system/mpsSolution: Eigen's
// BiCGSTAB or CG (preconditioner none, Jacobi or multigrid), or SuiteSparse CHOLMOD
// (`direct`, the exact reference; A is symmetric positive definite).
// Residuals are |b - A p| / |b|; the iteration stops at
// max(tolerance, relTol * initial residual). The previous pressure is the
// initial guess.

#include <memory>
#include <vector>

#include "case/MpsSolution.hpp"
#include "mps/Multigrid.hpp"
#include "mps/PressureSystem.hpp"
#include "mps/StepReport.hpp"

namespace mps {

class PressureSolver {
  public:
    explicit PressureSolver(const PressureSolverSettings& settings);
    ~PressureSolver();

    // `p` holds the initial guess and receives the solution. `aggregates`: the rows' cells, for multigrid.
    PressureSolveReport solve(const PressureSystem& system, std::vector<double>& p,
                              const CellAggregates* aggregates = nullptr);

  private:
    struct Work;
    PressureSolverSettings settings_;
    std::unique_ptr<Work> work_;
};

// |b - A x| / |b| (|b - A x| where b = 0).
double relativeResidual(const PressureSystem& system, const std::vector<double>& x);

}  // namespace mps
