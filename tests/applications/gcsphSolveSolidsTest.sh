#!/usr/bin/env bash
# gcsphSolve with a rigid body, through the command lines of gcsphMeshSolids,
# gcsphFillFluid and gcsphSolve, on tests/applications/sphereInBox (a sphere of R = 3 mm,
# twice the fluid's density, turned and spinning, in a closed 12 mm box at delta0 = 1 mm;
# gravity on the sphere only): a run of 20 steps writes <time>/solids inside each time
# folder and postProcessing/solids/0/ball.dat (a row at the start and one per write), logs
# the body's settings and its force per write, and the sphere sinks; the same run split in
# two (10 steps, then startFrom latestTime) gives the same time folder, fields and solids
# file, byte for byte, and the same last series row; a float run; bad input (solidsDict
# with other bodies, without solidsDict, gravity on the fluid unlike that on the solids).
# Usage: gcsphSolveSolidsTest.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
mesh="$bin/gcsphMeshSolids"; fill="$bin/gcsphFillFluid"; solve="$bin/gcsphSolve"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../common/checks.sh"
newCase() { # dir
    rm -rf "$1"; cp -r "$src/tests/applications/sphereInBox" "$1"
    "$mesh" -case "$1" -noBanner > "$1/log.mesh" 2>&1 && "$fill" -case "$1" -noBanner > "$1/log.fill" 2>&1 ||
        { echo "pre-processing failed"; cat "$1/log.mesh" "$1/log.fill"; exit 1; }
}
# The y of the body's position in a solids file.
bodyY() { sed -n 's/^ *position *(\([^ ]*\) \([^ ]*\) \([^ ]*\));/\2/p' "$1"; }

newCase "$work/one"
"$solve" -case "$work/one" -noBanner > "$work/one/log" 2>&1; check "runs 20 coupled steps" $?
[ -f "$work/one/0.00025/solids" ] && [ -f "$work/one/0.0005/solids" ]; check "each write has <time>/solids" $?
for f in bodyPosition bodyNormal bodyId; do [ -f "$work/one/0.0005/lagrangian/boundary/$f" ] || false; done
check "the boundary cloud keeps the body-frame fields" $?
grep -q "Settings of constant/solidsDict" "$work/one/log" && grep -q "Body 0 'ball': motion free" "$work/one/log" &&
    grep -q "rho_f = rho0 = 1000" "$work/one/log"; check "body settings logged" $?
[ "$(grep -c "^Wrote time .*; body 'ball' F_d (.*) N, U (.*) m/s" "$work/one/log")" = "2" ]; check "force per write logged" $?
series="$work/one/postProcessing/solids/0/ball.dat"
[ -f "$series" ] && [ "$(grep -vc '^#' "$series")" = "3" ]; check "series: a row at 0 and one per write" $?
awk '!/^#/ { n++; if (NF != 32) bad++ } END { exit bad > 0 || n != 3 }' "$series"; check "series rows of 32 numbers" $?
y0=$(bodyY "$work/one/0/solids"); y1=$(bodyY "$work/one/0.0005/solids")
awk -v a="$y0" -v b="$y1" 'BEGIN { exit !(b < a) }'; check "the sphere sinks (y $y0 -> $y1)" $?
awk '!/^#/ { vy = $10 } END { exit !(vy < 0) }' "$series"; check "series: downward velocity at the last write" $?
grep -q "^ *gravityForce *(0 -0.0011" "$work/one/0.0005/solids"; check "(28): (m - rho_f V) g in the solids file" $?

# The same run in two halves.
newCase "$work/split"
setKey "$work/split/system/controlDict" endTime 2.5e-4
"$solve" -case "$work/split" -noBanner > "$work/split/log1" 2>&1; check "first half" $?
setKey "$work/split/system/controlDict" endTime 5e-4
setKey "$work/split/system/controlDict" startFrom latestTime
"$solve" -case "$work/split" -noBanner > "$work/split/log2" 2>&1; check "restart from latestTime" $?
grep -q "starting from time 0.00025" "$work/split/log2"; check "restart starts at 0.00025" $?
diff -r "$work/one/0.0005" "$work/split/0.0005" > /dev/null; check "split run equals one run, fields and solids, byte for byte" $?
cmp -s "$work/one/0.0005/solids" "$work/split/0.0005/solids"; check "the solids files are identical" $?
restart="$work/split/postProcessing/solids/0.00025/ball.dat"
[ "$(grep -vc '^#' "$restart")" = "2" ] && [ "$(tail -n 1 "$restart")" = "$(tail -n 1 "$series")" ]
check "the restart's series: a row at 0.00025, the last row as the one run's" $?

newCase "$work/float"
setKey "$work/float/system/controlDict" precision float
setKey "$work/float/system/controlDict" endTime 2.5e-4
"$solve" -case "$work/float" -noBanner > "$work/float/log" 2>&1 && [ -f "$work/float/0.00025/solids" ]
check "precision float runs with the body" $?

expectError() { # description, case, expected message fragment
    "$solve" -case "$2" -noBanner > "$2/log" 2>&1; local rc=$?
    [ $rc -ne 0 ] && grep -qF -- "$3" "$2/log"; local r=$?
    [ $r -ne 0 ] && { echo "  expected: $3"; echo "  got:"; sed 's/^/    /' "$2/log" | tail -5; }
    check "$1" $r
}
newCase "$work/renamed"
sed -i 's/^    ball$/    marble/' "$work/renamed/constant/solidsDict"
expectError "solidsDict with other bodies than 0/solids" "$work/renamed" "the bodies (marble) are not those of"
newCase "$work/noDict"
rm "$work/noDict/constant/solidsDict"
expectError "0/solids without constant/solidsDict" "$work/noDict" "exists but"
newCase "$work/gFluid"
printf 'FoamFile { version 2.0; format ascii; class dictionary; object g; }\ng (0 -9.8 0); applyToFluid yes;\n' \
    > "$work/gFluid/constant/g"
expectError "gravity on the fluid unlike that on the solids" "$work/gFluid" "differs from the gravity on the solids"

if [ $fails -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "all checks passed"
