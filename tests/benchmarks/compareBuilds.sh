#!/bin/bash
# Two builds of mpsSolver timed in turns on this machine, on both backends
# (the cpu reference, and the default OpenCL device: PoCL's CPU device where
# there is no GPU), on the 2D column collapse at three sizes
# (columnCases.sh): for a change that must make neither slower. Per case
# and backend: the step's time per particle-step in each round for each
# build, new / old per round, and the median of those ratios.
#   [BACKENDS="cpu opencl"] compareBuilds.sh OLD_SOLVER NEW_SOLVER WORK_DIR [ROUNDS]
# e.g. tests/benchmarks/compareBuilds.sh /tmp/old/mpsSolver build/solvers/mpsSolver/mpsSolver /tmp/builds 5
set -euo pipefail
old="$1" new="$2" work="$3" rounds="${4:-3}"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
source "$here/columnCases.sh"
makeColumnCases "$work"

for run in "${runs[@]}"; do
    set -- $run
    name="$1" end="$3"
    # A first run of each build fills PoCL's program cache, so that no round pays for compiling.
    for solver in "$old" "$new"; do "$solver" -case "$work/cases/$name" -backend opencl -endTime 0.0001 > /dev/null; done
    for round in $(seq "$rounds"); do
        for backend in ${BACKENDS:-cpu opencl}; do
            for build in old new; do
                solver="$old"
                [ "$build" = new ] && solver="$new"
                out="$work/$name-$backend-$build-$round.txt"
                "$here/particleStep.sh" "$solver" "$work/cases/$name" "$work/$name-$backend-$build" \
                    -backend "$backend" -endTime "$end" > "$out"
                echo "$name $backend $build $round $(awk '/^step \(all phases\)/ { print $(NF - 3) }' "$out")"
            done
        done
    done
done > "$work/rounds.txt"

for report in "$work"/damBreak2D-4.8k-*-new-1.txt; do
    sed -n 1p "$report" | sed 's/^case [^:]*: [^,]*, [^,]*, //'
done
sed -n 2p "$report"
printf "%-26s %-30s %-30s %s\n" "case, backend" "old, us per particle-step" "new" "new / old per round; median"
awk '{ key = $1 " " $2; if (!(key in seen)) { seen[key] = 1; order[++keys] = key }
       t[key "," $3 "," $4] = $5; if ($4 > rounds) rounds = $4 }
     END {
       for (k = 1; k <= keys; ++k) {
         key = order[k]; o = ""; n = ""; r = ""
         for (i = 1; i <= rounds; ++i) {
           o = o sprintf(" %.3f", t[key ",old," i]); n = n sprintf(" %.3f", t[key ",new," i])
           q[i] = t[key ",new," i] / t[key ",old," i]; r = r sprintf(" %.3f", q[i])
         }
         for (i = 1; i <= rounds; ++i) for (j = i + 1; j <= rounds; ++j) if (q[j] < q[i]) { x = q[i]; q[i] = q[j]; q[j] = x }
         median = rounds % 2 ? q[(rounds + 1) / 2] : (q[rounds / 2] + q[rounds / 2 + 1]) / 2
         printf "%-26s %-30s %-30s %s; %.3f\n", key, o, n, r, median
       }
     }' "$work/rounds.txt"
