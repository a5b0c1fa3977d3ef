# Sourced by the benchmarks that time the 2D column collapse of
# tutorials/damBreak2D at three sizes: as shipped (a/40, 4,832 particles),
# at a/50 (7,032 particles, the size of the column the other open-source
# codes were timed on) and at a/120 (33,632 particles). Sets `runs` (name,
# spacing, end time: about 100, 45 and 9 steps) and makeColumnCases WORK
# writes the cases to WORK/cases/<name>.
runs=("damBreak2D-4.8k 0.00365 0.05" "damBreak2D-7.0k 0.00292 0.02" "damBreak2D-34k 0.0012166666666666667 0.002")
makeColumnCases() {
    local tutorial
    tutorial="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../tutorials/damBreak2D" && pwd)"
    mkdir -p "$1/cases"
    for run in "${runs[@]}"; do
        set -- "$1" $run
        cp -r "$tutorial" "$1/cases/$2"
        sed -i "s/^spacing .*/spacing     $3;/" "$1/cases/$2/system/particleDict"
    done
}
