#!/bin/bash
# The run-time-against-error grids on a machine with a GPU (the lent device
# machine, where the NVIDIA OpenCL platform needs an ICD file): builds
# mpsSolver and caseMetrics (without VTK and SuiteSparse), then runs each
# case's grid on the GPU, starting from the CSVs of the repository so that
# runs already made are not made again. The CSVs and plots go to RESULTS;
# `runTimeVsError CASE --merge RESULTS/CASE.csv` adds them to the repository's.
#   [RESULTS=/tmp/rtve-results] [GRID=name] [WORK=/tmp/runTimeVsError] [BUILD=/tmp/build-runTimeVsError]
#       [TIMEOUT=300] [ONLY_MISSING=1] tests/benchmarks/runTimeVsError/onDevice.sh [CASE...]
# GRID: a grid of cases.py other than each case's first, e.g. GRID=solver for sloshing3D.
# WORK: the runs' folders, kept where a later call of the same warm machine goes on, such as an ignored folder of
# the checkout; a finished reference run is taken from there.
# TIMEOUT: seconds a run may take; sloshing3D's runs need 600.
# ONLY_MISSING=1: only the points that the CSV has from no build on this device, where a call's time is short: a
# new build otherwise runs the grid from its first point again.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
top="$(cd "$here/../../.." && pwd)"
results="${RESULTS:-/tmp/rtve-results}"
build="${BUILD:-/tmp/build-runTimeVsError}"
mkdir -p /tmp/icd && echo /usr/local/nvidia/lib64/libnvidia-opencl.so.1 > /tmp/icd/nvidia.icd &&
    cp /etc/OpenCL/vendors/*.icd /tmp/icd/ && export OCL_ICD_VENDORS=/tmp/icd
export POCL_CACHE_DIR=/tmp/pocl-cache
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader 2>/dev/null
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMPS_WITH_VTK=OFF -DMPS_WITH_SUITESPARSE=OFF > /dev/null &&
    cmake --build "$build" --target mpsSolver caseMetrics -j 16 > "$build.log" 2>&1 || { tail -30 "$build.log"; exit 1; }
mkdir -p "$results"
for csv in "$here"/*.csv; do [ -e "$results/$(basename "$csv")" ] || cp "$csv" "$results/"; done
[ $# -gt 0 ] || set -- damBreak3D hydrostaticTank2D damBreak2D freeSloshing2D
for case in "$@"; do
    "$here/runTimeVsError" "$case" --devices gpu --solver "$build/solvers/mpsSolver/mpsSolver" \
        --metrics "$build/tests/caseMetrics" --out "$results" --work "${WORK:-/tmp/runTimeVsError}" --timeout "${TIMEOUT:-300}" \
        ${GRID:+--grid "$GRID"} \
        $([ "${ONLY_MISSING:-0}" != 0 ] && echo --only-missing)
done
