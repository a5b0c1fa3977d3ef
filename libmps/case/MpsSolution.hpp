#pragma once
// system/mpsSolution: the pressure (PPE) linear solver.

#include <string>

#include "dictionary/Dictionary.hpp"

namespace mps {

struct PressureSolverSettings {
    std::string solver = "BiCGSTAB";        // BiCGSTAB | CG | direct
    std::string preconditioner = "Jacobi";  // none | Jacobi
    double tolerance = 1e-8;
    double relTol = 0;
    int maxIter = 2000;
    // How the OpenCL solvers multiply by the matrix: the assembled CSR, or matrixFree (each
    // product computes the entries again from the particles; the cpu reference always uses its matrix).
    std::string matrixOperator = "CSR";  // CSR | matrixFree
    SourceLocation where;  // of `solver`, for errors that depend on the backend
};

PressureSolverSettings readMpsSolution(const Dictionary& dict);

}  // namespace mps
