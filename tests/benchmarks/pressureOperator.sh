#!/bin/bash
# The pressure solve with `operator CSR;` against `operator matrixFree;`
# (issue 14): pressureSolvers.sh with the case's solver and preconditioner.
#   pressureOperator.sh SOLVER CASE_DIR WORK_DIR [SPACING [mpsSolver arguments...]]
# e.g. tests/benchmarks/pressureOperator.sh build/solvers/mpsSolver/mpsSolver \
#        tutorials/damBreak3D /tmp/operator 0.02 -endTime 0.02
set -uo pipefail
solver="$1" source="$2" work="$3"
shift 3
exec "$(dirname "$0")/pressureSolvers.sh" "$solver" "$source" "$work" "-,-,CSR -,-,matrixFree" "$@"
