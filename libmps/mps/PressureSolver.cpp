#include "PressureSolver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#ifdef MPS_WITH_SUITESPARSE
#include <Eigen/CholmodSupport>
#endif

namespace mps {

namespace {

using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
using ColMajorMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// The system's CSR arrays seen as an Eigen matrix, without a copy.
Eigen::Map<const RowMajorMatrix> matrixOf(const PressureSystem& s) {
    const int n = static_cast<int>(s.rows());
    return {n, n, static_cast<int>(s.value.size()), s.rowStart.data(), s.column.data(), s.value.data()};
}

// Multigrid (Multigrid.hpp) as an Eigen preconditioner: set up from the system and its aggregates before the
// solve, so that what Eigen hands it (the matrix) is not needed.
class MultigridPreconditioner {
  public:
    using StorageIndex = int;
    enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };
    MultigridPreconditioner() = default;
    template <class Matrix>
    explicit MultigridPreconditioner(const Matrix&) {}
    template <class Matrix>
    MultigridPreconditioner& analyzePattern(const Matrix&) { return *this; }
    template <class Matrix>
    MultigridPreconditioner& factorize(const Matrix&) { return *this; }
    template <class Matrix>
    MultigridPreconditioner& compute(const Matrix&) { return *this; }
    template <class Rhs>
    Eigen::VectorXd solve(const Rhs& b) const {
        const Eigen::VectorXd r = b;
        Eigen::VectorXd z(r.size());
        multigrid->apply(r.data(), z.data());
        return z;
    }
    Eigen::ComputationInfo info() const { return Eigen::Success; }
    const Multigrid* multigrid = nullptr;
};

}  // namespace

struct PressureSolver::Work {
    Eigen::VectorXd x;
    Multigrid multigrid;
};

PressureSolver::PressureSolver(const PressureSolverSettings& settings)
    : settings_(settings), work_(std::make_unique<Work>()) {
#ifndef MPS_WITH_SUITESPARSE
    if (settings.solver == "direct")
        throw std::runtime_error("solver 'direct' needs clMPS built with MPS_WITH_SUITESPARSE");
#endif
}

PressureSolver::~PressureSolver() = default;

double relativeResidual(const PressureSystem& system, const std::vector<double>& x) {
    double r2 = 0, b2 = 0;
    for (std::size_t i = 0; i < system.rows(); ++i) {
        double ax = 0;
        for (int e = system.rowStart[i]; e < system.rowStart[i + 1]; ++e)
            ax += system.value[e] * x[system.column[e]];
        const double r = system.rhs[i] - ax;
        r2 += r * r;
        b2 += system.rhs[i] * system.rhs[i];
    }
    return b2 > 0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
}

namespace {

template <class Solver>
void iterate(Solver& solver, const PressureSystem& system, const PressureSolverSettings& settings,
             double target, Eigen::VectorXd& x, const Multigrid* multigrid = nullptr) {
    solver.setTolerance(target);
    solver.setMaxIterations(settings.maxIter);
    solver.compute(matrixOf(system));
    if constexpr (std::is_same_v<typename Solver::Preconditioner, MultigridPreconditioner>)
        solver.preconditioner().multigrid = multigrid;
    const Eigen::Map<const Eigen::VectorXd> b(system.rhs.data(), static_cast<Eigen::Index>(system.rows()));
    x = solver.solveWithGuess(b, x);
}

}  // namespace

PressureSolveReport PressureSolver::solve(const PressureSystem& system, std::vector<double>& p,
                                          const CellAggregates* aggregates) {
    PressureSolveReport report;
    report.solved = true;
    const Eigen::Index n = static_cast<Eigen::Index>(system.rows());
    for (std::size_t i = 0; i < system.rows(); ++i)
        if (!system.inEquation[i]) p[i] = system.rhs[i];  // the guess is exact on Dirichlet rows
    report.initialResidual = relativeResidual(system, p);
    const double target = std::max(settings_.tolerance, settings_.relTol * report.initialResidual);
    if (report.initialResidual <= target) {
        report.finalResidual = report.initialResidual;
        return report;
    }
    Eigen::VectorXd& x = work_->x;
    x = Eigen::Map<const Eigen::VectorXd>(p.data(), n);
    const bool jacobi = settings_.preconditioner == "Jacobi";
    const bool multigrid = settings_.preconditioner == "multigrid" && settings_.solver != "direct";
    if (multigrid) {
        if (!aggregates) throw std::logic_error("the multigrid preconditioner needs the rows' cells");
        work_->multigrid.setup(system, *aggregates, settings_.multigrid);
    }
    const Multigrid* mg = &work_->multigrid;
    if (settings_.solver == "direct") {
#ifdef MPS_WITH_SUITESPARSE
        // Symmetric: the CSR arrays read as compressed columns are A itself.
        const Eigen::Map<const ColMajorMatrix> A(
            static_cast<int>(n), static_cast<int>(n), static_cast<int>(system.value.size()),
            system.rowStart.data(), system.column.data(), system.value.data());
        Eigen::CholmodSupernodalLLT<ColMajorMatrix> cholesky;
        cholesky.compute(A);
        if (cholesky.info() != Eigen::Success)
            throw std::runtime_error(
                "CHOLMOD could not factorise the pressure matrix (not positive definite)");
        x = cholesky.solve(Eigen::Map<const Eigen::VectorXd>(system.rhs.data(), n));
        report.iterations = 1;
#endif
    } else if (settings_.solver == "CG") {
        if (multigrid) {
            Eigen::ConjugateGradient<RowMajorMatrix, Eigen::Lower | Eigen::Upper, MultigridPreconditioner> cg;
            iterate(cg, system, settings_, target, x, mg);
            report.iterations = static_cast<int>(cg.iterations());
        } else if (jacobi) {
            Eigen::ConjugateGradient<RowMajorMatrix, Eigen::Lower | Eigen::Upper,
                                     Eigen::DiagonalPreconditioner<double>>
                cg;
            iterate(cg, system, settings_, target, x);
            report.iterations = static_cast<int>(cg.iterations());
        } else {
            Eigen::ConjugateGradient<RowMajorMatrix, Eigen::Lower | Eigen::Upper,
                                     Eigen::IdentityPreconditioner>
                cg;
            iterate(cg, system, settings_, target, x);
            report.iterations = static_cast<int>(cg.iterations());
        }
    } else {
        if (multigrid) {
            Eigen::BiCGSTAB<RowMajorMatrix, MultigridPreconditioner> bicgstab;
            iterate(bicgstab, system, settings_, target, x, mg);
            report.iterations = static_cast<int>(bicgstab.iterations());
        } else if (jacobi) {
            Eigen::BiCGSTAB<RowMajorMatrix, Eigen::DiagonalPreconditioner<double>> bicgstab;
            iterate(bicgstab, system, settings_, target, x);
            report.iterations = static_cast<int>(bicgstab.iterations());
        } else {
            Eigen::BiCGSTAB<RowMajorMatrix, Eigen::IdentityPreconditioner> bicgstab;
            iterate(bicgstab, system, settings_, target, x);
            report.iterations = static_cast<int>(bicgstab.iterations());
        }
    }
    std::copy(x.data(), x.data() + n, p.begin());
    report.finalResidual = relativeResidual(system, p);
    // Eigen stops on its own recurrence of the residual; allow for its rounding.
    report.converged = report.finalResidual <= target * 1.5 || settings_.solver == "direct";
    return report;
}

}  // namespace mps
