#include "MpsSolution.hpp"

namespace mps {

PressureSolverSettings readMpsSolution(const Dictionary& d) {
    d.checkKeys({"solvers"});
    const Dictionary& solvers = d.subDict("solvers");
    solvers.checkKeys({"p"});
    const Dictionary& p = solvers.subDict("p");
    p.checkKeys({"solver", "preconditioner", "tolerance", "relTol", "maxIter", "operator"});
    PressureSolverSettings s;
    s.solver = p.getChoice("solver", {"BiCGSTAB", "CG", "direct"});
    s.where = p.lookup("solver").where;
    s.preconditioner = p.getChoiceOr("preconditioner", {"none", "Jacobi"}, s.preconditioner);
    s.tolerance = p.getScalarOr("tolerance", s.tolerance);
    if (s.tolerance <= 0) throw InputError(p.lookup("tolerance").where, "tolerance must be > 0");
    s.relTol = p.getScalarOr("relTol", s.relTol);
    if (s.relTol < 0 || s.relTol >= 1)
        throw InputError(p.lookup("relTol").where, "relTol must lie in [0, 1)");
    s.maxIter = static_cast<int>(p.getIntegerOr("maxIter", s.maxIter));
    if (s.maxIter < 1) throw InputError(p.lookup("maxIter").where, "maxIter must be >= 1");
    s.matrixOperator = p.getChoiceOr("operator", {"CSR", "matrixFree"}, s.matrixOperator);
    return s;
}

}  // namespace mps
