#!/usr/bin/env bash
# The settlingCylinder tutorial (the paper, 3.2 and 4.1) up to the solver, and its
# post-processing scripts on a synthetic series (gcsphSolve does not move bodies yet):
#  - the shipped case is the medium resolution exactly as ./setResolution writes it, and
#    setResolution refuses a spacing that does not divide the box (the paper's 1.75e-4);
#  - `Allrun -quick -pre` (delta0 = 5e-4, 10 x 15 x 5 mm): counts of fluid (the lattice
#    less the sites within delta0/2 of the prism, counted here with an exact signed
#    distance), wall and symmetry particles from the box's formulas; the prism spans the
#    slab (l = B, its ends on the symmetry planes): its surface particles on its sides
#    only, their areas summing to the exact side area, in rows at the fluid layers' z,
#    none on the ends (faces on a symmetry plane get none: solids/SymmetryPlaneFaces.hpp);
#    no fluid particle inside the prism or within delta0/2; the exact volume 3 r^2 l and
#    shadow 2 r l along gravity in the log; the old prism (l = B - delta0, its caps
#    delta0/2 off the planes, which made the coupled run unstable) is refused;
#  - gcsphDrag -window (as Allrun -quick calls it) and ./plotSettling on a two-run synthetic
#    series with the quick case's constants: C_D (37) = 3 (rho_s - rho_f) g r / (rho_f U^2).
# Usage: settlingCylinderTest.sh <bin dir> <source dir>
set -u
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
export GCSPH_ROOT=$src PATH="$bin:$PATH"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../common/checks.sh"
newCase() { rm -rf "$work/c"; cp -r "$src/tutorials/settlingCylinder" "$work/c"; (cd "$work/c" && ./Allclean); }

# The shipped dictionaries are the medium resolution (delta0 = L/114) as setResolution sets it.
newCase
(cd "$work/c" && ./setResolution "$(awk 'BEGIN { printf "%.15g", 20e-3 / 114 }')" > /dev/null) &&
    diff -r "$src/tutorials/settlingCylinder/system" "$work/c/system" > /dev/null &&
    diff -r "$src/tutorials/settlingCylinder/constant" "$work/c/constant" > /dev/null
check "the shipped case is setResolution L/114 (medium)" $?
(cd "$work/c" && ./setResolution 1.75e-4 > "$work/log" 2>&1); rc=$?
[ $rc -ne 0 ] && grep -q "delta0 = 0.000175 does not divide the length 20e-3 m along x" "$work/log"
check "setResolution refuses 1.75e-4 (20 mm / 1.75e-4 = 114.29)" $?
(cd "$work/c" && ./setResolution 2.5e-4x > "$work/log" 2>&1); rc=$?
[ $rc -ne 0 ] && grep -q "DELTA0 must be a positive number" "$work/log"; check "setResolution refuses a non-number" $?

# The quick pre-processing, ascii so that the fields can be read here.
newCase
gcsphDictionary "$work/c/system/particleDict" -entry writeFormat -set ascii > /dev/null
(cd "$work/c" && ./Allrun -quick -pre > "$work/log.Allrun" 2>&1); check "Allrun -quick -pre" $?
d=5e-4; r=1.25e-3; l=5e-3; cx=5e-3; cy=10e-3; cz=2.5e-3; B=5e-3; nx=20; ny=30; nz=10
b="$work/c/0/lagrangian/boundary"; f="$work/c/0/lagrangian/fluid"
# Signed distance to the 12-gon prism (vertices at 30 k degrees on the circle r about
# (cx, cy), z within cz +- l/2): exact for an extruded convex polygon.
sdist='function abs(v) { return v < 0 ? -v : v }
function sd(x, y, z,   k, ax, ay, bx, by, ex, ey, L, h, t, dd, dmax, dmin, a, c) {
    dmax = -1e9; dmin = 1e9
    for (k = 0; k < 12; ++k) {
        ax = cx + r * cos(k * pi / 6); ay = cy + r * sin(k * pi / 6)
        bx = cx + r * cos((k + 1) * pi / 6); by = cy + r * sin((k + 1) * pi / 6)
        ex = bx - ax; ey = by - ay; L = sqrt(ex * ex + ey * ey)
        h = ((x - ax) * ey - (y - ay) * ex) / L; if (h > dmax) dmax = h
        t = ((x - ax) * ex + (y - ay) * ey) / (L * L); t = t < 0 ? 0 : (t > 1 ? 1 : t)
        dd = sqrt((x - ax - t * ex)^2 + (y - ay - t * ey)^2); if (dd < dmin) dmin = dd }
    a = dmax <= 0 ? dmax : dmin; c = abs(z - cz) - l / 2
    return (a > 0 && c > 0) ? sqrt(a * a + c * c) : (a > c ? a : c) }'
vars="-v d=$d -v r=$r -v l=$l -v cx=$cx -v cy=$cy -v cz=$cz -v B=$B -v pi=3.141592653589793"
removed=$(awk $vars -v nx=$nx -v ny=$ny -v nz=$nz "$sdist"'BEGIN {
    for (i = 0; i < nx; ++i) for (j = 0; j < ny; ++j) for (k = 0; k < nz; ++k)
        if (sd((i + .5) * d, (j + .5) * d, (k + .5) * d) < d / 2 - 1e-9 * d) ++n
    print n + 0 }')
[ "$removed" -gt 0 ] && grep -q "body 'cylinder' removed $removed$" "$work/c/log.gcsphFillFluid"
check "the prism removed the $removed lattice sites within delta0/2" $?
[ "$(count "$f/positions")" = "$((nx * ny * nz - removed))" ]; check "fluid = $nx x $ny x $nz - $removed" $?
entries "$f/positions" | awk $vars "$sdist"'{ if (sd($1, $2, $3) < d / 2 - 1e-9 * d) ++bad } END { exit bad > 0 }'
check "no fluid particle inside the prism or closer than delta0/2" $?
kinds=$(entries "$b/kind" | sort | uniq -c | awk '{ printf "%s:%s ", $2, $1 }')
nSolid=$(grep -oE "^  solid +[0-9]+" "$work/c/log.gcsphFillFluid" | awk '{ print $2 }')
wall=$((2 * (ny + 2) * (nz + 2) + 2 * nx * (nz + 2))); sym=$((2 * nx * ny))
[ "$kinds" = "1:$wall 2:$sym 3:$nSolid " ] && ! grep -q "wall images" "$work/c/log.gcsphFillFluid"
check "wall 2(ny+2)(nz+2) + 2 nx (nz+2) = $wall (no wall images by default), symmetry 2 nx ny = $sym, solid $nSolid ($kinds)" $?
paste <(entries "$b/kind") <(entries "$b/positions") <(entries "$b/n") <(entries "$b/dS") <(entries "$b/bodyId") |
    awk $vars "$sdist"'$1 == 3 {
        # The mirror images beyond the planes (dS = 0, solids/SymmetryPlaneImages.hpp): on the
        # prism continued through the plane, within R = 3 delta0 of it.
        img = $8 == 0; zz = img ? ($4 < 0 ? -$4 : 2 * B - $4) : $4
        if (img && !(($4 < 0 && $4 > -3 * d) || ($4 > B && $4 < B + 3 * d))) ++bad
        if (abs(sd($2, $3, zz)) > 1e-12 || abs(sqrt($5^2 + $6^2 + $7^2) - 1) > 1e-12 || $9 != 0) ++bad
        k = $4 / d - 0.5; if (abs(k - int(k + (k < 0 ? -0.5 : 0.5))) > 1e-9) ++offRow
        area += $8; if (img) ++images; else ++n; if (abs($7) > 1e-12) ++caps }
        END { exact = 12 * 2 * r * sin(pi / 12) * l
              printf "  %d surface particles (%d on the ends) and %d images, area %.12g, exact side area %.12g\n", n, caps, images, area, exact
              exit bad > 0 || offRow > 0 || caps > 0 || n != 12 * 10 || images != 2 * 12 * 3 || abs(area / exact - 1) > 1e-9 }'
check "120 surface particles on the prism's sides and their 72 mirror images within R beyond the planes (dS 0), unit normals, bodyId 0, rows at z = (k + 1/2) delta0, areas sum to the side area, none on the ends" $?
grep -q "volume 2.34375e-08 m^3" "$work/c/log.gcsphMeshSolids" &&
    grep -q "projected area 1.25e-05 m^2, characteristic length 0.0025 m" "$work/c/log.gcsphMeshSolids" &&
    grep -q "faces on symmetry planes, not sampled (the body continues through the plane): zMin 4.6875e-06 m^2, zMax 4.6875e-06 m^2" "$work/c/log.gcsphMeshSolids"
check "volume 3 r^2 l, shadow 2 r l along gravity, l_c = 2 r, the two ends (3 r^2 each) not sampled" $?
grep -q "motion free in the plane normal to (0 0 1) (planarMotion)" "$work/c/log.gcsphMeshSolids" &&
    grep -qE "^ +planarMotion +\(0 0 1\);" "$work/c/0/solids"
check "planarMotion (0 0 1): in the mesher's summary and the state file" $?
grep -q "fallbacks B 0, Bhat 0" "$work/c/log.gcsphCheckParticles"; check "no correction fallback at delta0 = 5e-4" $?
[ ! -e "$work/c/log.gcsphSolve" ]; check "-pre stops before gcsphSolve" $?
# particleDict wallImages yes: both tools accept the key; the images of the wall sites
# within R = 3 delta0 beyond each symmetry z plane (geometry/WallImages.hpp): 3 layers
# beyond each of the two planes under each column of the 2 (ny + 2) + 2 nx wall sites of
# a z level.
newCase
gcsphDictionary "$work/c/system/particleDict" -entry writeFormat -set ascii > /dev/null
echo "wallImages yes;" >> "$work/c/system/particleDict"
images=$((6 * (2 * (ny + 2) + 2 * nx)))
(cd "$work/c" && ./Allrun -quick -pre > "$work/log.Allrun" 2>&1) &&
    [ "$(entries "$b/kind" | grep -c '^1$')" = "$((wall + images))" ] &&
    grep -q "wall images beyond the symmetry faces $images " "$work/c/log.gcsphFillFluid"
check "wallImages yes: gcsphMeshSolids and gcsphFillFluid accept it, $wall wall particles and $images images" $?
# The old prism, its caps delta0/2 off the symmetry planes (no fluid between): refused.
gcsphDictionary "$work/c/constant/solidsDict" -entry bodies/cylinder/shape/length -set 4.5e-3 > /dev/null
(cd "$work/c" && gcsphMeshSolids -overwrite > "$work/log.mesh" 2>&1); rc=$?
[ $rc -ne 0 ] && grep -q "has a flat face 0.00025 m from the zMin face of the domain (symmetry), parallel to it" "$work/log.mesh"
check "gcsphMeshSolids refuses caps delta0/2 off the symmetry planes" $?

# The post-processing on a synthetic series with the quick case's constants: u(t) =
# U (1 - exp(-t/tau)), U = 0.0555 m/s, tau = 0.05 s, the viscous-pressure split 40/60 and
# F_D = (m_s - rho_f V_s) g on the plateau; a first run to 0.3 s (its rows after 0.2 s
# wrong, as a superseded run's would be) and a restart from 0.2 s.
series() { # file t0 t1 scale
    mkdir -p "$(dirname "$1")"
    awk -v t0="$2" -v t1="$3" -v scale="$4" -v r=$r -v l=$l 'BEGIN {
        U = 0.0555; tau = 0.05; rhoS = 1250; rhoF = 1000; g = 9.81; V = 3 * r * r * l; A = 2 * r * l
        print "# gcsph solids series 1: one rigid body, SI units, world frame, moments about the centre of mass"
        printf "# body cylinder\n# density %.17g\n# volume %.17g\n# mass %.17g\n", rhoS, V, rhoS * V
        printf "# projectedArea %.17g\n# characteristicLength 0.0025\n# rhoFluid %.17g\n# nu 1e-05\n# gravity 0 -9.81 0\n", A, rhoF
        print "# time x y z qw qx qy qz Ux Uy Uz omegax omegay omegaz Fpx Fpy Fpz Fvx Fvy Fvz Fcx Fcy Fcz Mpx Mpy Mpz Mvx Mvy Mvz Mcx Mcy Mcz"
        for (i = int(t0 / 0.005 + 0.5); i <= int(t1 / 0.005 + 0.5); ++i) {
            t = i * 0.005; s = U * (1 - exp(-t / tau)); if (t > 0.2) s *= scale
            F = (rhoS - rhoF) * V * g * (s / U)^2
            printf "%.17g 0.01 %.17g 0.0025 1 0 0 0 0 %.17g 0 0 0 0 0 %.17g 0 0 %.17g 0 0 0 0 0 0 0 0 0 0 0 0 0\n",
                   t, 0.04 - U * (t - tau * (1 - exp(-t / tau))), -s, 0.6 * F, 0.4 * F } }' > "$1"
}
series "$work/c/postProcessing/solids/0/cylinder.dat" 0 0.3 0.5
series "$work/c/postProcessing/solids/0.2/cylinder.dat" 0.2 0.6 1
value() { awk -v col="$2" '/^#/ { n = split(substr($0, 3), names, " "); next }
                          { for (k = 1; k <= n; ++k) if (names[k] == col) print $k }' "$1"; }
near() { awk -v v="$1" -v e="$2" -v tol="$3" 'BEGIN { d = v - e; if (d < 0) d = -d; exit !(v != "" && d <= tol * (e < 0 ? -e : e)) }'; }
(cd "$work/c" && gcsphDrag -noBanner -window 0.4 0.6 > "$work/log.drag" 2>&1); check "gcsphDrag -window on the merged series" $?
out="$work/c/postProcessing/drag/0/cylinder.dat"
near "$(value "$out" U_t)" 0.0555 0.001; check "U_t = 0.0555 m/s (the restart supersedes the first run after 0.2 s)" $?
near "$(value "$out" Re)" 13.875 0.001; check "Re = U_t 2r / nu = 13.9" $?
cd37=$(awk -v r=$r 'BEGIN { printf "%.17g", 3 * 250 * 9.81 * r / (1000 * 0.0555^2) }')
near "$(value "$out" C_D37)" "$cd37" 0.002 && near "$(value "$out" C_D36)" "$cd37" 0.004
check "C_D (36) and (37) = 3 (rho_s - rho_f) g r / (rho_f U_t^2) = $cd37" $?
checkPlotSettling "$work/c" "both runs merged" "$work/log.plot"
rm -rf "$work/c/postProcessing"
(cd "$work/c" && ./plotSettling > "$work/log.plot" 2>&1); rc=$?
if command -v gnuplot > /dev/null 2>&1; then
    [ $rc -ne 0 ] && grep -q "no postProcessing/solids/\*/cylinder.dat" "$work/log.plot"
    check "plotSettling without a series: a message, exit 1" $?
fi

echo "settlingCylinderTest: $fails failed"
[ $fails -eq 0 ]
