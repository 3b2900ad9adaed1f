#!/usr/bin/env bash
# The quick stability subset of issue 8, run by ./Alltest through ctest (stability.quick,
# tests/stability/CMakeLists.txt): a few seconds each on one CPU thread.
#   stable:   the cavity at delta0 = 0.1 (periodic z) with settings measured stable over
#             twice the steps run here (tests/stability/README.md, "Quick subset"): each must
#             reach its last step with the instability check quiet, a readable last time
#             folder, max|rho/rho0 - 1| below 3 % and the kinetic energy growing (the lid
#             drives the flow).
#   stops:    a setting measured unstable (courant factor 0.6 without the mass correction)
#             and adversarial scenes (adversarialScenes.sh: the lid at 10 x its speed, a body
#             started at the speed of sound): each must stop with the instability message
#             (step, time, particle), exit 1, before its last step, with no temporary
#             folder left and a last time folder that gcsphCheckParticles reads back.
#   runs:     two spheres touching at the start (adversarialScenes.sh bodiesInContact) and
#             the cavity with one fluid layer between symmetry planes (it stopped with
#             cavitation before the mirror images of sph/BoundaryValues.hpp) run their
#             steps cleanly.
# Usage: quickStability.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/adversarialScenes.sh"   # the scenes and stabilityFunctions.sh
source "$here/../common/checks.sh"
stabFindBin "$bin" || exit 1
export OMP_NUM_THREADS=1              # ctest runs tests side by side on the 2 cores
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
start=$(date +%s)

# runCavity NAME STEPS WRITES KEY=VALUE...: the cavity at delta0 = 0.1, solved; record in NAME/record.
runCavity() {
    local name=$1 steps=$2 writes=$3 dir=$work/$1 kv
    shift 3
    stabPrepare cavity "$dir" 0.1 > "$work/$name.log" 2>&1 || { echo "prepare $name failed"; cat "$work/$name.log"; return 1; }
    for kv in "$@"; do stabSet "$dir" "${kv%%=*}" "${kv#*=}" || return 1; done
    stabFill cavity "$dir" && stabSetTarget "$dir" "$steps" "$writes" || { echo "fill $name failed"; cat "$dir"/log.*; return 1; }
    stabSolve "$dir" 120 cpu
    stabClassify "$dir" > "$dir/record"
}
field() { stabField "$work/$1/record" "$2"; }
summary() { echo "$(field "$1" outcome), step $(field "$1" stepEnd)/$(field "$1" steps), t $(field "$1" tEnd), max|rho/rho0-1| $(field "$1" densErr0) -> $(field "$1" densErrEnd), KE $(field "$1" ke0) -> $(field "$1" keEnd), $(field "$1" wall) s"; }

expectStable() { # name
    local r=0
    [ "$(field "$1" outcome)" = stable ] && [ "$(field "$1" clean)" = yes ] && [ "$(field "$1" stepEnd)" = "$(field "$1" steps)" ] &&
        [ "$(field "$1" readBack)" = ok ] || r=1
    awk -v e="$(field "$1" densErrEnd)" -v k0="$(field "$1" ke0)" -v k1="$(field "$1" keEnd)" \
        'BEGIN { exit !(e + 0 < 0.03 && k1 + 0 > k0 + 0 && k0 + 0 > 0) }' || r=1
    [ $r -ne 0 ] && { cat "$work/$1/record"; tail -n 5 "$work/$1/log.gcsphSolve"; }
    check "$1 stays stable: $(summary "$1")" $r
}

expectStop() { # name dir reason
    local r=0 dir=$2
    [ "$(stabField "$dir/record" outcome)" = unstable ] && [ "$(stabField "$dir/record" clean)" = yes ] &&
        [ "$(stabField "$dir/record" rc)" = 1 ] && [ "$(stabField "$dir/record" reason)" = "$3" ] &&
        [ "$(stabField "$dir/record" stepEnd)" -lt "$(stabField "$dir/record" steps)" ] &&
        [ "$(stabField "$dir/record" readBack)" = ok ] || r=1
    grep -qE "went unstable at step [0-9]+, time [0-9.e+-]+: [a-zA-Z]+ .*at \(" "$dir/log.gcsphSolve" &&
        grep -q "the last written time folder is intact" "$dir/log.gcsphSolve" || r=1
    [ -z "$(find "$dir" -maxdepth 1 -name '.*.tmp-*')" ] || r=1
    [ $r -ne 0 ] && { cat "$dir/record"; tail -n 5 "$dir/log.gcsphSolve"; }
    check "$1 stops cleanly ($3): $(stabField "$dir/record" outcome) at step $(stabField "$dir/record" stepEnd)/$(stabField "$dir/record" steps), t $(stabField "$dir/record" tEnd), $(stabField "$dir/record" where), last time $(stabField "$dir/record" lastGood) read back $(stabField "$dir/record" readBack), $(stabField "$dir/record" wall) s" $r
}

# Stable settings (support 2.4 where the setting allows: half the neighbours, half the cost).
runCavity base 100 2;                                   expectStable base
runCavity support2.4 100 2 support=2.4;                 expectStable support2.4
runCavity disorder0.3 100 2 support=2.4 disorder=0.3;   expectStable disorder0.3
runCavity Gamma2 100 2 support=2.4 massCorrection/Gamma=2; expectStable Gamma2

# Runs that must stop cleanly.
runCavity courant0.6-Gamma0 100 5 courantFactor=0.6 massCorrection/Gamma=0
expectStop courant0.6-Gamma0 "$work/courant0.6-Gamma0" density
mkdir -p "$work/scenes"
for s in lidTenfold:150:density bodyAtSoundSpeed:50:cavitation; do
    IFS=: read -r name steps reason <<< "$s"
    runScene "$name" "$work" "$work/scenes" "$steps" 120 cpu 0.1 > /dev/null
    cp "$work/scenes/$name/record" "$work/$name/record"
    expectStop "$name" "$work/$name" "$reason"
done
# Two bodies in contact at the start (adversarialScenes.sh bodiesInContact) run their steps.
runScene bodiesInContact "$work" "$work/scenes" 60 120 cpu 0.1 > /dev/null
rec=$work/scenes/bodiesInContact/record
r=0
[ "$(stabField "$rec" outcome)" = stable ] && [ "$(stabField "$rec" clean)" = yes ] &&
    [ "$(stabField "$rec" readBack)" = ok ] || { r=1; cat "$rec"; }
check "bodiesInContact: two spheres touching at the start run 60 steps with contact ($(stabField "$rec" wall) s)" $r
stabPrepare cavitySymmetry "$work/slab" 0.1 > /dev/null && stabFill cavitySymmetry "$work/slab" &&
    stabSetTarget "$work/slab" 50 5 && stabSolve "$work/slab" 60 cpu && stabClassify "$work/slab" > "$work/slab/record"
# One fluid layer between symmetry planes: it stopped with cavitation at a wall particle
# until the boundary values summed the fluid's mirror images across the planes
# (sph/BoundaryValues.hpp, 2026-12-17); with them the walls see a column of the layer and
# its images, and the slab runs its 50 steps.
rec=$work/slab/record
r=0
[ "$(stabField "$rec" outcome)" = stable ] && [ "$(stabField "$rec" clean)" = yes ] &&
    [ "$(stabField "$rec" stepEnd)" = "$(stabField "$rec" steps)" ] && [ "$(stabField "$rec" readBack)" = ok ] ||
    { r=1; cat "$rec"; tail -n 5 "$work/slab/log.gcsphSolve"; }
check "one fluid layer between symmetry planes runs its $(stabField "$rec" steps) steps ($(stabField "$rec" outcome), $(stabField "$rec" wall) s)" $r

echo "quickStability: $(( $(date +%s) - start )) s"
if [ $fails -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "all checks passed"
