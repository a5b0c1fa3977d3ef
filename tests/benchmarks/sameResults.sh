#!/bin/bash
# Whether two builds of mpsSolver give the same results bit for bit: each
# runs the same cases (the 2D tutorials as shipped and with every other
# choice of the model families, and a small 3D tank that shakes), and their
# restart states, which hold the whole state in double, are compared byte
# for byte. For refactoring: the cpu reference of a change that should not
# change behaviour must pass this against the build before it.
#   sameResults.sh OLD_SOLVER NEW_SOLVER WORK_DIR [mpsSolver arguments, default -backend cpu]
set -euo pipefail
old="$1" new="$2" work="$3"
shift 3
[ $# -gt 0 ] || set -- -backend cpu
here="$(cd "$(dirname "$0")" && pwd)"
tutorials="$here/../../tutorials"
rm -rf "$work"
mkdir -p "$work/cases"

cp -r "$tutorials/damBreak2D" "$work/cases/damBreak2D"
cp -r "$tutorials/hydrostaticTank2D" "$work/cases/hydrostaticTank2D"
# The other choice of every family, and no collision nor viscosity.
cp -r "$tutorials/damBreak2D" "$work/cases/otherChoices2D"
cat > "$work/cases/otherChoices2D/system/mpsSchemes" <<'DICT'
kernel original;
pressureSource { type density; }
surfaceDetection { type numberDensity; beta 0.95; }
pressureGradient { type symmetric; }
collision { enabled no; }
DICT
sed -i 's/^nu .*/nu 0;/' "$work/cases/otherChoices2D/constant/transportProperties"
# A small 3D tank that shakes: motion, 3D neighbour loops.
mkdir -p "$work/cases/shakenTank3D/system" "$work/cases/shakenTank3D/constant"
cp "$tutorials/damBreak2D/system/controlDict" "$tutorials/damBreak2D/system/mpsSolution" \
   "$tutorials/damBreak2D/system/mpsSchemes" "$work/cases/shakenTank3D/system/"
cat > "$work/cases/shakenTank3D/system/particleDict" <<'DICT'
dimensions 3;
spacing 0.01;
regions
{
    water { type fluid; shape box; min (0 0 0); max (0.08 0.06 0.05); }
    tank { type wall; shape container; min (0 0 0); max (0.1 0.06 0.1); wallLayers 2; dummyLayers 2; motion shake; }
}
DICT
echo "rho 1000; nu 1e-6;" > "$work/cases/shakenTank3D/constant/transportProperties"
echo "value (0 0 -9.81);" > "$work/cases/shakenTank3D/constant/g"
echo "shake { type oscillatingLinear; amplitude (0.02 0 0.004); omega 12; phase -1.5707963; }" \
    > "$work/cases/shakenTank3D/constant/dynamicMotionDict"

status=0
for case in damBreak2D hydrostaticTank2D otherChoices2D shakenTank3D; do
    for build in old new; do
        solver="$old"
        [ "$build" = new ] && solver="$new"
        rm -rf "$work/$build-$case"
        cp -r "$work/cases/$case" "$work/$build-$case"
        # A run that diverges (exit 2) writes its last good state: that is compared too.
        code=0
        "$solver" -case "$work/$build-$case" -endTime 0.05 "$@" > "$work/$build-$case/log.mpsSolver" || code=$?
        echo "$code" > "$work/$build-$case/exit"
    done
    states=0 differ=0
    for state in "$work/old-$case"/restart/*.state; do
        states=$((states + 1))
        cmp -s "$state" "$work/new-$case/restart/$(basename "$state")" || differ=$((differ + 1))
    done
    cmp -s "$work/old-$case/exit" "$work/new-$case/exit" || differ=$((differ + 1))
    steps=$(grep -c '^deltaT = ' "$work/new-$case/log.mpsSolver" || true)
    ending="to t = 0.05 s"
    [ "$(cat "$work/new-$case/exit")" = 0 ] || ending="until both diverged (exit $(cat "$work/new-$case/exit"))"
    if [ "$differ" -eq 0 ] && [ "$states" -gt 1 ]; then
        echo "$case: the same, bit for bit ($states states, $steps steps $ending)"
    else
        echo "$case: $differ of $states states (or the exit status) differ"
        status=1
    fi
done
exit $status
