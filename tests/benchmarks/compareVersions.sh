#!/bin/bash
# Times damBreak3D (GPU, single and double) for several versions in one call,
# so that they are compared on the same card. Each version is a tarball of
# the sources (git archive REV -o vREV.tar) or "." for the working tree.
#   tests/benchmarks/compareVersions.sh endTime v1.tar v2.tar .
set -uo pipefail
end="$1"
shift
mkdir -p /tmp/icd && echo /usr/local/nvidia/lib64/libnvidia-opencl.so.1 > /tmp/icd/nvidia.icd && cp /etc/OpenCL/vendors/*.icd /tmp/icd/ && export OCL_ICD_VENDORS=/tmp/icd
nvidia-smi --query-gpu=name --format=csv,noheader 2>/dev/null
top="$(pwd)"
for version in "$@"; do
    src="$top"
    if [ "$version" != "." ]; then
        src="/tmp/versions/${version%.tar}"
        mkdir -p "$src" && tar -xf "$version" -C "$src"
    fi
    build="/tmp/build-$(basename "${version%.tar}")"
    cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMPS_WITH_VTK=OFF -DMPS_WITH_SUITESPARSE=OFF \
          -DMPS_BUILD_TESTS=OFF > /dev/null 2>&1
    cmake --build "$build" --target mpsSolver -j 16 > "$build.log" 2>&1 || { tail -20 "$build.log"; continue; }
    for precision in single double; do
        echo "== $version, $precision"
        "$top/tests/benchmarks/particleStep.sh" "$build/solvers/mpsSolver/mpsSolver" "$top/tutorials/damBreak3D" \
            "/tmp/run-$precision" -platform NVIDIA -precision "$precision" -endTime "$end" | grep -E "PPE:|step \(all|PPE solve"
    done
done
