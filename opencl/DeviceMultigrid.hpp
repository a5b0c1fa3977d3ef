#pragma once
// The multigrid preconditioner on the device (multigrid.cl): the V-cycle of
// the cpu's mps/Multigrid.hpp, set up from the assembled CSR at every
// solve and applied with launches only: nothing is read back. The rows of
// each level-1 cell are found by a counting sort of the rows by cell (the
// neighbour search's scatterToCells, then sortWithinCells on CPU devices and
// rankWithinCells on GPUs: the same order), so the aggregates
// need not be the neighbour grid's cells and a system given without
// particles (the solver's test entry) takes the same path.

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "DevicePressureOperator.hpp"
#include "DeviceProgram.hpp"
#include "DeviceScan.hpp"
#include "ProgramOptions.hpp"
#include "case/MpsSolution.hpp"
#include "dictionary/InputError.hpp"
#include "formulas/Multigrid.h"
#include "mps/CellAggregates.hpp"
#include "mps/StepConstants.hpp"

namespace mps {

// The cells of level 1 over the particles' box (as the cpu's aggregateRows), checked against the packing of
// multigrid.cl, 10 bits an axis: an InputError on the solver's settings, at the backend's start.
inline std::array<cl_int, 3> multigridCells(const StepConstants& k) {
    const std::array<double, 3> across = cellsAcross(
        k.particlesMin, k.particlesMax, mps_multigrid_cell_size(k.model.largestRadius()), k.dimensions);
    std::array<cl_int, 3> cells{1, 1, 1};
    for (int d = 0; d < k.dimensions; ++d) {
        const double n = across[d];
        if (!(n <= 1023))
            throw InputError(k.model.solver.where,
                             "preconditioner multigrid on OpenCL: the particles' box spans " + std::to_string(n) +
                                 " cells of the largest radius along axis " + std::to_string(d) +
                                 ", more than 1023; use preconditioner Jacobi, or larger radii");
        cells[d] = static_cast<cl_int>(n);
    }
    return cells;
}

template <class Real, class Acc>
class DeviceMultigrid {
  public:
    using Operator = DevicePressureOperator<Real>;

    DeviceMultigrid(DeviceProgram& program, const MultigridSettings& settings, std::size_t n,
                    const std::array<cl_int, 3>& cells, int dimensions)
        : oneLaunchCells(oneLaunchCellsFor(program)),
          program_(program),
          settings_(settings),
          n_(n),
          stencil_(mps_stencil_size(dimensions)) {
        for (cl_int c : cells)
            if (c > 1023) throw std::logic_error("multigrid cells past 1023 an axis (multigridCells checks them)");
        levels_.emplace_back();
        levels_.back().cells = cells;
        while (static_cast<int>(levels_.size()) + 1 < settings.maxLevels && levels_.back().count() > 1) {
            Level coarse = levels_.back();
            for (int d = 0; d < dimensions; ++d) coarse.cells[d] = mps_coarser_cells(coarse.cells[d]);
            levels_.push_back(coarse);
        }
        // The levels' cells packed one after the other, and their table for the one-launch cycle.
        std::vector<cl_int> table;
        std::size_t total = 0;
        for (Level& L : levels_) {
            L.offset = static_cast<cl_int>(total);
            total += L.count();
            table.insert(table.end(), {L.cells[0], L.cells[1], L.cells[2], L.offset});
        }
        stencils_ = program.buffer<Acc>(total * stencil_);
        for (cl::Buffer* b : {&inverseDiagonals_, &r_, &e_, &t_}) *b = program.buffer<Acc>(total);
        occupied_ = program.buffer<cl_int>(total);
        table_ = program.buffer<cl_int>(table.size());
        program.write(table_, table);
        const std::size_t cells1 = levels_.front().count();
        rowStencil_ = program.buffer<Acc>(n * stencil_);
        rowResidual_ = program.buffer<Acc>(n);
        if (settings.cycle == "coarseFirst") rowSweep_ = program.buffer<Acc>(n);
        partial_ = program.buffer<Acc>(2 * program.partialsFor(n));
        key_ = program.buffer<cl_int>(n);
        packed_ = program.buffer<cl_int>(n);
        order_ = program.buffer<cl_int>(n);
        if (!program.partialPerItem) sorted_ = program.buffer<cl_int>(n);  // rankWithinCells's
        identity_ = program.buffer<cl_int>(n);
        program.run("multigridIdentity", n, count(), identity_);
        perCell_ = program.buffer<cl_int>(cells1 + 2);  // one bin past the cells for the rows off the equation
        cellStart_ = program.buffer<cl_int>(cells1 + 2);
        fill_ = program.buffer<cl_int>(cells1 + 1);
    }

    int levels() const { return static_cast<int>(levels_.size()) + 1; }

    // After particles were taken out: the first `n` rows of the same buffers (the cells stay).
    void shrinkTo(std::size_t n) { n_ = std::min(n_, n); }

    // GPUs: the levels of at most this many cells take one launch for all of their cycle (a test sets 0, to run
    // the launches per level on a small system). 4,096 by default (16 times the work-group of 256; on an H200
    // 16,384 and 1,024 were slower, RESULTS.md); CLMPS_MULTIGRID_ONE_LAUNCH_CELLS sets another, for the
    // benchmarks: fewer launches a cycle against a longer single-group one.
    std::size_t oneLaunchCells;
    static std::size_t oneLaunchCellsFor(const DeviceProgram& program) {
        return countFromEnvironment("CLMPS_MULTIGRID_ONE_LAUNCH_CELLS", 16 * program.workGroup);
    }

    // The hierarchy of the matrix A; `inverseDiagonal` is A's, as Jacobi has it.
    void setup(const Operator& A, const cl::Buffer& inverseDiagonal) {
        inverseDiagonal_ = inverseDiagonal;
        rowCell_ = A.rowCell;
        const Level& first = levels_.front();
        const cl_int cells1 = static_cast<cl_int>(first.count());
        // Filled here, not cleared by the scan and the sort within cells as the neighbour grid's are: the bin of
        // the rows off the equation is past the cells the sort visits, and these cells are few.
        program_.fill(perCell_, cl_int(0), first.count() + 2);
        program_.fill(fill_, cl_int(0), first.count() + 1);
        program_.run("multigridCountRows", n_, count(), rowCell_, cells1, key_, perCell_);
        scan_.exclusive(program_, perCell_, cellStart_, first.count() + 2);
        program_.run("scatterToCells", n_, count(), key_, cellStart_, fill_, order_);
        if (program_.partialPerItem) {
            program_.run("sortWithinCells", first.count(), cells1, cellStart_, identity_, order_, fill_);
        } else {  // GPUs: the same order, a work-item a row (cells.cl)
            program_.run("rankWithinCells", n_, count(), cells1, key_, cellStart_, identity_, rowStencil_,
                         cl_int(0), order_, sorted_, fill_);  // by row (no coordinate: rowStencil_ is not read)
            std::swap(order_, sorted_);
        }
        program_.run("multigridPackCells", n_, count(), rowCell_, first.cells[1], first.cells[2], packed_);
        program_.run("multigridRowStencils", n_, count(), A.csr.rowStart, A.csr.column, A.csr.value, packed_,
                     rowStencil_);
        program_.run("multigridFirstStencils", first.count() * (program_.rowLanes == 1 ? 1 : program_.cellBlock),
                     cells1, count(), cellStart_, order_, rowStencil_, stencils_, inverseDiagonals_, occupied_);
        for (std::size_t l = 1; l < levels_.size(); ++l) {
            const Level &fine = levels_[l - 1], &coarse = levels_[l];
            program_.run("multigridCoarsen", coarse.count(), coarse.size(), fine.cells[0], fine.cells[1],
                         fine.cells[2], fine.offset, coarse.cells[1], coarse.cells[2], coarse.offset, stencils_,
                         inverseDiagonals_, occupied_);
        }
    }

    // z = M^-1 r, one V-cycle. `started`: z holds the first sweep, omega D^-1 r, already (the solver's
    // updates make it on their way).
    void apply(const Operator& A, const cl::Buffer& r, cl::Buffer& z, bool started = false) {
        if (settings_.cycle == "coarseFirst") return applyCoarseFirst(A, r, z);
        const Acc omega = static_cast<Acc>(settings_.omega), scale = static_cast<Acc>(settings_.coarseCorrection);
        const Level& first = levels_.front();
        if (!started) program_.run("multigridJacobiStart", n_, count(), cl_int(0), omega, inverseDiagonal_, r, z);
        for (int s = 1; s < settings_.sweeps; ++s) sweepRows(A, r, z);
        residualOfRows(A, r, z);
        program_.run("multigridRestrictRows", first.count(), first.size(), cellStart_, order_, rowResidual_, r_);
        const cl::Buffer& e = cycle(0);
        // The correction and the first sweep after it in one pass: the residual after the correction is
        // t - scale A P e, and the row stencils are A P, 3^D entries a row instead of the matrix's tens to hundreds.
        program_.run("multigridCorrectRows", n_, count(), packed_, first.cells[0], first.cells[1], first.cells[2],
                     scale, e, rowStencil_, omega, inverseDiagonal_, rowResidual_, z);
        for (int s = 1; s < settings_.sweeps; ++s) sweepRows(A, r, z);
    }

  private:
    // cycle coarseFirst: the correction from r, the sweeps, the correction from the residual after them. With
    // one sweep its residuals come from A P (the row stencils) instead of products by A.
    void applyCoarseFirst(const Operator& A, const cl::Buffer& r, cl::Buffer& z) {
        const Acc omega = static_cast<Acc>(settings_.omega), scale = static_cast<Acc>(settings_.coarseCorrection);
        const Level& first = levels_.front();
        program_.run("multigridRestrictRows", first.count(), first.size(), cellStart_, order_, r, r_);
        const cl::Buffer& e = cycle(0);
        program_.run("multigridCoarseFirstRows", n_, count(), packed_, first.cells[0], first.cells[1],
                     first.cells[2], scale, e, rowStencil_, omega, inverseDiagonal_, r, rowResidual_, rowSweep_, z);
        if (settings_.sweeps == 1) {
            program_.run("multigridRestrictSwept", first.count() * program_.rowLanes, first.size(), first.cells[0],
                         first.cells[1], first.cells[2], cellStart_, order_, count(), rowStencil_, rowResidual_,
                         rowSweep_, r_);
        } else {
            for (int s = 1; s < settings_.sweeps; ++s) sweepRows(A, r, z);
            residualOfRows(A, r, z);
            program_.run("multigridRestrictRows", first.count(), first.size(), cellStart_, order_, rowResidual_,
                         r_);
        }
        const cl::Buffer& second = cycle(0);
        program_.run("multigridProlongRows", n_, count(), packed_, first.cells[1], first.cells[2], scale, second, z);
    }

    struct Level {
        std::array<cl_int, 3> cells;
        cl_int offset = 0;  // of its cells in the packed buffers
        std::size_t count() const { return static_cast<std::size_t>(cells[0]) * cells[1] * cells[2]; }
        cl_int size() const { return static_cast<cl_int>(count()); }
    };

    cl_int count() const { return static_cast<cl_int>(n_); }

    void residualOfRows(const Operator& A, const cl::Buffer& r, const cl::Buffer& z) {
        runOnMatrix(program_, n_, "residual", "residualMatrixFree", A, z, r, rowResidual_, partial_);
    }

    void sweepRows(const Operator& A, const cl::Buffer& r, cl::Buffer& z) {
        residualOfRows(A, r, z);
        program_.run("multigridJacobiAdd", n_, count(), cl_int(0), static_cast<Acc>(settings_.omega), inverseDiagonal_,
                     rowResidual_, z);
    }

    void residualOfCells(const Level& L) {
        program_.run("multigridCellResidual", L.count(), L.size(), L.cells[0], L.cells[1], L.cells[2], L.offset,
                     stencils_, e_, r_, t_);
    }

    void sweepCells(const Level& L) {
        residualOfCells(L);
        program_.run("multigridJacobiAdd", L.count(), L.size(), L.offset, static_cast<Acc>(settings_.omega),
                     inverseDiagonals_, t_, e_);
    }

    // Level l's e from its r; returns the buffer that holds it (at the level's offset). A launch per operation,
    // or per two or three where the cycle has one sweep (multigridStartResidual, multigridProlongSweep, whose e
    // ends in t_), while a level has more cells than oneLaunchCells (on CPU devices, none), then the rest of the
    // cycle in one (multigridCellCycle, of ONE_GROUP work-items).
    const cl::Buffer& cycle(std::size_t l) {
        const Level& L = levels_[l];
        const Acc omega = static_cast<Acc>(settings_.omega), scale = static_cast<Acc>(settings_.coarseCorrection);
        if (program_.partialPerItem || L.count() <= oneLaunchCells) {
            program_.runInGroupsOf(program_.oneGroup, "multigridCellCycle", program_.oneGroup,
                                   static_cast<cl_int>(l), static_cast<cl_int>(levels_.size()), table_, omega,
                                   scale, static_cast<cl_int>(settings_.sweeps), stencils_, occupied_,
                                   inverseDiagonals_, r_, e_, t_);
            return e_;
        }
        const bool last = l + 1 == levels_.size();
        if (settings_.sweeps == 1 && !last) {
            const Level& C = levels_[l + 1];
            program_.run("multigridStartResidual", L.count(), L.size(), L.cells[0], L.cells[1], L.cells[2],
                         L.offset, omega, stencils_, inverseDiagonals_, r_, e_, t_);
            program_.run("multigridRestrictCells", C.count(), C.size(), L.cells[0], L.cells[1], L.cells[2],
                         L.offset, C.cells[1], C.cells[2], C.offset, t_, r_);
            const cl::Buffer& coarse = cycle(l + 1);
            program_.run("multigridProlongSweep", L.count(), L.size(), L.cells[0], L.cells[1], L.cells[2], L.offset,
                         C.cells[1], C.cells[2], C.offset, scale, omega, stencils_, inverseDiagonals_, r_, e_, coarse,
                         t_);
            return t_;
        }
        program_.run("multigridJacobiStart", L.count(), L.size(), L.offset, omega, inverseDiagonals_, r_, e_);
        if (last) {
            for (int s = 1; s < 2 * settings_.sweeps; ++s) sweepCells(L);
            return e_;
        }
        for (int s = 1; s < settings_.sweeps; ++s) sweepCells(L);
        residualOfCells(L);
        const Level& C = levels_[l + 1];
        program_.run("multigridRestrictCells", C.count(), C.size(), L.cells[0], L.cells[1], L.cells[2], L.offset,
                     C.cells[1], C.cells[2], C.offset, t_, r_);
        cycle(l + 1);  // in e_: with more sweeps than one, no level takes the fused launches
        program_.run("multigridProlongCells", L.count(), L.size(), L.cells[1], L.cells[2], L.offset, C.cells[1],
                     C.cells[2], C.offset, scale, e_);
        for (int s = 0; s < settings_.sweeps; ++s) sweepCells(L);
        return e_;
    }

    DeviceProgram& program_;
    MultigridSettings settings_;
    std::size_t n_;
    int stencil_;
    std::vector<Level> levels_;  // level 1 first
    DeviceScan scan_;
    cl::Buffer stencils_, inverseDiagonals_, occupied_, r_, e_, t_, table_;  // the levels' cells, packed
    cl::Buffer rowStencil_, rowResidual_, rowSweep_, partial_, key_, order_, identity_, perCell_, cellStart_, fill_,
        packed_;
    cl::Buffer inverseDiagonal_, rowCell_;  // of the matrix set up
    cl::Buffer sorted_;                                  // GPUs: rankWithinCells's order, swapped with order_
};

}  // namespace mps
