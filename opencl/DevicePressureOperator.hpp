#pragma once
// The pressure matrix as the device solvers multiply by it (`operator` in
// mpsSolution): the assembled CSR, or matrixFree, where every product
// computes each row's entries again from the particles and the cell list
// (matrixFree.cl), in fillRows's order, so that it reads positions (which fit
// in a GPU's cache) instead of the stored matrix. The diagonal stays the
// assembled one: it carries the changes of the reach (doubleUnreached) and
// of empty rows (mps_close_row), and Jacobi reads it.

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
};

}  // namespace mps
