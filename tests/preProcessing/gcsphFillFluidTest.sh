#!/usr/bin/env bash
# gcsphFillFluid through its command line: the cavity case at delta0 = 0.05, counts,
# ascii output, -overwrite, and the messages of bad input (each must exit non-zero, name
# the file and line, and leave an existing 0/ untouched).
# Usage: gcsphFillFluidTest.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
fill="$bin/gcsphFillFluid"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../common/checks.sh"
newCase() {
    rm -rf "$work/c"; cp -r "$src/tutorials/cavity" "$work/c"
    sed -i 's/^delta0 .*/delta0      0.05;\nwriteFormat ascii;/' "$work/c/system/particleDict"
    # The paper's symmetry planes on z (the tutorial's periodic z needs a period of 2R = 0.3 at
    # delta0 = 0.05): these checks use the symmetry layers.
    sed -i 's/type periodic;/type symmetry;/' "$work/c"/constant/boundaryConditions
}
count() { sed -n '/^\/\/ \* \*/{n;n;p;q}' "$1"; }   # the list length after the header

newCase
"$fill" -case "$work/c" > "$work/log" 2>&1; check "fills the cavity" $?
[ "$(count "$work/c/0/lagrangian/fluid/positions")" = "800" ]; check "20 x 20 x 2 fluid particles" $?
# Boundary: (20+2)(20+2)(2+2) - 800 sites.
[ "$(count "$work/c/0/lagrangian/boundary/positions")" = "1136" ]; check "1136 boundary particles" $?
grep -q "fluid     800" "$work/log"; check "summary printed" $?
grep -q "delta0                    0.05" "$work/log"; check "settings logged" $?

cp -r "$work/c/0" "$work/zero.before"
"$fill" -case "$work/c" > "$work/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "exists: gcsphFillFluid does not replace it unless given -overwrite" "$work/log"; check "refuses to replace 0/" $?
"$fill" -case "$work/c" -overwrite > "$work/log" 2>&1; check "-overwrite replaces 0/" $?
diff -r "$work/c/0" "$work/zero.before" > /dev/null; check "same input, same 0/" $?

expectError() { # description, expected message fragment
    "$fill" -case "$work/c" -overwrite > "$work/log" 2>&1; rc=$?
    [ $rc -ne 0 ] && grep -qF -- "$2" "$work/log"; local r=$?
    [ $r -ne 0 ] && { echo "  expected: $2"; echo "  got:"; sed 's/^/    /' "$work/log"; }
    diff -r "$work/c/0" "$work/zero.before" > /dev/null || { echo "  0/ was changed"; r=1; }
    check "$1" $r
}
sed -i 's/^delta0 .*/delta0      0.03;/' "$work/c/system/particleDict"
expectError "delta0 not dividing the box" "particleDict:23:1: error: keyword 'delta0': delta0 = 0.03 does not divide the domain length along x"
newCase; cp -r "$work/zero.before" "$work/c/0"
sed -i 's/xMin { type noSlip; }/xMin { type noslip; }/' "$work/c/constant/boundaryConditions"
expectError "unknown face type" "boundaryConditions:16:13: error: keyword 'xMin/type': expected one of 'noSlip', 'movingWall', 'symmetry', 'periodic', found 'noslip'; did you mean 'noSlip'?"
newCase; cp -r "$work/zero.before" "$work/c/0"
sed -i 's/xMin { type noSlip; }/xMin { type periodic; }/' "$work/c/constant/boundaryConditions"
expectError "periodic face without its pair" "boundary face xMin is periodic but its pair xMax is not"
newCase; cp -r "$work/zero.before" "$work/c/0"
sed -i 's/^zMax .*//' "$work/c/constant/boundaryConditions"
expectError "missing face" "zMax"
newCase; cp -r "$work/zero.before" "$work/c/0"
sed -i 's/^delta0 /delta00 /' "$work/c/system/particleDict"
expectError "misspelt keyword gets a hint" "did you mean 'delta0'?"
newCase; cp -r "$work/zero.before" "$work/c/0"
sed -i '/^fluidRegions/{n;s/{/{\n    extra { type box; min (0.5 0 0); max (1 1 0.1); }/}' "$work/c/system/particleDict"
expectError "overlapping regions" "fluid regions 'extra' and 'cavity' overlap"
newCase; cp -r "$work/zero.before" "$work/c/0"
sed -i 's/^rho0 .*/rho0 -5;/' "$work/c/constant/transportProperties"
expectError "negative density" "rho0 must be positive"

echo "$fails failed"
[ $fails -eq 0 ]
