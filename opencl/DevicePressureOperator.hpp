#pragma once
// The pressure matrix as the device solvers multiply by it (`operator` in
// mpsSolution): the assembled CSR, or matrixFree, where every product
// computes each row's entries again from the particles and the cell list
// (matrixFree.cl), in fillRows's order, so that it reads positions (which fit
// in a GPU's cache) instead of the stored matrix. The diagonal stays the
// assembled one: it carries the changes of the reach (doubleUnreached) and
// of empty rows (mps_close_row), and Jacobi reads it.

#include <array>

#include "DeviceProgram.hpp"

namespace mps {

// The pressure system on the device, in CSR.
struct DeviceCsr {
    cl::Buffer rowStart, column, value, diagonalAt;
};

template <class Real>
struct DevicePressureOperator {
    DeviceCsr csr;  // the whole matrix for CSR; its diagonal (value at diagonalAt) for matrixFree
    bool matrixFree = false;
    // matrixFree: what fillRows read to make the rows.
    cl::Buffer x, y, z, type, surface, equationRow;
    GridArgs<Real> grid;
    Real reLaplacian = 0, coefficient = 0;
    // The multigrid preconditioner's aggregates (formulas/Multigrid.h): the level-1 cell of each row, -1 off
    // the equation, and the cells of that grid.
    cl::Buffer rowCell;
    std::array<cl_int, 3> rowCells{1, 1, 1};
    int dimensions = 2;
};

// Runs a kernel that multiplies by the matrix, with its own arguments after the matrix's: `csrKernel` on the
// CSR (linalg.cl), or its twin `matrixFreeKernel` on what the rows are made from (matrixFree.cl).
template <class Real, class... Rest>
void runOnMatrix(DeviceProgram& program, std::size_t n, const char* csrKernel, const char* matrixFreeKernel,
                 const DevicePressureOperator<Real>& A, const Rest&... rest) {
    const cl_int count = static_cast<cl_int>(n);
    if (A.matrixFree)
        program.run(matrixFreeKernel, n, count, A.x, A.y, A.z, A.type, A.surface, A.grid, A.reLaplacian,
                    A.coefficient, A.equationRow, A.csr.diagonalAt, A.csr.value, rest...);
    else
        program.run(csrKernel, n, count, A.csr.rowStart, A.csr.column, A.csr.value, rest...);
}

}  // namespace mps
