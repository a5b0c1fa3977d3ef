#!/bin/bash
# Everything the GPU machine does in one call: build, the test suite on its
# GPU, then damBreak3D (583k particles) on the GPU in single and double and
# on PoCL's CPU device, with the time per phase. Run from the repository root.
#   tests/benchmarks/onDevice.sh [endTime]    (QUICK=1: the GPU timings only)
set -uo pipefail
end="${1:-0.01}"
out="${OUT:-/tmp/onDevice}"
mkdir -p "$out"
mkdir -p /tmp/icd && echo /usr/local/nvidia/lib64/libnvidia-opencl.so.1 > /tmp/icd/nvidia.icd && cp /etc/OpenCL/vendors/*.icd /tmp/icd/ && export OCL_ICD_VENDORS=/tmp/icd
export POCL_CACHE_DIR=/tmp/pocl-cache
nvidia-smi --query-gpu=name,memory.total,clocks.max.sm --format=csv,noheader 2>/dev/null
cmake -S . -B build-device -DCMAKE_BUILD_TYPE=Release -DMPS_WITH_VTK=OFF -DMPS_WITH_SUITESPARSE=OFF > "$out/configure.log" 2>&1 || { tail -30 "$out/configure.log"; exit 1; }
cmake --build build-device -j 16 > "$out/build.log" 2>&1 || { grep -E "error" -A5 "$out/build.log" | head -60; exit 1; }
build-device/solvers/mpsSolver/mpsSolver -listDevices
build-device/tests/deviceBandwidth NVIDIA
[ -n "${QUICK:-}" ] || (cd build-device && ctest -LE "validation|benchmark" -j 8 > "$out/ctest.log" 2>&1); tail -4 "$out/ctest.log"; grep -E "Failed|\*\*\*" "$out/ctest.log" | head
build-device/tests/opencl_tests 2>&1 | grep -E "largest difference|FAILED"
solver=build-device/solvers/mpsSolver/mpsSolver
runs=("NVIDIA single" "NVIDIA double")
[ -n "${QUICK:-}" ] || runs+=("Portable single")
for run in "${runs[@]}"; do
    set -- $run
    echo "== damBreak3D on $1, $2, to t = $end"
    tests/benchmarks/particleStep.sh $solver tutorials/damBreak3D "/tmp/damBreak3D-$1-$2" -platform "$1" -precision "$2" -endTime "$end"
    grep -E "^Program build|^Backend" "/tmp/damBreak3D-$1-$2/log.mpsSolver"
    cp "/tmp/damBreak3D-$1-$2/log.mpsSolver" "$out/damBreak3D-$1-$2.log"
done
echo "== damBreak3D on the cpu reference (serial), 3 steps"
[ -n "${QUICK:-}" ] || tests/benchmarks/particleStep.sh $solver tutorials/damBreak3D /tmp/damBreak3D-cpu -backend cpu -endTime 0.00036
grep -m1 "PPE matrix" /tmp/damBreak3D-NVIDIA-single/log.mpsSolver
echo "== damBreak2D on NVIDIA, double (the tutorial as shipped)"
tests/benchmarks/particleStep.sh $solver tutorials/damBreak2D /tmp/damBreak2D-gpu -platform NVIDIA
