#pragma once
// The pressure equation on the device (ppe.cl, mps.cl's pressureSource): the
// source of every particle and the entries of its row, then (where
// surfacePressure extrapolates) the surface particles' values, then the CSR
// rows by a scan of the counts and a fill, then the rows cut off from every
// surface particle. The matrix buffers grow as the run needs and are kept.

#include <algorithm>
#include <array>
#include <vector>

#include "DeviceParticles.hpp"
#include "DevicePressureSolver.hpp"
#include "DeviceScan.hpp"
#include "formulas/Laplacian.h"
#include "formulas/Multigrid.h"
#include "formulas/PressureGradient.h"
#include "formulas/PressureSource.h"
#include "mps/PressureSystem.hpp"
#include "mps/StepConstants.hpp"

namespace mps {

template <class Real>
class DevicePressureEquation {
  public:
    DevicePressureEquation(DeviceProgram& program, std::size_t count) : program_(program), count_(count) {
        source_ = program.buffer<Real>(count);
        rhs = program.buffer<Real>(count);
        for (cl::Buffer* b : {&diagonalAt_, &equationRow_, &reached_}) *b = program.buffer<cl_int>(count);
        rowCount_ = program.buffer<cl_int>(count + 1);
        program.fill(rowCount_, cl_int(0), count + 1);
        csr.rowStart = program.buffer<cl_int>(count + 1);
        program.fill(csr.rowStart, cl_int(0), count + 1);  // an empty system until the first assembly
        csr.diagonalAt = diagonalAt_;
        flag_ = program.buffer<cl_int>(1);
        surfaceValue_ = program.buffer<Real>(1);  // a placeholder argument until a case extrapolates
        program.fill(surfaceValue_, Real(0), 1);
    }

    void source(const StepConstants& k, const DeviceParticles<Real>& s, const GridArgs<Real>& grid,
                double dt) {
        const MpsModel& m = k.model;
        const double gamma = mps_mixed_gamma(m.gamma, m.referenceDeltaT, dt);
        program_.run("pressureSource", count_, n(), s.real[X], s.real[Y], s.real[Z], s.real[U], s.real[V],
                     s.real[W], s.integer[TYPE], s.integer[SURFACE], grid, s.real[N_STAR],
                     real(m.n0NumberDensity), real(mps_density_source_factor(m.rho, dt)),
                     real(mps_divergence_source_factor(gamma, m.rho, dt)), real(gamma),
                     real(m.reGradient), real(mps_gradient_scale(k.dimensions, m.n0Gradient)),
                     real(mps_rate_source_factor(m.rho, dt)), real(m.rateNorm), real(m.reNumberDensity),
                     real(m.reLaplacian), source_, rowCount_);
    }

    // After particles were taken out: the first `count` rows of the same buffers (the count past the last row
    // zero again, as the scan of the row counts takes it), and no system until the next assembly (the last one's
    // rows are of the particles before, as after setState).
    void shrinkTo(std::size_t count) {
        if (count >= count_) return;
        count_ = count;
        entries = 0;
        program_.queue.enqueueFillBuffer(rowCount_, cl_int(0), count * sizeof(cl_int), sizeof(cl_int));
    }

    // The rows from the source and the row counts of source(); reads back the number of entries.
    void assemble(const StepConstants& k, const DeviceParticles<Real>& s, const GridArgs<Real>& grid) {
        const MpsModel& m = k.model;
        if (m.extrapolatesSurface()) {
            if (!surfaceValueFull_) {
                surfaceValue_ = program_.buffer<Real>(count_);
                program_.fill(surfaceValue_, Real(0), count_);
                surfaceValueFull_ = true;
            }
            program_.run("surfacePressure", count_, n(), s.real[X], s.real[Y], s.real[Z], s.integer[TYPE],
                         s.integer[SURFACE], grid, real(m.reGradient), real(m.surfaceDistance), s.real[P],
                         surfaceValue_);
        }
        rowScan_.exclusive(program_, rowCount_, csr.rowStart, count_ + 1);
        cl_int total = 0;
        program_.queue.enqueueReadBuffer(csr.rowStart, CL_TRUE, count_ * sizeof(cl_int), sizeof(cl_int),
                                         &total);
        entries = static_cast<std::size_t>(total);
        if (entries > capacity_) {  // grows by a quarter, so it settles quickly
            capacity_ = entries + entries / 4;
            csr.column = program_.buffer<cl_int>(capacity_);
            csr.value = program_.buffer<Real>(capacity_);
        }
        program_.runInGroupsOf(program_.fillGroup, "fillRows", count_ * program_.rowLanes, n(), s.real[X],
                               s.real[Y], s.real[Z], s.integer[TYPE], s.integer[SURFACE], grid,
                               real(m.reLaplacian), real(m.pressureLaplacianCoefficient), source_,
                               csr.rowStart, csr.column, csr.value, diagonalAt_, rhs, equationRow_,
                               surfaceValue_, reached_);
        // Rows cut off from the surface: spread the reach that fillRows seeded until it stops growing
        // (checked every 4 sweeps).
        // The sweeps go forwards and backwards in turn: where work-items run in order (CPU devices) a sweep
        // carries the reach along the whole of its direction, so it crosses the tank in a few sweeps instead
        // of one cell row a sweep. The rows reached at the end are the same in any order.
        for (cl_int changed = 1; changed;) {
            program_.fill(flag_, cl_int(0), 1);
            for (cl_int sweep = 0; sweep < 4; ++sweep)
                program_.run("spreadReached", count_, n(), csr.rowStart, csr.column, sweep % 2, reached_, flag_);
            changed = program_.read<cl_int>(flag_, 1)[0];
        }
        program_.fill(flag_, cl_int(0), 1);
        program_.run("doubleUnreached", count_, n(), reached_, diagonalAt_, csr.value, flag_);
        if (m.extrapolatesSurface()) program_.run("takeDirichletValues", count_, n(), equationRow_, rhs, s.real[P]);
        if (m.solver.preconditioner == "multigrid") aggregateRows(k, s);
    }

    // The matrix for the solver: the CSR just assembled, and for matrixFree what its rows are made from.
    DevicePressureOperator<Real> pressureOperator(const StepConstants& k, const DeviceParticles<Real>& s,
                                                  const GridArgs<Real>& grid) const {
        DevicePressureOperator<Real> op;
        op.csr = csr;
        op.rowCell = rowCell_;
        op.rowCells = rowCells_;
        op.dimensions = k.dimensions;
        op.matrixFree = k.model.solver.matrixOperator == "matrixFree";
        if (!op.matrixFree) return op;
        op.x = s.real[X];
        op.y = s.real[Y];
        op.z = s.real[Z];
        op.type = s.integer[TYPE];
        op.surface = s.integer[SURFACE];
        op.equationRow = equationRow_;
        op.grid = grid;
        op.reLaplacian = real(k.model.reLaplacian);
        op.coefficient = real(k.model.pressureLaplacianCoefficient);
        return op;
    }

    // The system as the cpu reference has it: rows and columns by host index, columns ascending.
    PressureSystem download(const DeviceParticles<Real>& s) {
        PressureSystem sys;
        if (entries == 0) return sys;  // nothing assembled yet
        const std::vector<cl_int> id = program_.read<cl_int>(s.integer[INDEX], count_);
        const std::vector<cl_int> rowStart = program_.read<cl_int>(csr.rowStart, count_ + 1);
        const std::vector<cl_int> column = program_.read<cl_int>(csr.column, rowStart.back());
        const std::vector<Real> value = program_.read<Real>(csr.value, rowStart.back());
        const std::vector<Real> b = program_.read<Real>(rhs, count_);
        const std::vector<cl_int> equation = program_.read<cl_int>(equationRow_, count_);
        std::vector<std::size_t> rowOf(count_);
        for (std::size_t i = 0; i < count_; ++i) rowOf[id[i]] = i;
        sys.rowStart.push_back(0);
        sys.rhs.resize(count_);
        sys.inEquation.resize(count_);
        std::vector<std::pair<int, double>> row;
        for (std::size_t r = 0; r < count_; ++r) {
            const std::size_t i = rowOf[r];
            row.clear();
            for (int e = rowStart[i]; e < rowStart[i + 1]; ++e) row.emplace_back(id[column[e]], value[e]);
            std::sort(row.begin(), row.end());
            for (const auto& [j, a] : row) {
                sys.column.push_back(j);
                sys.value.push_back(a);
            }
            sys.rowStart.push_back(static_cast<int>(sys.column.size()));
            sys.rhs[r] = b[i];
            sys.inEquation[r] = equation[i];
        }
        sys.unconnectedRows =
            static_cast<std::size_t>(program_.read<cl_int>(flag_, 1)[0]);  // doubleUnreached's count
        return sys;
    }

    DeviceCsr csr;
    cl::Buffer rhs;
    std::size_t entries = 0;  // nonzeros of the last assembly

  private:
    static Real real(double v) { return static_cast<Real>(v); }

    // The multigrid's level-1 cell of every row (formulas/Multigrid.h): cells of the largest radius over the
    // particles' box, as the cpu's aggregateRows.
    void aggregateRows(const StepConstants& k, const DeviceParticles<Real>& s) {
        const double size = mps_multigrid_cell_size(k.model.largestRadius());
        rowCells_ = multigridCells(k);
        if (!rowCellMade_) {
            rowCell_ = program_.buffer<cl_int>(count_);
            rowCellMade_ = true;
        }
        program_.run("multigridRowCells", count_, n(), s.real[X], s.real[Y], s.real[Z], equationRow_,
                     real(k.particlesMin[0]), real(k.particlesMin[1]), real(k.particlesMin[2]), real(size),
                     rowCells_[0], rowCells_[1], rowCells_[2], rowCell_);
    }
    cl_int n() const { return static_cast<cl_int>(count_); }

    DeviceProgram& program_;
    std::size_t count_, capacity_ = 0;
    DeviceScan rowScan_;
    cl::Buffer source_, rowCount_, diagonalAt_, equationRow_, reached_, flag_;
    cl::Buffer surfaceValue_;  // the surface particles' pressures (formulas/SurfacePressure.h)
    bool surfaceValueFull_ = false;  // one per particle, made by the first assembly that extrapolates
    cl::Buffer rowCell_;             // preconditioner multigrid: each row's level-1 cell
    bool rowCellMade_ = false;
    std::array<cl_int, 3> rowCells_{1, 1, 1};
};

}  // namespace mps
