#!/bin/bash
# The OpenCL backend on the default device (PoCL's CPU device where there is
# no GPU) against the serial cpu reference, in one run, on the 2D column
# collapse of tutorials/damBreak2D at three sizes (columnCases.sh). The two
# backends take turns, ROUNDS times each, so that a slow spell of the
# machine hits both.
#   openClAgainstReference.sh SOLVER WORK_DIR [ROUNDS]
# e.g. tests/benchmarks/openClAgainstReference.sh build/solvers/mpsSolver/mpsSolver /tmp/against 3
set -euo pipefail
solver="$1" work="$2" rounds="${3:-3}"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
source "$here/columnCases.sh"
makeColumnCases "$work"

for run in "${runs[@]}"; do
    set -- $run
    name="$1" end="$3"
    # A first run on the device fills PoCL's kernel cache, so that no round pays for compiling.
    "$solver" -case "$work/cases/$name" -backend opencl -endTime 0.0001 > /dev/null
    for round in $(seq "$rounds"); do
        for backend in cpu opencl; do
            "$here/particleStep.sh" "$solver" "$work/cases/$name" "$work/$name-$backend" -backend "$backend" \
                -endTime "$end" > "$work/$name-$backend-$round.txt"
            step=$(awk '/^step \(all phases\)/ { print $(NF - 3) }' "$work/$name-$backend-$round.txt")
            solve=$(awk '/^  PPE solve/ { print $(NF - 3) }' "$work/$name-$backend-$round.txt")
            echo "$name $backend $round $step $solve"
        done
    done
done > "$work/rounds.txt"

for run in "${runs[@]}"; do
    set -- $run
    head -1 "$work/$1-cpu-1.txt" | sed "s/^case [^:]*/case $1/"
    head -1 "$work/$1-opencl-1.txt" | sed "s/^case [^:]*/case $1/"
done
sed -n 2p "$work/damBreak2D-4.8k-cpu-1.txt"
printf "%-24s %-34s %s\n" "case, backend" "step, us per particle-step" "PPE solve (each round)"
awk '{ key = $1 " " $2; steps[key] = steps[key] " " $4; solves[key] = solves[key] " " $5 }
     END { for (k in steps) printf "%-24s %-34s %s\n", k, steps[k], solves[k] }' "$work/rounds.txt" | sort
# The ratio per round, reference over OpenCL (above 1: OpenCL is faster), and their median.
awk '{ t[$1 "," $3 "," $2] = $4; if ($3 > rounds) rounds = $3; if (!($1 in seen)) { seen[$1] = 1; order[++cases] = $1 } }
     END {
       for (c = 1; c <= cases; ++c) {
         name = order[c]; line = ""
         for (r = 1; r <= rounds; ++r) { q[r] = t[name "," r ",cpu"] / t[name "," r ",opencl"]; line = line sprintf(" %.2f", q[r]) }
         for (i = 1; i <= rounds; ++i) for (j = i + 1; j <= rounds; ++j) if (q[j] < q[i]) { x = q[i]; q[i] = q[j]; q[j] = x }
         median = rounds % 2 ? q[(rounds + 1) / 2] : (q[rounds / 2] + q[rounds / 2 + 1]) / 2
         printf "%-16s reference / OpenCL, per round:%s; median %.2f\n", name, line, median
       }
     }' "$work/rounds.txt"
