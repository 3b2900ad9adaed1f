#!/usr/bin/env bash
# The accuracy study's scripts end to end on a tiny case (ctest accuracy.quick, a few
# seconds on one CPU thread; tests/stability/CMakeLists.txt): runTimeVsError.sh run on the
# cavity at delta0 = 0.1 with the base and a custom setting of two keys, one of them a path
# (massCorrection/Gamma=2+courantFactor=0.2), then analyse. Checks that each setting reached
# the case's dictionaries (and the base kept the tutorial's), that the runs ran to their end
# with their time steps in the ratio the courant factors give, that analyse tabulates both
# runs, and that an unknown setting is refused naming it. Not a measure of accuracy: t = 0.02 s.
# Usage: quickAccuracy.sh <bin dir>
set -u
bin=$(cd "$1" && pwd)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../../common/checks.sh"
export OMP_NUM_THREADS=1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
script=$here/runTimeVsError.sh

"$script" run -bin "$bin" -delta0 0.1 -settings "base,mix:massCorrection/Gamma=2+courantFactor=0.2" \
    -endTime 0.02 -writes 2 -budget 120 -out "$work/acc" -noPack > "$work/run.log" 2>&1
check "run phase exits 0" $?
get() { "$bin/gcsphDictionary" "$work/acc/runs/$1/system/$2" -entry "$3" 2>&1; }
[ "$(get cavity-d0.1-mix sphSchemes massCorrection/Gamma)" = 2 ] && [ "$(get cavity-d0.1-mix sphSchemes courantFactor)" = 0.2 ]
check "the custom setting's two keys are set (Gamma 2 under massCorrection, courantFactor 0.2)" $?
[ "$(get cavity-d0.1-base sphSchemes massCorrection/Gamma)" = 1 ] && [ "$(get cavity-d0.1-base sphSchemes courantFactor)" = 0.1 ]
check "the base keeps the tutorial's Gamma 1 and courantFactor 0.1" $?
field() { sed -n "s/^$2=//p" "$work/acc/runs/$1/record" | head -n 1; }
[ "$(field cavity-d0.1-base outcome)" = stable ] && [ "$(field cavity-d0.1-mix outcome)" = stable ]
rc=$?; check "both runs reach endTime: $(field cavity-d0.1-base outcome), $(field cavity-d0.1-mix outcome)" $rc
awk -v a="$(field cavity-d0.1-base dt)" -v b="$(field cavity-d0.1-mix dt)" 'BEGIN { exit !(a > 0 && b / a > 1.999 && b / a < 2.001) }'
rc=$?; check "the custom run's time step is twice the base's ($(field cavity-d0.1-base dt), $(field cavity-d0.1-mix dt))" $rc

"$script" analyse "$work/acc" -bin "$bin" -out "$work/an" > "$work/analyse.log" 2>&1
check "analyse phase exits 0" $?
rows=$(grep -cvE '^#|^$' "$work/an/accuracy.dat" 2>/dev/null)
grep -q "cavity-d0.1-base base" "$work/an/accuracy.dat" && grep -q "cavity-d0.1-mix mix" "$work/an/accuracy.dat" && [ "$rows" = 2 ]
rc=$?; check "accuracy.dat holds the two runs ($rows rows)" $rc
grep -q "| cavity-d0.1-mix |" "$work/an/accuracy.md"
check "accuracy.md tabulates them" $?
# The last column: the run's last mean rho/rho0, a number near 1 (the cavity's drift).
awk '$1 == "cavity-d0.1-base" { ok = NF == 19 && $19 > 0.95 && $19 < 1.05 } END { exit !ok }' "$work/an/accuracy.dat"
rc=$?; check "accuracy.dat's mean rho/rho0 column ($(awk '$1 == "cavity-d0.1-base" { print $19 }' "$work/an/accuracy.dat"))" $rc

"$script" run -bin "$bin" -delta0 0.1 -settings nosuch -out "$work/bad" -noPack > "$work/bad.log" 2>&1
rc=$?
[ $rc = 2 ] && grep -q "unknown setting 'nosuch'" "$work/bad.log"
rc2=$?
check "an unknown setting is refused naming it (exit $rc)" $rc2
[ $fails -ne 0 ] && { echo "== run.log"; cat "$work/run.log"; echo "== analyse.log"; tail -20 "$work/analyse.log"; }
exit $((fails > 0))
