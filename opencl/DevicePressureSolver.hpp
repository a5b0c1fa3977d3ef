#pragma once
// CG and BiCGSTAB with Jacobi or multigrid (DeviceMultigrid.hpp) on the device (linalg.cl; the matrix as
// DevicePressureOperator.hpp has it, CSR or matrix-free), the algorithms of
// the cpu reference's Eigen solvers: the scalars stay on the device and the
// host reads back one small block per iteration, the residual, to decide
// when to stop. Residuals are |b - A x| / |b| as on the cpu; the final one is
// recomputed from b - A x, not taken from the recurrence. The matrix is in
// Real; the solver's vectors are in Acc (double where the device has it).
// On CPU devices (PARTIAL_PER_ITEM) each reduction and the updates that wait
// for it are one launch by one work-item: two launches an iteration for CG,
// four for BiCGSTAB, against five and eight on GPUs. With multigrid each
// z = M^-1 r is a V-cycle after the update that made r, as on GPUs (on CPU
// devices CG's update splits in two around it: three launches and the cycle).
// CG with Jacobi on a system of at most oneLaunchRows_ rows can be one launch
// of one work-group for the whole solve (cgOneGroup), a benchmark switch:
// measured slower than the launches on a GPU so far.

#include <cmath>
#include <optional>
#include <vector>

#include "DeviceMultigrid.hpp"
#include "DevicePressureOperator.hpp"
#include "DeviceProgram.hpp"
#include "PinnedHostArray.hpp"
#include "ProgramOptions.hpp"
#include "case/MpsSolution.hpp"
#include "mps/StepReport.hpp"
#include "programs/SolverSlots.h"

namespace mps {

template <class Real, class Acc>
class DevicePressureSolver {
  public:
    using Operator = DevicePressureOperator<Real>;

    DevicePressureSolver(DeviceProgram& program, const PressureSolverSettings& settings, std::size_t n)
        : program_(program),
          settings_(settings),
          n_(n),
          groups_(program.partialsFor(n)),
          fused_(program.partialPerItem),
          oneLaunchRows_(countFromEnvironment("CLMPS_ONE_LAUNCH_ROWS", 0)),
          earlyWaits_(countFromEnvironment("CLMPS_EARLY_WAITS", 2)) {
        for (cl::Buffer* b :
             {&x_, &b_, &r_, &r0_, &p_, &q_, &s_, &t_, &y_[0], &y_[1], &z_, &inverseDiagonal_})
            *b = program.buffer<Acc>(n);
        partial_ = program.buffer<Acc>(2 * groups_);
        scalars_ = program.buffer<Acc>(S_COUNT);
    }

    // After particles were taken out: the first `n` rows of the same vectors.
    void shrinkTo(std::size_t n) {
        n_ = std::min(n_, n);
        groups_ = program_.partialsFor(n_);
        if (multigrid_) multigrid_->shrinkTo(n_);
    }

    // `xOut` holds the initial guess and receives the solution.
    PressureSolveReport solve(const Operator& A, const cl::Buffer& bIn, cl::Buffer& xOut) {
        const cl_int n = static_cast<cl_int>(n_);
        program_.run("toSolver", n_, n, bIn, b_);
        program_.run("toSolver", n_, n, xOut, x_);
        const PressureSolveReport report = iterate(A, b_, x_);
        program_.run("fromSolver", n_, n, x_, xOut);
        return report;
    }

    std::optional<std::size_t> multigridOneLaunchCells;  // for a test: DeviceMultigrid::oneLaunchCells

  private:
    PressureSolveReport iterate(const Operator& A, const cl::Buffer& b, cl::Buffer& x) {
        PressureSolveReport report;
        report.solved = true;
        const cl_int n = static_cast<cl_int>(n_);
        program_.run("jacobiInverse", n_, n, A.csr.diagonalAt, A.csr.value,
                     static_cast<cl_int>(settings_.preconditioner != "none"), inverseDiagonal_);
        if (settings_.preconditioner == "multigrid") {
            if (!multigrid_) {
                multigrid_.emplace(program_, settings_.multigrid, n_, A.rowCells, A.dimensions);
                if (multigridOneLaunchCells) multigrid_->oneLaunchCells = *multigridOneLaunchCells;
            }
            multigrid_->setup(A, inverseDiagonal_);
        }
        report.initialResidual = trueResidual(A, b, x);
        const double target = std::max(settings_.tolerance, settings_.relTol * report.initialResidual);
        if (!(report.initialResidual > target)) {
            report.finalResidual = report.initialResidual;
            report.converged = std::isfinite(report.initialResidual);
            return report;
        }
        const double stop = target * target * (bb_ > 0 ? bb_ : 1.0);  // on r.r
        const bool cg = settings_.solver == "CG";
        // (Not where the stop underflows in Acc, float without fp64: the host's loop compares in double.)
        if (cg && !multigrid_ && !A.matrixFree && n_ <= oneLaunchRows_ && static_cast<Acc>(stop) > 0) {
            program_.runInGroupsOf(program_.oneGroup, "cgOneGroup", program_.oneGroup, n, A.csr.rowStart,
                                   A.csr.column, A.csr.value, inverseDiagonal_, static_cast<Acc>(stop),
                                   static_cast<cl_int>(settings_.maxIter), x, r_, z_, p_, q_, scalars_);
            report.finalResidual = trueResidual(A, b, x);  // its read brings the iterations too
            report.iterations = static_cast<int>(scalarsRead_[S_ITERATIONS]);
            report.converged = report.finalResidual <= 1.5 * target;
            return report;
        }
        if (cg) {
            if (multigrid_) {
                multigrid_->apply(A, r_, z_);
                program_.run("residualDots", n_, n, r_, z_, partial_);
            } else
                program_.run("precondition", n_, n, r_, inverseDiagonal_, z_, partial_);
            reduce(OP_CG_START);
            program_.run("copyVector", n_, n, z_, p_);
        } else {
            program_.run("copyVector", n_, n, r_, r0_);
            program_.fill(p_, Acc(0), n_);
            program_.fill(q_, Acc(0), n_);  // v
            program_.run("bicgDirection", n_, n, scalars_, r_, q_, inverseDiagonal_, zScale(), p_,
                         y_[0]);  // beta = 0: p = r
            if (multigrid_) multigrid_->apply(A, p_, y_[0], true);
        }
        // The residuals (r.r) read so far: of the last iteration read and of the one before it (the start's first).
        double lastRead = static_cast<double>(scalarsRead_[S_RR]), beforeLastRead = 0;
        std::size_t earlyWaits = 0;
        for (int it = 1; it <= settings_.maxIter; ++it) {
            // The residual comes back one iteration behind (below), so the loop runs one iteration past
            // convergence: a whole iteration, 6 % of the seed tank's step. Where the last two residuals read
            // predict (at their rate) that the iteration in flight has converged, the host waits for it before it
            // sends the next: the device then idles for one read instead of running that iteration. At most twice
            // a solve (earlyWaits_), so that a residual that stalls near the stop costs no more than two reads.
            if (it > 2 && earlyWaits < earlyWaits_ && beforeLastRead > 0 &&
                lastRead * (lastRead / beforeLastRead) <= stop) {
                ++earlyWaits;
                const int inFlight = (it - 1) % 2;
                read_[inFlight].wait();
                const double rr = static_cast<double>(residual_[inFlight]);
                if (!(rr > stop)) {  // converged, or not finite
                    report.iterations = it - 1;
                    break;
                }
            }
            // BiCGSTAB's y alternates between two buffers: the direction for
            // the next iteration is made at the end of this one, and an
            // iteration taken back needs its own y.
            cl::Buffer& y = y_[(it - 1) % 2];
            cl::Buffer& yNext = y_[it % 2];
            if (cg)
                cgIteration(A, x);
            else
                bicgIteration(A, x, y, yNext);
            report.iterations = it;
            // The residual of this iteration comes back while the next one runs:
            // the device does not wait for the host (but where the wait above
            // takes it), at the cost of one iteration past convergence.
            const int slot = it % 2;
            program_.queue.enqueueReadBuffer(scalars_, CL_FALSE, S_RR * sizeof(Acc), sizeof(Acc),
                                             residual_.data() + slot, nullptr, &read_[slot]);
            if (it > 1) {
                read_[1 - slot].wait();
                beforeLastRead = lastRead;
                lastRead = static_cast<double>(residual_[1 - slot]);
                if (!(lastRead > stop)) {  // converged, or not finite
                    // CG's extra iteration only lowers the error; BiCGSTAB's can raise it: take it back.
                    if (!cg) program_.run("bicgUndo", n_, n, scalars_, y, z_, x);
                    report.iterations = it - (cg ? 0 : 1);
                    break;
                }
            }
            if (it == settings_.maxIter) read_[slot].wait();
        }
        program_.queue.finish();
        report.finalResidual = trueResidual(A, b, x);
        report.converged = report.finalResidual <= 1.5 * target;
        return report;
    }

    // x += alpha p, r -= alpha q, z = M^-1 r, p = z + beta p, the scalars on the way.
    void cgIteration(const Operator& A, cl::Buffer& x) {
        const cl_int n = static_cast<cl_int>(n_);
        multiply(A, p_, q_, p_);
        if (fused_ && !multigrid_) {
            program_.run("cgUpdateDirection", 1, n, static_cast<cl_int>(groups_), partial_, scalars_, q_,
                         inverseDiagonal_, x, r_, z_, p_);
            return;
        }
        if (fused_) {
            program_.run("cgAlphaUpdate", 1, n, static_cast<cl_int>(groups_), partial_, scalars_, p_, q_,
                         inverseDiagonal_, zScale(), x, r_, z_);
            multigrid_->apply(A, r_, z_, true);
            program_.run("cgBetaDirection", 1, n, scalars_, r_, z_, p_);
            return;
        }
        reduce(OP_CG_ALPHA);
        program_.run("cgUpdate", n_, n, scalars_, p_, q_, inverseDiagonal_, zScale(), x, r_, z_, partial_);
        if (multigrid_) {  // z = M^-1 r from the first sweep cgUpdate made, and the sums r.z, r.r of it
            multigrid_->apply(A, r_, z_, true);
            program_.run("residualDots", n_, n, r_, z_, partial_);
        }
        reduce(OP_CG_BETA);
        program_.run("cgDirection", n_, n, scalars_, z_, p_);
    }

    // v = A y, s = r - alpha v, z = M^-1 s, t = A z, x += alpha y + omega z,
    // r = s - omega t, and the next direction p and yNext = M^-1 p.
    void bicgIteration(const Operator& A, cl::Buffer& x, const cl::Buffer& y, cl::Buffer& yNext) {
        const cl_int n = static_cast<cl_int>(n_), groups = static_cast<cl_int>(groups_);
        multiply(A, y, q_, r0_);
        if (fused_)
            program_.run("bicgAlphaHalfStep", 1, n, groups, partial_, scalars_, r_, q_, inverseDiagonal_,
                         zScale(), s_, z_);
        else {
            reduce(OP_BICG_ALPHA);
            program_.run("bicgHalfStep", n_, n, scalars_, r_, q_, inverseDiagonal_, zScale(), s_, z_);
        }
        if (multigrid_) multigrid_->apply(A, s_, z_, true);
        multiply(A, z_, t_, s_);
        if (fused_) {
            program_.run("bicgUpdateDirection", 1, n, groups, partial_, scalars_, y, z_, s_, t_, r0_, q_,
                         inverseDiagonal_, zScale(), x, r_, p_, yNext);
            if (multigrid_) multigrid_->apply(A, p_, yNext, true);
            return;
        }
        reduce(OP_BICG_OMEGA);
        program_.run("bicgUpdate", n_, n, scalars_, y, z_, s_, t_, r0_, x, r_, partial_);
        reduce(OP_BICG_RHO);
        program_.run("bicgDirection", n_, n, scalars_, r_, q_, inverseDiagonal_, zScale(), p_, yNext);
        if (multigrid_) multigrid_->apply(A, p_, yNext, true);
    }

    // The factor of D^-1 in the updates' z: 1 for Jacobi's M^-1, omega for the multigrid cycle's first sweep.
    Acc zScale() const { return static_cast<Acc>(multigrid_ ? settings_.multigrid.omega : 1.0); }

    void reduce(int operation) {
        program_.run("reduceScalars", program_.workGroup, static_cast<cl_int>(groups_), partial_,
                     static_cast<cl_int>(operation), scalars_);
    }

    // out = A in; partials a.out and out.out.
    void multiply(const Operator& A, const cl::Buffer& in, cl::Buffer& out, const cl::Buffer& a) {
        runOnMatrix(program_, n_, "multiply", "multiplyMatrixFree", A, in, out, a, partial_);
    }

    // r = b - A x; returns |r| / |b| and starts the scalars.
    double trueResidual(const Operator& A, const cl::Buffer& b, const cl::Buffer& x) {
        runOnMatrix(program_, n_, "residual", "residualMatrixFree", A, x, b, r_, partial_);
        reduce(OP_RESIDUAL);
        scalarsRead_ = program_.read<Acc>(scalars_, S_COUNT);
        bb_ = static_cast<double>(scalarsRead_[S_BB]);
        const double rr = static_cast<double>(scalarsRead_[S_RR]);
        return bb_ > 0 ? std::sqrt(rr / bb_) : std::sqrt(rr);
    }

    DeviceProgram& program_;
    PressureSolverSettings settings_;
    std::size_t n_, groups_;
    bool fused_;  // CPU devices: each reduction shares a launch with the updates that wait for it (linalg.cl)
    // CG with Jacobi (or none) on at most this many rows runs in one launch (cgOneGroup). 0 by default: on an
    // H200 its 256 work-items took 1.5-2.2 times as long as the launches per iteration (hydrostaticTank2D
    // 2.78 against 1.83 ms a solve, freeSloshing2D 12.0 against 5.2; RESULTS.md, 2026-12-24, evening), and a
    // CPU device runs a work-group on one core. CLMPS_ONE_LAUNCH_ROWS sets it, for the benchmarks and the tests.
    const std::size_t oneLaunchRows_;
    // The waits for a residual foretold to have converged, at most, a solve (the loop in solve). 2 by default;
    // CLMPS_EARLY_WAITS=0 keeps the residual one iteration behind throughout, for the benchmarks.
    const std::size_t earlyWaits_;
    double bb_ = 0;
    std::vector<Acc> scalarsRead_;  // the scalars as trueResidual last read them
    cl::Buffer x_, b_, r_, r0_, p_, q_, s_, t_, y_[2], z_, inverseDiagonal_, partial_, scalars_;
    PinnedHostArray<Acc> residual_{program_.context, program_.queue, 2};  // r.r of the last two iterations,
                                                                          // read back without waiting
    cl::Event read_[2];
    std::optional<DeviceMultigrid<Real, Acc>> multigrid_;  // preconditioner multigrid, made at the first solve
};

}  // namespace mps
