#!/usr/bin/env bash
# gcsphSolve with contact (issue 6), through gcsphMeshSolids, gcsphFillFluid and gcsphSolve,
# on tests/applications/touchingPrisms (two 12-sided prisms, vertex on vertex, in fluid at
# rest; periodic z): 20 coupled steps run stably (sph/WallPressure.hpp: without the Shepard
# form at the surface particles that see fluid only beside them the pair diverged at step
# 2), the log names the contact set-up, postProcessing/contacts/0/contacts.dat has its
# header and rows at the writes' times for the pair, the series' contact force columns are
# equal and opposite on the two bodies; the same pair spanning a slab between symmetry planes
# runs stably too; a restart while they touch continues bit for bit; a pure DEM run (no
# fluid cloud) rebounds a sphere at the set restitution (also with Hertz's law and rolling
# friction, its sub-step from the Hertz contact time), writes like a coupled run and restarts; bad contact input (a pair of a material no body
# has, a key misspelt) is an error naming constant/solidsDict and the line.
# Usage: gcsphSolveContactTest.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
mesh="$bin/gcsphMeshSolids"; fill="$bin/gcsphFillFluid"; solve="$bin/gcsphSolve"; dict="$bin/gcsphDictionary"
work=${KEEP:-$(mktemp -d)}; [ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../common/checks.sh"
c=$work/case
cp -r "$src/tests/applications/touchingPrisms" "$c"
"$mesh" -case "$c" -noBanner > "$c/log.mesh" 2>&1 && "$fill" -case "$c" -noBanner > "$c/log.fill" 2>&1 ||
    { echo "pre-processing failed"; cat "$c/log.mesh" "$c/log.fill"; exit 1; }
"$solve" -case "$c" -noBanner > "$c/log" 2>&1; check "20 coupled steps with the prisms touching run stably" $?
grep -q "^Contact (DEM): 4 walls; sub-step at most 5e-05 s, 1 per fluid stage" "$c/log"; check "contact set-up logged" $?
grep -q "body 'trailing': contact shape 1 convex part(s)" "$c/log"; check "contact shapes logged" $?
log=$c/postProcessing/contacts/0/contacts.dat
head -1 "$log" | grep -q "^# gcsph contacts 1"; check "contact log header" $?
awk '!/^#/ && $2 == "leading" && $3 == "trailing" { t[$1 + 0] = 1 } END { exit !((0.0005 in t) && (0.001 in t)) }' "$log"
check "the pair's contact rows at the write times 0.0005 and 0.001" $?
# The contact force columns (Fcx Fcy Fcz) of the last rows: equal and opposite.
lead=$c/postProcessing/solids/0/leading.dat; trail=$c/postProcessing/solids/0/trailing.dat
fc() { awk '/^#/ { split($0, h, " "); for (i = 2; i in h; ++i) if (h[i] == "Fcy") k = i - 1; next } { v = $k } END { print v }' "$1"; }
awk -v a="$(fc "$lead")" -v b="$(fc "$trail")" 'BEGIN { d = a + b; if (d < 0) d = -d; exit !(b > 0 && a < 0 && d <= 1e-12 * b) }'
rc=$?  # before the description's $(...) resets $?
check "contact forces on the pair equal and opposite (Fcy $(fc "$lead"), $(fc "$trail"))" $rc
# A restart while the pair touches continues bit for bit (solids/ContactState.hpp: the
# tangential springs and the last two contact evaluations in <time>/contacts).
grep -q "^    spring0" "$c/0.0005/contacts" && grep -q "second *trailing" "$c/0.0005/contacts"
check "<time>/contacts holds the touching pair's spring" $?
r=$work/restart
cp -r "$c" "$r"; rm -rf "$r/0.001" "$r/postProcessing" "$r"/log*
"$dict" "$r/system/controlDict" -entry startFrom -set latestTime > /dev/null
"$solve" -case "$r" -noBanner > "$r/log" 2>&1; check "restart from 0.0005 with the pair touching" $?
grep -q "^Contact state (tangential springs, the last two contact evaluations) from .*0.0005/contacts" "$r/log"
check "the restart logs the contact state it read" $?
same=0
for f in solids contacts lagrangian/fluid/positions lagrangian/fluid/U lagrangian/boundary/positions; do
    cmp -s "$c/0.001/$f" "$r/0.001/$f" || { echo "    0.001/$f differs after the restart"; same=1; }
done
check "the restart continues bit for bit (solids, contacts, fluid and boundary at 0.001)" $same
# Without its contact state the same restart starts the springs at zero and departs.
rm -rf "$r/0.001" "$r/postProcessing" "$r/0.0005/contacts"
"$solve" -case "$r" -noBanner > "$r/log.noState" 2>&1 && ! cmp -s "$c/0.001/solids" "$r/0.001/solids"
check "a restart without <time>/contacts departs from the run (so the check above can fail)" $?
sed -i 's/^    leading$/    leadin/' "$c/0.0005/contacts"
cp -r "$c" "$work/badState"; rm -rf "$work/badState/0.001" "$work/badState/postProcessing"
"$dict" "$work/badState/system/controlDict" -entry startFrom -set latestTime > /dev/null
"$solve" -case "$work/badState" -noBanner > "$work/badState/log" 2>&1
[ $? -ne 0 ] && grep -q "0.0005/contacts:[0-9]*.*body 'leadin' where the case's body 0 is 'leading'" "$work/badState/log"
check "a contact state of other bodies is an error naming the file and line" $?

# The same pair spanning a slab between symmetry planes (the paper's DKT set-up: the ends on
# the planes, unsampled): 30 steps run (sph/SymmetryBoundary.hpp: without the Shepard means
# at the layer particles under the prisms' ends the run stopped at step 19).
s=$work/symmetry
cp -r "$src/tests/applications/touchingPrisms" "$s"
sed -i 's/^zMin { type periodic; }/zMin { type symmetry; }/; s/^zMax { type periodic; }/zMax { type symmetry; }/' "$s/constant/boundaryConditions"
"$dict" "$s/system/particleDict" -entry domain/max -set "(8e-3 16e-3 2e-3)" > /dev/null
"$dict" "$s/system/particleDict" -entry fluidRegions/channel/max -set "(8e-3 16e-3 2e-3)" > /dev/null
"$dict" "$s/system/controlDict" -entry endTime -set 1.5e-3 > /dev/null
"$dict" "$s/system/controlDict" -entry writeInterval -set 30 > /dev/null
"$dict" "$s/constant/solidsDict" -entry bodies/trailing/velocity -set "(0 0 0)" > /dev/null
for b in leading:4e-3:8e-3 trailing:3.99e-3:10e-3; do
    IFS=: read -r name x y <<< "$b"
    "$dict" "$s/constant/solidsDict" -entry "bodies/$name/position" -set "($x $y 1e-3)" > /dev/null
done
"$mesh" -case "$s" -noBanner > "$s/log.mesh" 2>&1 && "$fill" -case "$s" -noBanner > "$s/log.fill" 2>&1 ||
    { echo "pre-processing of the symmetry case failed"; cat "$s/log.mesh" "$s/log.fill"; exit 1; }
"$solve" -case "$s" -noBanner > "$s/log" 2>&1; check "30 steps of the pair spanning a symmetry slab run stably" $?

# Pure DEM: the mesher's output without the fill (no fluid cloud). A sphere of r = 1 mm,
# half a millimetre above the floor, moving at 0.1 m/s towards it, no gravity: it rebounds
# at e = 0.5 of that (the law's restitution, within 2 %), written like a coupled run.
d=$work/dem
cp -r "$src/tests/applications/touchingPrisms" "$d"
cat > "$d/constant/solidsDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; location "constant"; object solidsDict; }
gravity (0 0 0);
bodies
{
    ball
    {
        shape { type sphere; radius 1e-3; }
        density 1100;
        position (4e-3 1.5e-3 1.5e-3);
        velocity (0 -0.1 0);
        projectedAreaDirection (0 -1 0);
    }
}
contact { default { restitution 0.5; contactTime 1e-3; friction 0.1; } }
DICT
"$dict" "$d/system/controlDict" -entry endTime -set 1.2e-2 > /dev/null
"$dict" "$d/system/controlDict" -entry writeInterval -set 10 > /dev/null
"$mesh" -case "$d" -noBanner > "$d/log.mesh" 2>&1; check "pure DEM: gcsphMeshSolids" $?
"$solve" -case "$d" -noBanner > "$d/log" 2>&1; check "pure DEM: gcsphSolve runs without a fluid cloud" $?
grep -q "^Pure DEM (no fluid cloud at 0): 1 bodies, 4 walls" "$d/log"; check "pure DEM: logged as such" $?
[ -f "$d/0.012/solids" ] && [ -f "$d/0.012/contacts" ] && [ ! -d "$d/0.012/lagrangian" ]; check "pure DEM: time folders hold <time>/solids and contacts only" $?
uy=$(awk '!/^#/ { v = $10 } END { print v }' "$d/postProcessing/solids/0/ball.dat")
awk -v u="${uy:-nan}" 'BEGIN { d = u - 0.05; if (d < 0) d = -d; exit !(d < 0.02 * 0.05) }'
check "pure DEM: rebound U_y = $uy m/s (e v = 0.05 within 2 %)" $?
awk '!/^#/ && $2 == "wall:yMin" && $3 == "ball" { n++ } END { exit !(n >= 1) }' "$d/postProcessing/contacts/0/contacts.dat"
check "pure DEM: the floor contact in the log" $?
"$dict" "$d/system/controlDict" -entry startFrom -set latestTime > /dev/null
"$dict" "$d/system/controlDict" -entry endTime -set 1.4e-2 > /dev/null
"$solve" -case "$d" -noBanner > "$d/log.restart" 2>&1 && [ -f "$d/0.014/solids" ]; check "pure DEM: restart from latestTime" $?
# The same rebound with Hertz's law and rolling friction from the dictionary (model hertz:
# E 1e6 Pa, the sub-step from the contact time at impactSpeed 0.1 m/s): e v within 2 %.
hz=$work/hertz
cp -r "$d" "$hz"; rm -rf "$hz"/0.0* "$hz/postProcessing" "$hz"/log*
sed -i 's/^contact .*/contact { default { model hertz; restitution 0.5; youngsModulus 1e6; impactSpeed 0.1; friction 0.1; rollingFriction 0.01; } }/' "$hz/constant/solidsDict"
"$dict" "$hz/system/controlDict" -entry startFrom -set startTime > /dev/null
"$dict" "$hz/system/controlDict" -entry endTime -set 1.2e-2 > /dev/null
"$solve" -case "$hz" -noBanner > "$hz/log" 2>&1; check "pure DEM with Hertz's law runs" $?
h=$(sed -n 's/^Pure DEM .*in sub-steps of at most \([0-9.e+-]*\) s.*/\1/p' "$hz/log")
awk -v h="${h:-nan}" 'BEGIN { pi = atan2(0, -1); m = 1100 * 4 / 3 * pi * 1e-9; E = 1e6 / (2 * (1 - 0.09))
    tc = 2.868 * exp(0.2 * log(m * m / (1e-3 * E * E * 0.1))); d = h / (tc / 20) - 1; if (d < 0) d = -d; exit !(d < 1e-4) }'
rc=$?
check "pure DEM, Hertz: sub-step $h s = the Hertz contact time at impactSpeed / 20" $rc
uy=$(awk '!/^#/ { v = $10 } END { print v }' "$hz/postProcessing/solids/0/ball.dat")
awk -v u="${uy:-nan}" 'BEGIN { d = u - 0.05; if (d < 0) d = -d; exit !(d < 0.02 * 0.05) }'
rc=$?
check "pure DEM, Hertz: rebound U_y = $uy m/s (e v = 0.05 within 2 %)" $rc
sed -i '/^contact/d' "$d/constant/solidsDict"
"$solve" -case "$d" -noBanner > "$d/log.noContact" 2>&1; [ $? -ne 0 ] && grep -q "no contact block" "$d/log.noContact"
check "no fluid cloud and no contact block is an error saying so" $?

# Bad input: nothing is run, the message names the file and line.
cp -r "$c" "$work/bad"; rm -rf "$work/bad"/0.0*
sed -i 's/^        friction    0.1;/        friction    0.1;\n    }\n    pairs\n    {\n        glassOnWall { materials (glass wall); restitution 0.2; }/' "$work/bad/constant/solidsDict"
"$solve" -case "$work/bad" -noBanner > "$work/bad/log" 2>&1; [ $? -ne 0 ] && grep -q "solidsDict:[0-9]*" "$work/bad/log" &&
    grep -q "glass" "$work/bad/log"; check "a pair of a material no body has is an error naming the file and line" $?
cp "$c/constant/solidsDict" "$work/bad/constant/solidsDict"
sed -i 's/restitution 0.5;/restitutoin 0.5;/' "$work/bad/constant/solidsDict"
"$solve" -case "$work/bad" -noBanner > "$work/bad/log" 2>&1; [ $? -ne 0 ] && grep -q "solidsDict.*:[0-9]" "$work/bad/log" &&
    grep -q "restitutoin" "$work/bad/log"; check "a misspelt contact key is an error naming the file and line" $?
[ $fails -eq 0 ] || { tail -n 5 "$c/log"; echo "$fails check(s) failed"; exit 1; }
echo "all checks passed"
