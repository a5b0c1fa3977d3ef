#!/bin/bash
# Times damBreak3D (GPU, single and double) for several versions in one call,
# so that they are compared on the same card: every version is built first,
# then ROUNDS rounds (default 1) each run every version in turn, so that a
# slow spell of the card hits them all. Each version is a tarball of the
# sources (git archive REV -o vREV.tar) or "." for the working tree.
#   [ROUNDS=2] tests/benchmarks/compareVersions.sh endTime v1.tar v2.tar .
set -uo pipefail
end="$1"
shift
mkdir -p /tmp/icd && echo /usr/local/nvidia/lib64/libnvidia-opencl.so.1 > /tmp/icd/nvidia.icd && cp /etc/OpenCL/vendors/*.icd /tmp/icd/ && export OCL_ICD_VENDORS=/tmp/icd
nvidia-smi --query-gpu=name --format=csv,noheader 2>/dev/null
top="$(pwd)"
built=()
for version in "$@"; do
    src="$top"
    if [ "$version" != "." ]; then
        src="/tmp/versions/$(basename "${version%.tar}")"
        mkdir -p "$src" && tar -xf "$version" -C "$src"
    fi
    build="/tmp/build-$(basename "${version%.tar}")"
    cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMPS_WITH_VTK=OFF -DMPS_WITH_SUITESPARSE=OFF \
          -DMPS_BUILD_TESTS=OFF > /dev/null 2>&1
    cmake --build "$build" --target mpsSolver -j 16 > "$build.log" 2>&1 || { tail -20 "$build.log"; continue; }
    built+=("$version")
done
for round in $(seq "${ROUNDS:-1}"); do
    for version in "${built[@]}"; do
        build="/tmp/build-$(basename "${version%.tar}")"
        for precision in single double; do
            echo "== round $round, $version, $precision"
            "$top/tests/benchmarks/particleStep.sh" "$build/solvers/mpsSolver/mpsSolver" "$top/tutorials/damBreak3D" \
                "/tmp/run-$precision" -platform NVIDIA -precision "$precision" -endTime "$end" |
                grep -E "PPE:|step \(all|  [a-zA-Z]"
        done
    done
done
