#!/usr/bin/env bash
# gcsphMeshSolids and the carving gcsphFillFluid through their command lines, on the sphere
# in a box of tests/preProcessing/sphereInBox (R = 4 mm, delta0 = 1 mm): counts, the
# surface area against 4 pi R^2, the rigid-body velocity (33), no fluid particle inside
# the sphere or closer than the gap delta0/2, the solid particles kept by the fill, a
# second fill identical to the first, the errors (a body crossing a wall, overlapping
# bodies, a fill before the mesher), and the fluid-only fill unchanged byte for byte.
# Usage: gcsphMeshSolidsTest.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
mesh="$bin/gcsphMeshSolids"; fill="$bin/gcsphFillFluid"
here="$src/tests/preProcessing"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../common/checks.sh"
newCase() { rm -rf "$work/c"; cp -r "$here/sphereInBox" "$work/c"; }
# The entries of an ascii field file, one a line, parentheses of vectors removed.
R=0.004; cx=0.01; cy=0.015; cz=0.01; gap=0.0005
b="$work/c/0/lagrangian/boundary"; f="$work/c/0/lagrangian/fluid"

newCase
"$mesh" -case "$work/c" -noBanner > "$work/log.mesh" 2>&1; check "gcsphMeshSolids meshes the sphere" $?
[ -f "$work/c/0/solids" ]; check "0/solids written" $?
for field in positions U p rho mass kind n dS bodyId bodyPosition bodyNormal; do
    [ -f "$b/$field" ] || { echo "  missing $b/$field"; false; }
done; check "boundary cloud with the body-frame fields" $?
nSolid=$(count "$b/positions")
[ "$nSolid" -gt 150 ] && grep -q "surface particles $nSolid," "$work/log.mesh"; check "surface particle count logged ($nSolid)" $?
[ "$(entries "$b/kind" | sort -u)" = "3" ] && [ "$(entries "$b/bodyId" | sort -u)" = "0" ]; check "kind solidSurface, bodyId 0" $?
entries "$b/dS" | awk -v R=$R '{s+=$1} END{a=4*3.14159265358979*R*R; e=(s-a)/a; if (e<0) e=-e; exit !(e<0.01)}'
check "areas sum to 4 pi R^2 within 1 %" $?
# Positions on the sphere, normals radial, X = q^-1 (x - c) of norm R, N unit.
paste <(entries "$b/positions") <(entries "$b/n") <(entries "$b/bodyPosition") <(entries "$b/bodyNormal") |
    awk -v R=$R -v cx=$cx -v cy=$cy -v cz=$cz '
    function abs(v) { return v < 0 ? -v : v }
    { dx=$1-cx; dy=$2-cy; dz=$3-cz; r=sqrt(dx*dx+dy*dy+dz*dz);
      if (abs(r-R) > 1e-12 || abs($4-dx/r) > 1e-9 || abs($5-dy/r) > 1e-9 || abs($6-dz/r) > 1e-9) bad++;
      if (abs(sqrt($7*$7+$8*$8+$9*$9)-R) > 1e-12 || abs(sqrt($10*$10+$11*$11+$12*$12)-1) > 1e-12) bad++;
      # orientation: 30 degrees about z, so X rotated by 30 degrees is x - c
      c=cos(3.14159265358979/6); s=sin(3.14159265358979/6);
      if (abs(c*$7-s*$8-dx) > 1e-12 || abs(s*$7+c*$8-dy) > 1e-12 || abs($9-dz) > 1e-12) bad++ }
    END { exit bad > 0 }'
check "x = position + q X and n = q N on the sphere" $?
# (33): u = (0 -0.01 0) + (0 0 2) x (x - c)
paste <(entries "$b/positions") <(entries "$b/U") | awk -v cx=$cx -v cy=$cy '
    function abs(v) { return v < 0 ? -v : v }
    { ux=-2*($2-cy); uy=-0.01+2*($1-cx); if (abs($4-ux) > 1e-14 || abs($5-uy) > 1e-14 || $6 != 0) bad++ }
    END { exit bad > 0 }'
check "surface velocity u_s + omega x r (33)" $?
[ "$(entries "$b/mass" | sort -u)" = "1e-06" ] && [ "$(entries "$b/rho" | sort -u)" = "1000" ] &&
    [ "$(entries "$b/p" | sort -u)" = "0" ]; check "mass rho0 delta0^3, rho = rho0, p = 0" $?
grep -q "^motion *free;" <(sed 's/^ *//' "$work/c/0/solids") && grep -q "mass *0.00033510321638291" "$work/c/0/solids"
check "0/solids holds motion and the exact mass 1250 * 4/3 pi R^3" $?
grep -q "projected area 5.02655e-05 m^2, characteristic length 0.008 m" "$work/log.mesh"; check "projected area and length logged" $?
if grep -q "no VTK" "$work/log.mesh"; then echo "skip VTK surface (no VTK in this build)";
else [ -s "$work/c/VTK/solids_ball_0.vtp" ]; check "VTK surface written" $?; fi
cp -r "$b" "$work/mesh.boundary"; cp "$work/c/0/solids" "$work/mesh.solids"

"$fill" -case "$work/c" -noBanner > "$work/log.fill" 2>&1; check "gcsphFillFluid fills around the sphere" $?
# The lattice sites at distance < R + gap from the centre, counted here.
expected=$(awk -v R=$R -v g=$gap -v cx=$cx -v cy=$cy -v cz=$cz 'BEGIN{
    for (i=0;i<20;i++) for (j=0;j<30;j++) for (k=0;k<20;k++) {
      dx=(i+0.5)*0.001-cx; dy=(j+0.5)*0.001-cy; dz=(k+0.5)*0.001-cz;
      if (sqrt(dx*dx+dy*dy+dz*dz) < R+g-1e-12) n++ } print n }')
grep -q "body 'ball' removed $expected$" "$work/log.fill"; check "the sphere removed the $expected lattice sites within R + delta0/2" $?
[ "$(count "$f/positions")" = "$((12000 - expected))" ]; check "fluid count 12000 - $expected" $?
entries "$f/positions" | awk -v R=$R -v g=$gap -v cx=$cx -v cy=$cy -v cz=$cz '
    { dx=$1-cx; dy=$2-cy; dz=$3-cz; if (sqrt(dx*dx+dy*dy+dz*dz) < R+g-1e-12) bad++ } END { exit bad > 0 }'
check "no fluid particle inside the sphere or closer than delta0/2" $?
nBoundary=$(count "$b/positions")
[ "$nBoundary" = "$((3488 + nSolid))" ]; check "boundary = 3488 wall + $nSolid solid particles" $?
for field in positions U n dS bodyPosition bodyNormal mass kind bodyId; do
    diff <(entries "$b/$field" | tail -n "$nSolid") <(entries "$work/mesh.boundary/$field") > /dev/null ||
        { echo "  $field of the solid particles changed"; false; }
done; check "the solid particles are kept unchanged, after the walls" $?
[ "$(entries "$b/bodyPosition" | head -n 3488 | sort -u)" = "0 0 0" ]; check "walls have X = 0" $?
cmp -s "$work/c/0/solids" "$work/mesh.solids"; check "0/solids kept as gcsphMeshSolids wrote it" $?
cp -r "$work/c/0" "$work/zero.first"
# A disordered lattice (particleDict disorder, gcsphFillFluid's) is carved after the
# disorder: the body's gap delta0/2 holds for every fluid particle.
newCase; echo "disorder 0.3;" >> "$work/c/system/particleDict"
"$mesh" -case "$work/c" -noBanner > "$work/log.dmesh" 2>&1 && "$fill" -case "$work/c" -noBanner > "$work/log.dfill" 2>&1
check "mesh and fill with disorder 0.3" $?
entries "$f/positions" | awk -v R=$R -v g=$gap -v cx=$cx -v cy=$cy -v cz=$cz '
    { dx=$1-cx; dy=$2-cy; dz=$3-cz; if (sqrt(dx*dx+dy*dy+dz*dz) < R+g-1e-12) bad++; n++ } END { exit bad > 0 || n < 11000 }'
check "disorder 0.3: no fluid particle closer than delta0/2 to the sphere" $?
! diff -q "$f/positions" "$work/zero.first/lagrangian/fluid/positions" > /dev/null; check "disorder 0.3: the lattice moved" $?
rm -rf "$work/c"; cp -r "$here/sphereInBox" "$work/c"; cp -r "$work/zero.first" "$work/c/0"
"$fill" -case "$work/c" -noBanner > "$work/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "exists: gcsphFillFluid does not replace it unless given -overwrite" "$work/log"
check "a filled 0/ is replaced only with -overwrite" $?
"$fill" -case "$work/c" -noBanner -overwrite > "$work/log" 2>&1 && diff -r "$work/c/0" "$work/zero.first" > /dev/null
check "filling twice gives the same 0/" $?
"$mesh" -case "$work/c" -noBanner > "$work/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "exists: gcsphMeshSolids does not replace it unless given -overwrite" "$work/log"
check "gcsphMeshSolids replaces 0/ only with -overwrite" $?

expectError() { # description, program, expected message fragment
    "$2" -case "$work/c" -noBanner -overwrite > "$work/log" 2>&1; local rc=$?
    [ $rc -ne 0 ] && grep -qF -- "$3" "$work/log"; local r=$?
    [ $r -ne 0 ] && { echo "  expected: $3"; echo "  got:"; sed 's/^/    /' "$work/log"; }
    check "$1" $r
}
newCase
expectError "fill before the mesher" "$fill" "0/solids does not: run gcsphMeshSolids first"
"$mesh" -case "$work/c" -noBanner > /dev/null 2>&1
sed -i 's/position        (0.01 0.015 0.01);/position        (0.01 0.015 0.02);/' "$work/c/constant/solidsDict"
expectError "fill after solidsDict changed" "$fill" "does not match"
expectError "a body crossing a wall" "$mesh" "solidsDict:24:5: error: body 'ball' crosses the zMax face of the domain (noSlip)"
sed -i 's/position        (0.01 0.015 0.02);/position        (0.01 0.015 0.0159);/' "$work/c/constant/solidsDict"
expectError "a body closer to a wall than delta0/2" "$mesh" "body 'ball' comes within 0.0001 m of the zMax face"
newCase
sed -i 's#^    ball#    other { shape { type cuboid; size (0.004 0.004 0.004); } density 2000; position (0.01 0.0205 0.01); }\n    ball#' \
    "$work/c/constant/solidsDict"
expectError "overlapping bodies" "$mesh" "body 'ball' overlaps body 'other'"
newCase
sed -i 's/density         1250;/density         -1250;/' "$work/c/constant/solidsDict"
expectError "negative density" "$mesh" "solidsDict:31:9: error: keyword 'bodies/ball/density': body 'ball': density must be positive"
newCase
sed -i 's/radius      4e-3;/radius      4e-3; radus 1;/' "$work/c/constant/solidsDict"
expectError "misspelt key" "$mesh" "did you mean 'radius'?"

# Every shape and motion of the annotated etc/solidsDict, in a 12 x 50 x 12 mm box at
# delta0 = 0.5 mm: meshed with the areas within 1 %, and carved.
newCase; cp "$src/etc/solidsDict" "$work/c/constant/solidsDict"
sed -i 's/max     (0.02 0.03 0.02);/max     (0.012 0.05 0.012);/; s/^delta0 .*/delta0      5e-4;/' "$work/c/system/particleDict"
"$mesh" -case "$work/c" -noBanner > "$work/log.mesh" 2>&1 && "$fill" -case "$work/c" -noBanner > "$work/log.fill" 2>&1
check "every shape of etc/solidsDict meshes and fills" $?
[ "$(grep -c "^Body [0-9]* '" "$work/log.mesh")" = "6" ] &&
    sed -n "s/.*exact [^(]*(\(.*\) %)$/\1/p" "$work/log.mesh" | awk '{ if ($1 > 1 || $1 < -1) bad++; n++ } END { exit bad > 0 || n != 6 }'
check "six bodies, sampled areas within 1 % of the exact" $?
[ "$(grep -c "^  body '.*' removed [1-9]" "$work/log.fill")" = "6" ]; check "each body carved fluid" $?

# Without constant/solidsDict the fill is what it was before solids existed: the files
# and the log of tests/preProcessing/sphereInBox.fluidOnly.* (gcsphFillFluid of main at
# 2caf4e4, before this change; the log's settings table has since gained the defaulted
# fluidRegions/all/packing, disorder and disorderSeed of issue 8 and wallImages, the files
# are unchanged: the box has no symmetry face).
newCase; rm "$work/c/constant/solidsDict"
"$fill" -case "$work/c" -noBanner > "$work/log" 2>&1; check "fluid-only fill runs" $?
(cd "$work/c/0" && find . -type f | sort | xargs md5sum) | diff - "$here/sphereInBox.fluidOnly.md5" > /dev/null
check "fluid-only 0/ unchanged byte for byte" $?
sed "s#$work/c#CASE#g" "$work/log" | diff - "$here/sphereInBox.fluidOnly.log" > /dev/null; check "fluid-only log unchanged" $?

"$mesh" -help > "$work/log" 2>&1 && grep -q -- "-overwrite" "$work/log" && grep -q -- "-case" "$work/log"
check "-help" $?

echo "$fails failed"
[ $fails -eq 0 ]
