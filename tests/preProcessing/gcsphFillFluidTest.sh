#!/usr/bin/env bash
# gcsphFillFluid through its command line: the cavity case at delta0 = 0.05, counts,
# ascii output, -overwrite, the messages of bad input (each must exit non-zero, name
# the file and line, and leave an existing 0/ untouched), the lattice disorder and a
# region's packing (issue 8), and etc/particleDict.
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
# Boundary: (20+2)(20+2)(2+2) - 800 sites (no wall images by default).
[ "$(count "$work/c/0/lagrangian/boundary/positions")" = "1136" ] && ! grep -q "wall images" "$work/log"
check "1136 boundary particles, no wall images" $?
grep -q "fluid     800" "$work/log"; check "summary printed" $?
grep -qE "^ +delta0 +0.05$" "$work/log"; check "settings logged" $?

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

# The ordered fill at delta0 = 0.05, ascii, symmetry z: the reference of the checks below.
newCase
"$fill" -case "$work/c" > "$work/log" 2>&1
cp -r "$work/c/0" "$work/ordered"
# Positions of a cloud as "x y z" lines.
xyz() { awk '/^\(.*\)$/ { gsub(/[()]/, ""); print }' "$1"; }

# disorder: every fluid particle moved by at most 0.3 delta0 per component, none into the
# walls' gap delta0/2 (walls on x and y, symmetry planes on z), the boundary untouched,
# seeded and reproducible.
newCase
setKey "$work/c/system/particleDict" disorder 0.3
setKey "$work/c/system/particleDict" disorderSeed 5
"$fill" -case "$work/c" > "$work/log" 2>&1; check "fills with disorder 0.3" $?
grep -q "Fluid lattice disordered: each component moved by up to 0.3 delta0 (seed 5)" "$work/log"; check "disorder logged" $?
[ "$(count "$work/c/0/lagrangian/fluid/positions")" = "800" ]; check "disorder keeps the 800 fluid particles" $?
diff -r "$work/c/0/lagrangian/boundary" "$work/ordered/lagrangian/boundary" > /dev/null; check "disorder leaves the boundary layer as it was" $?
paste -d ' ' <(xyz "$work/ordered/lagrangian/fluid/positions") <(xyz "$work/c/0/lagrangian/fluid/positions") | awk '
    { for (k = 1; k <= 3; ++k) { d = $(k + 3) - $k; if (d < 0) d = -d; if (d > big) big = d; if (d > 0) moved++ }
      for (k = 4; k <= 6; ++k) { lo = $k; hi = (k == 6 ? 0.1 : 1) - $k; if (lo < near) near = lo; if (hi < near) near = hi } }
    BEGIN { near = 1 } END { printf "largest %g nearest %g moved %d\n", big, near, moved
                             exit !(big <= 0.015 * (1 + 1e-9) && big > 0.012 && near >= 0.025 * (1 - 1e-9) && moved > 2300) }' > "$work/disorder.txt"
rc=$?  # before the description's $(...) resets $?
check "disorder: each component within 0.3 delta0, none closer than delta0/2 to a face ($(cat "$work/disorder.txt"))" $rc
cp -r "$work/c/0" "$work/disordered"
"$fill" -case "$work/c" -overwrite > "$work/log" 2>&1
diff -r "$work/c/0" "$work/disordered" > /dev/null; check "disorder: the same seed gives the same 0/" $?
setKey "$work/c/system/particleDict" disorderSeed 6
"$fill" -case "$work/c" -overwrite > "$work/log" 2>&1
! diff -q "$work/c/0/lagrangian/fluid/positions" "$work/disordered/lagrangian/fluid/positions" > /dev/null
check "disorder: another seed, other positions" $?
setKey "$work/c/system/particleDict" disorder 0
"$fill" -case "$work/c" -overwrite > "$work/log" 2>&1
diff -r "$work/c/0" "$work/ordered" > /dev/null; check "disorder 0 is the ordered lattice" $?

# packing 2 in a region: 8 particles per lattice cell there.
newCase
sed -i '/^fluidRegions/,$ s/U       (0 0 0);/U       (0 0 0);\n        packing 2;/' "$work/c/system/particleDict"
"$fill" -case "$work/c" > "$work/log" 2>&1; check "fills a region with packing 2" $?
[ "$(count "$work/c/0/lagrangian/fluid/positions")" = "6400" ]; check "packing 2: 8 x 800 fluid particles" $?
grep -qE "packing +2" "$work/log"; check "packing logged" $?

# etc/particleDict, the annotated file, fills as it stands (20 x 20 x 6 at delta0 = 0.05).
newCase
cp "$src/etc/particleDict" "$work/c/system/particleDict"
"$fill" -case "$work/c" > "$work/log" 2>&1; check "etc/particleDict fills" $?
[ "$(count "$work/c/0/lagrangian/fluid/positions")" = "2400" ]; check "etc/particleDict: 2400 fluid particles" $?

# Bad disorder and packing: errors at the entry, 0/ untouched.
newCase; cp -r "$work/zero.before" "$work/c/0"
setKey "$work/c/system/particleDict" disorder 0.5
expectError "disorder 0.5 refused at its entry" "error: keyword 'disorder': disorder must lie in [0, 0.5)"
newCase; cp -r "$work/zero.before" "$work/c/0"
setKey "$work/c/system/particleDict" disorderSeed -3
expectError "negative disorderSeed refused" "disorderSeed must be non-negative"
newCase; cp -r "$work/zero.before" "$work/c/0"
sed -i '/^fluidRegions/,$ s/U       (0 0 0);/U       (0 0 0);\n        packing 0;/' "$work/c/system/particleDict"
expectError "packing 0 refused at its entry" "error: keyword 'packing': packing must be a whole number in [1, 8]"

# wallImages yes: the 336 wall sites' images beyond the symmetry z planes within R = 3
# delta0 (geometry/WallImages.hpp; the slab is 2 delta0 thick: the two sites on the planes
# have 1 image each, the two between 3): 672, at z < 0 or z > 0.1, kind wall, dS 0.
newCase
setKey "$work/c/system/particleDict" wallImages yes
"$fill" -case "$work/c" > "$work/log" 2>&1 && [ "$(count "$work/c/0/lagrangian/boundary/positions")" = "1808" ] &&
    grep -q "wall images beyond the symmetry faces 672" "$work/log"
check "wallImages yes: 1136 + 672 boundary particles, counted in the summary" $?
[ "$(paste <(entries "$work/c/0/lagrangian/boundary/kind") <(entries "$work/c/0/lagrangian/boundary/positions") \
      <(entries "$work/c/0/lagrangian/boundary/dS") |
    awk '$4 < -1e-12 || $4 > 0.1 + 1e-12 { if ($1 == 1 && $5 == 0) ++n; else ++bad } END { print n + 0, bad + 0 }')" = "672 0" ]
check "672 images beyond the planes, each kind wall with dS 0" $?
newCase; cp -r "$work/zero.before" "$work/c/0"
setKey "$work/c/system/particleDict" wallImages maybe
expectError "wallImages maybe refused at its entry" "wallImages"

echo "$fails failed"
[ $fails -eq 0 ]
