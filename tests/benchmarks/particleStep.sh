#!/bin/bash
# Time per particle-step of a tutorial, per phase of the step, from the
# solver's own phase table.
#   particleStep.sh SOLVER TUTORIAL_DIR WORK_DIR [mpsSolver arguments...]
# e.g. tests/benchmarks/particleStep.sh build/solvers/mpsSolver/mpsSolver \
#        tutorials/damBreak2D /tmp/bench -backend cpu
set -euo pipefail
solver="$1" source="$2" work="$3"
shift 3
rm -rf "$work"
mkdir -p "$work"
cp -r "$source/system" "$source/constant" "$work/"
log="$work/log.mpsSolver"
"$solver" -case "$work" "$@" > "$log"
particles=$(sed -n 's/^Particles: .*(\([0-9]*\) in all).*/\1/p' "$log")
steps=$(grep -c '^deltaT = ' "$log")
echo "case $(basename "$source"): $particles particles, $steps steps, $(sed -n 's/^Backend: //p' "$log")"
echo "$(uname -n), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores (the cpu reference uses one)"
awk '/Solving for p/ { sub(/.*No Iterations /, ""); sum += $1; ++n; if ($1 > most) most = $1 }
     END { if (n) printf "PPE: %.1f iterations a step on average, at most %d\n", sum / n, most }' "$log"
# The step's own phases follow the line "of which, in the step:".
awk -v n="$particles" -v s="$steps" '
  /^of which, in the step:/ { inStep = 1; next }
  /^    / {
    name = $0; sub(/^    /, "", name); sub(/ +[0-9.]+ s.*/, "", name)
    for (i = 1; i <= NF; ++i) if ($(i + 1) == "s") seconds = $i
    if (!inStep && name == "step") printf "%-26s %9.3f s  %8.3f us per particle-step\n", "step (all phases)", seconds, 1e6 * seconds / (n * s)
    if (inStep && name != "total") printf "  %-24s %9.3f s  %8.3f us per particle-step\n", name, seconds, 1e6 * seconds / (n * s)
  }' "$log"
