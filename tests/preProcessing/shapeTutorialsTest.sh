#!/usr/bin/env bash
# The single-body settling tutorials (the paper, 4.2 and 4.3) up to the solver, and their
# scripts: tutorials/shapes (sphere, cylinder, ring, cross), tutorials/sphereDensity and
# tutorials/ringConfinement.
#  - each case reads: its dictionaries #include the family's common/ ones (the paper's 4.2
#    parameters checked through gcsphDictionary -expand);
#  - `Allrun -quick -pre` of the four shapes (delta0 = 6.25e-4, 15 x 6.25 x 15 mm): the fluid is
#    the lattice less the sites within delta0/2 of the body (counted here with an exact
#    signed distance to the sphere, the 12-gon prism, the union of the ring's 12
#    trapezoidal prisms and of the cross's 5 cuboids), no fluid particle inside a body or
#    closer than delta0/2, the wall layer of an all-wall box; the surface particles lie on
#    the body's surface with outward unit normals and their areas add up to the exact
#    surface area (computed here from Table 3's dimensions); the volume, projected area
#    and l_c of gcsphMeshSolids against the exact ones and their ratios to the sphere's
#    against Table 4 (the cylinder's and the ring's times 3 / pi: Table 4 lists the ideal
#    cylinder and annulus, the bodies are 12-gons inscribed in Table 3's circles); the
#    ring's and the cross's surface particles are mirror symmetric about the vertical planes
#    through the centre and the horizontal one (the ring's also under a quarter turn), as
#    the lattice about them is, so that nothing tilts them;
#  - a variant never edits common/; -delta0 refuses a spacing that does not divide the box;
#  - sphereDensity: the masses rho_s V; ./terminalVelocity's solution of (37)-(38) against
#    gcsphDrag's Morrison (38) on a synthetic series, and against the paper (its 1250 sphere,
#    Re = 13.15, is 9.21 % above it);
#  - ringConfinement: the three boxes (7.5, 10, 15 mm) at -quick -pre, counted as above;
#  - the results table and ./plotSettling on a synthetic series.
# Usage: shapeTutorialsTest.sh <bin dir> <source dir>
set -u
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
export GCSPH_ROOT=$src PATH="$bin:$PATH"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../common/checks.sh"
near() { awk -v v="$1" -v e="$2" -v tol="$3" 'BEGIN { d = v - e; if (d < 0) d = -d; exit !(v != "" && d <= tol * (e < 0 ? -e : e)) }'; }
ref() { awk -v s="[$1]" -v k="$2" -v c="$3" '/^\[/ { on = index($0, s) == 1; next } on && $1 == k { print $(c + 1); exit }' \
            "$src/etc/referenceData/singleBodies.dat"; }
newFamily() { rm -rf "$work/$1"; cp -r "$src/tutorials/$1" "$work/$1"; (cd "$work/$1" && ./Allclean); }

# Signed distance to each body (negative inside), exact outside and negative inside, from
# Table 3's dimensions and never from the parts gcsph builds (a point on a face two parts
# share is inside): a sphere; an extruded convex 12-gon (the cylinder: in the x-z plane,
# extruded along y); the ring as the extruded region between two 12-gons (max of the outer
# polygon's and minus the inner one's: exact for nested convex polygons); the cross as the
# union of its two bars 3w x h and w x 3h, extruded b along z (the minimum over the bars:
# exact outside; they overlap in the centre cuboid, so every inner point is inside one).
geometry='function abs(v) { return v < 0 ? -v : v }
function max(a, b) { return a > b ? a : b }
function poly2(x, z, n, rad,   k, pi, ax, az, bx, bz, ex, ez, L, h, t, dd, dmax, dmin) {   # 12-gon of circumradius rad
    pi = 3.141592653589793; dmax = -1e9; dmin = 1e9
    for (k = 0; k < n; ++k) {
        ax = cx + rad * cos(k * 2 * pi / n); az = cz + rad * sin(k * 2 * pi / n)
        bx = cx + rad * cos((k + 1) * 2 * pi / n); bz = cz + rad * sin((k + 1) * 2 * pi / n)
        ex = bx - ax; ez = bz - az; L = sqrt(ex * ex + ez * ez)
        h = ((x - ax) * ez - (z - az) * ex) / L; if (h > dmax) dmax = h
        t = ((x - ax) * ex + (z - az) * ez) / (L * L); t = t < 0 ? 0 : (t > 1 ? 1 : t)
        dd = sqrt((x - ax - t * ex)^2 + (z - az - t * ez)^2); if (dd < dmin) dmin = dd }
    return dmax <= 0 ? dmax : dmin }
function extrude(a, y, half,   c) {
    c = abs(y - cy) - half
    return (a > 0 && c > 0) ? sqrt(a * a + c * c) : max(a, c) }
function box(x, y, z, hx, hy, hz,   qx, qy, qz, o) {
    qx = abs(x - cx) - hx; qy = abs(y - cy) - hy; qz = abs(z - cz) - hz
    o = sqrt(max(qx, 0)^2 + max(qy, 0)^2 + max(qz, 0)^2)
    return o + (max(qx, max(qy, qz)) < 0 ? max(qx, max(qy, qz)) : 0) }
function sd(x, y, z,   s) {
    if (body == "sphere") return sqrt((x - cx)^2 + (y - cy)^2 + (z - cz)^2) - r
    if (body == "cylinder") return extrude(poly2(x, z, 12, r), y, h / 2)
    if (body == "ring") return extrude(max(poly2(x, z, 12, ro), -poly2(x, z, 12, ri)), y, h / 2)
    s = box(x, y, z, 1.5 * w, h / 2, b / 2)
    return min2(s, box(x, y, z, w / 2, 1.5 * h, b / 2)) }
function min2(a, b) { return a < b ? a : b }'
# The exact surface area of each body (Table 3): sphere 4 pi r^2; 12-gon prism 2 (3 r^2) +
# 12 (2 r sin 15) h; ring 2 (3 (ro^2 - ri^2)) + 12 (2 (ro + ri) sin 15) h; cross: the
# plus sign of area 5 w h and perimeter 6 (w + h), extruded b.
exactArea='function exactArea(   s) { s = sin(3.141592653589793 / 12)
    if (body == "sphere") return 4 * 3.141592653589793 * r * r
    if (body == "cylinder") return 6 * r * r + 24 * r * s * h
    if (body == "ring") return 6 * (ro * ro - ri * ri) + 24 * (ro + ri) * s * h
    return 10 * w * h + 6 * (w + h) * b }'

# checkCase FAMILY CASE BODY L: the quick pre-processing of one case (delta0 = 6.25e-4, the
# box L x 6.25 mm x L, the body at (L/2, 3.125 mm, L/2)), ascii fields.
d=6.25e-4
checkCase() {
    local fam=$1 c=$2 body=$3 L=$4 dir="$work/$1/$2" nx ny=10 nz removed nSolid wall kinds vars
    nx=$(awk -v L="$L" -v d=$d 'BEGIN { printf "%d", L / d + 0.5 }'); nz=$nx
    vars="-v body=$body -v d=$d -v cx=$(awk -v L="$L" 'BEGIN { print L / 2 }') -v cy=3.125e-3 -v cz=$(awk -v L="$L" 'BEGIN { print L / 2 }')
          -v r=1.25e-3 -v h=$([ "$body" = cross ] && echo 1.0e-3 || echo 1.75e-3) -v ri=0.725e-3 -v ro=1.45e-3 -v w=0.75e-3 -v b=2.25e-3"
    local b="$dir/0/lagrangian/boundary" f="$dir/0/lagrangian/fluid"
    removed=$(awk $vars -v nx=$nx -v ny=$ny -v nz=$nz "$geometry"'BEGIN {
        for (i = 0; i < nx; ++i) for (j = 0; j < ny; ++j) for (k = 0; k < nz; ++k)
            if (sd((i + .5) * d, (j + .5) * d, (k + .5) * d) < d / 2 - 1e-9 * d) ++n
        print n + 0 }')
    [ "$removed" -gt 0 ] && grep -q "body '$body' removed $removed$" "$dir/log.gcsphFillFluid"
    check "$fam/$c: the $body removed the $removed lattice sites within delta0/2 (exact signed distance)" $?
    [ "$(count "$f/positions")" = "$((nx * ny * nz - removed))" ]
    check "$fam/$c: fluid = $nx x $ny x $nz - $removed = $((nx * ny * nz - removed))" $?
    entries "$f/positions" | awk $vars "$geometry"'{ s = sd($1, $2, $3); if (s < d / 2 - 1e-9 * d) ++bad; if (s < 0) ++inside }
        END { if (bad) printf "  %d fluid particles within delta0/2, %d inside\n", bad, inside; exit bad > 0 }'
    check "$fam/$c: no fluid particle inside the $body or closer than delta0/2" $?
    kinds=$(entries "$b/kind" | sort | uniq -c | awk '{ printf "%s:%s ", $2, $1 }')
    nSolid=$(grep -oE "^  solid +[0-9]+" "$dir/log.gcsphFillFluid" | awk '{ print $2 }')
    wall=$(( (nx + 2) * (ny + 2) * (nz + 2) - nx * ny * nz ))
    [ "$kinds" = "1:$wall 3:$nSolid " ]
    check "$fam/$c: walls on every face, (nx+2)(ny+2)(nz+2) - nx ny nz = $wall; $nSolid surface particles ($kinds)" $?
    # Surface particles: on the surface (|sd| < 1e-12), unit normals pointing out (a step of
    # delta0/100 along n leaves the body, against it enters it), bodyId 0; their areas
    # add up to the exact area.
    paste <(entries "$b/kind") <(entries "$b/positions") <(entries "$b/n") <(entries "$b/dS") <(entries "$b/bodyId") |
        awk $vars "$geometry$exactArea"'$1 == 3 { e = d / 100
            if (abs(sd($2, $3, $4)) > 1e-12 || abs(sqrt($5^2 + $6^2 + $7^2) - 1) > 1e-12 || $9 != 0) ++bad
            if (!(sd($2 + e * $5, $3 + e * $6, $4 + e * $7) > 0 && sd($2 - e * $5, $3 - e * $6, $4 - e * $7) < 0)) ++inward
            area += $8; ++n }
            END { printf "  %s: %d surface particles, area %.12g, exact %.12g\n", body, n, area, exactArea()
                  exit bad > 0 || inward > 0 || n == 0 || abs(area / exactArea() - 1) > 1e-9 }'
    check "$fam/$c: surface particles on the $body, outward unit normals, bodyId 0, areas sum to the exact area (1e-9)" $?
    grep -q "fallbacks B 0, Bhat 0" "$dir/log.gcsphCheckParticles"
    check "$fam/$c: no correction fallback at delta0 = 6.25e-4" $?
    if [ "$body" = ring ] || [ "$body" = cross ]; then
        paste <(entries "$b/kind") <(entries "$b/positions") | awk $vars '$1 == 3 { ++n; X[n] = $2 - cx; Y[n] = $3 - cy; Z[n] = $4 - cz }
            function has(x, y, z,   k) { for (k = 1; k <= n; ++k) if ((X[k] - x)^2 + (Y[k] - y)^2 + (Z[k] - z)^2 < 1e-20) return 1; return 0 }
            END { for (i = 1; i <= n; ++i) { mx += !has(-X[i], Y[i], Z[i]); mz += !has(X[i], Y[i], -Z[i]); my += !has(X[i], -Y[i], Z[i])
                                             if (body == "ring") q += !has(Z[i], Y[i], -X[i]) }
                  if (mx + my + mz + q) printf "  without a partner: mirror x %d, y %d, z %d, quarter turn %d of %d\n", mx, my, mz, q, n
                  exit mx + my + mz + q > 0 }'
        rc=$?; local turn=""; [ "$body" = ring ] && turn=" and under a quarter turn"
        check "$fam/$c: the $body's surface particles are mirror symmetric in x, y, z$turn" $rc
    fi
    [ ! -e "$dir/log.gcsphSolve" ]; check "$fam/$c: -pre stops before gcsphSolve" $?
}
# meshValue CASE_DIR WHAT: a number of log.gcsphMeshSolids ("volume", "mass", "projected
# area", "characteristic length", "exact" of the sampled area).
meshValue() {
    case $2 in
        volume) grep -o "volume [^ ]* m^3" "$1/log.gcsphMeshSolids" | awk '{ print $2 }' ;;
        mass) grep -o "mass [^ ]* kg" "$1/log.gcsphMeshSolids" | awk '{ print $2 }' ;;
        area) grep -o "projected area [^ ]* m^2" "$1/log.gcsphMeshSolids" | awk '{ print $3 }' ;;
        length) grep -o "characteristic length [^ ]* m" "$1/log.gcsphMeshSolids" | awk '{ print $3 }' ;;
        exact) grep -o "exact [^ ]* m^2" "$1/log.gcsphMeshSolids" | awk '{ print $2 }' ;;
    esac
}

# is FILE KEY VALUE: the top-level entry KEY of FILE (as gcsphDictionary -expand prints it)
# equals the number VALUE.
is() { awk -v k="$2" -v v="$3" '$1 == k { sub(/;.*/, "", $2); found = ($2 + 0 == v + 0) } END { exit !found }' "$1"; }

# -------------------------------------------------------------------------- shapes
newFamily shapes
for c in sphere cylinder ring cross; do
    gcsphDictionary "$work/shapes/$c/system/controlDict" -expand > "$work/expand.control" 2>&1 &&
        gcsphDictionary "$work/shapes/$c/system/sphSchemes" -expand > "$work/expand.schemes" 2>&1 &&
        gcsphDictionary "$work/shapes/$c/constant/transportProperties" -expand > "$work/expand.transport" 2>&1 &&
        is "$work/expand.control" deltaT 2e-5 && is "$work/expand.control" endTime 0.7 &&
        is "$work/expand.schemes" support 2.4 && is "$work/expand.transport" nu 1e-5 &&
        is "$work/expand.transport" cs 1 && is "$work/expand.transport" rho0 1000 &&
        [ "$(gcsphDictionary "$work/shapes/$c/constant/boundaryConditions" -keywords | grep -c Min)" = 3 ]
    check "shapes/$c: reads through common/ (dt 2e-5, endTime 0.7, support 2.4, nu 1e-5, cs 1)" $?
    gcsphDictionary "$work/shapes/$c/system/particleDict" -entry writeFormat -set ascii > /dev/null
done
start=$(date +%s)
(cd "$work/shapes" && ./Allrun -quick -pre > "$work/log.shapes" 2>&1); rc=$?
check "shapes: Allrun -quick -pre ($(( $(date +%s) - start )) s)" $rc
diff -r "$src/tutorials/shapes/common" "$work/shapes/common" > /dev/null; check "shapes: -quick leaves common/ as shipped" $?
grep -q "^endTime  *6e-4;" "$work/shapes/sphere/system/controlDict" &&
    [ "$(gcsphDictionary "$work/shapes/sphere/constant/solidsDict" -entry bodies/sphere/position)" = "(7.5e-3 3.125e-3 7.5e-3)" ]
check "shapes: -quick sets endTime 0.6 ms in the case and the body at mid-height of the 6.25 mm box" $?
for c in sphere cylinder ring cross; do checkCase shapes $c $c 15e-3; done

# Volumes, projected areas, characteristic lengths: exact, and their ratios to the sphere's
# against Table 4 (to its 3 decimals; the cylinder's and ring's area and mass times 3 / pi).
pi=3.141592653589793
exactV() { awk -v b="$1" -v pi=$pi 'BEGIN { r = 1.25e-3; h = 1.75e-3; ri = 0.725e-3; ro = 1.45e-3
    v["sphere"] = 4 / 3 * pi * r^3; v["cylinder"] = 3 * r * r * h; v["ring"] = 3 * (ro^2 - ri^2) * h
    v["cross"] = 5 * 1e-3 * 2.25e-3 * 0.75e-3; printf "%.17g", v[b] }'; }
exactA() { awk -v b="$1" -v pi=$pi 'BEGIN { r = 1.25e-3; ri = 0.725e-3; ro = 1.45e-3
    a["sphere"] = pi * r * r; a["cylinder"] = 3 * r * r; a["ring"] = 3 * (ro^2 - ri^2); a["cross"] = 2.25e-3 * 2.25e-3
    printf "%.17g", a[b] }'; }
sphereDir="$work/shapes/sphere"
for c in sphere cylinder ring cross; do
    dir="$work/shapes/$c"
    near "$(meshValue "$dir" volume)" "$(exactV $c)" 1e-5 && near "$(meshValue "$dir" area)" "$(exactA $c)" 1e-5 &&
        near "$(meshValue "$dir" mass)" "$(awk -v v="$(exactV $c)" 'BEGIN { printf "%.17g", 1250 * v }')" 1e-5
    rc=$?; check "shapes/$c: volume $(meshValue "$dir" volume) m^3, A_p $(meshValue "$dir" area) m^2, mass 1250 V: exact (1e-5)" $rc
    factor=$([ $c = cylinder ] || [ $c = ring ] && echo "3 / $pi" || echo 1)
    ok=0; line=""
    for q in "area:1:A_p/A_ref" "mass:2:m_s/m_ref" "length:3:l_c/D"; do
        IFS=: read -r what col name <<< "$q"
        ours=$(awk -v a="$(meshValue "$dir" $what)" -v s="$(meshValue "$sphereDir" $what)" 'BEGIN { printf "%.6f", a / s }')
        table=$(ref joubert-table4-ratios $c $col)
        expected=$(awk -v t="$table" -v f="$([ $what = length ] && echo 1 || awk "BEGIN { print $factor }")" 'BEGIN { printf "%.6f", t * f }')
        line="$line $name $ours (Table 4 $table, expected $expected)"
        awk -v o="$ours" -v e="$expected" 'BEGIN { d = o - e; exit !(d < 6e-4 && d > -6e-4) }' || ok=1
    done
    check "shapes/$c:$line" $ok
done
grep -q "exact $(awk -v pi=$pi 'BEGIN { printf "%.6g", 4 * pi * 1.25e-3^2 }') m^2" "$sphereDir/log.gcsphMeshSolids"
check "shapes/sphere: gcsphMeshSolids reports the exact area 4 pi r^2" $?

# -delta0: the spacing must divide the box (of the case as shipped); an unknown case is refused.
cp -r "$src/tutorials/shapes" "$work/fresh"
(cd "$work/fresh" && ./Allrun -delta0 3e-4 -pre sphere > "$work/log.bad" 2>&1); rc=$?
[ $rc -ne 0 ] && grep -q "delta0 = 3e-4 does not divide the box's 50e-3 m along y" "$work/log.bad"
check "shapes: -delta0 3e-4 refused (15 mm / 3e-4 = 50 cells, 50 mm / 3e-4 = 166.7)" $?
(cd "$work/fresh" && ./Allrun -pre disc > "$work/log.bad" 2>&1); rc=$?
[ $rc -ne 0 ] && grep -q "no case 'disc' here (the cases: sphere cylinder ring cross)" "$work/log.bad"
check "shapes: an unknown case is refused" $?

# -------------------------------------------------------------------------- sphereDensity
newFamily sphereDensity
for c in rho1100 rho1250 rho1500; do gcsphDictionary "$work/sphereDensity/$c/system/particleDict" -entry writeFormat -set ascii > /dev/null; done
(cd "$work/sphereDensity" && ./Allrun -quick -pre rho1100 rho1500 > "$work/log.density" 2>&1); check "sphereDensity: Allrun -quick -pre" $?
for rho in 1100 1500; do
    dir="$work/sphereDensity/rho$rho"
    near "$(meshValue "$dir" mass)" "$(awk -v v="$(exactV sphere)" -v rho=$rho 'BEGIN { printf "%.17g", rho * v }')" 1e-5 &&
        [ "$(count "$dir/0/lagrangian/fluid/positions")" = "$(count "$sphereDir/0/lagrangian/fluid/positions")" ]
    check "sphereDensity/rho$rho: mass $rho V, the fluid of shapes/sphere" $?
done
diff -r "$src/tutorials/sphereDensity/common" "$work/sphereDensity/common" > /dev/null; check "sphereDensity: -quick leaves common/ as shipped" $?
tv=$(cd "$src/tutorials/sphereDensity" && ./terminalVelocity 2>&1); rc=$?
echo "$tv" | sed 's/^/  /'
u1250=$(echo "$tv" | awk '$1 == "rho1250" { print $3 }')
# The paper: its 1250 sphere, U_t = 13.15 nu / d (Table 5), is 9.21 % above (37)-(38).
[ $rc -eq 0 ] && near "$u1250" "$(awk 'BEGIN { printf "%.17g", 13.15 * 1e-5 / 2.5e-3 / 1.0921 }')" 1e-3
check "terminalVelocity: U_t (37)-(38) at rho_s 1250 = $u1250 m/s, the paper's Re 13.15 less 9.21 % (0.1 %)" $?
# (37)-(38) against gcsphDrag's Morrison (38): a synthetic series (a ramp to U_inf by
# 0.05 s, then U_inf) with F_D = the buoyant weight on the plateau must give
# C_D (36) = C_D (37) = (38) at its Re.
for rho in 1100 1250 1500; do
    u=$(echo "$tv" | awk -v c=rho$rho '$1 == c { print $3 }')
    dir="$work/sphereDensity/rho$rho/postProcessing/solids/0"; mkdir -p "$dir"
    awk -v U="$u" -v rhoS=$rho -v pi=$pi 'BEGIN { r = 1.25e-3; V = 4 / 3 * pi * r^3; A = pi * r * r; F = (rhoS - 1000) * V * 9.81
        print "# gcsph solids series 1: one rigid body, SI units, world frame, moments about the centre of mass"
        printf "# body sphere\n# density %.17g\n# volume %.17g\n# mass %.17g\n", rhoS, V, rhoS * V
        printf "# projectedArea %.17g\n# characteristicLength 0.0025\n# rhoFluid 1000\n# nu 1e-05\n# gravity 0 -9.81 0\n", A
        print "# time x y z qw qx qy qz Ux Uy Uz omegax omegay omegaz Fpx Fpy Fpz Fvx Fvy Fvz Fcx Fcy Fcz Mpx Mpy Mpz Mvx Mvy Mvz Mcx Mcy Mcz"
        for (i = 0; i <= 40; ++i) { t = 0.01 * i; s = U * (t < 0.05 ? t / 0.05 : 1); f = F * (s / U)^2
            printf "%.17g 0.0075 %.17g 0.0075 1 0 0 0 0 %.17g 0 0 0 0 0 %.17g 0 0 %.17g 0 0 0 0 0 0 0 0 0 0 0 0 0\n",
                   t, 0.04 - U * t, -s, 0.6 * f, 0.4 * f } }' > "$dir/sphere.dat"
    (cd "$work/sphereDensity/rho$rho" && gcsphDrag -noBanner > "$work/log.drag" 2>&1) &&
        awk '/^#/ { n = split(substr($0, 3), h, " "); for (k = 1; k <= n; ++k) c[h[k]] = k; next }
             { d1 = $c["C_D37"] / $c["C_DMorrison"] - 1; d2 = $c["C_D36"] / $c["C_D37"] - 1
               exit !(d1 < 1e-6 && d1 > -1e-6 && d2 < 2e-3 && d2 > -2e-3) }' "$work/sphereDensity/rho$rho/postProcessing/drag/0/sphere.dat"
    check "terminalVelocity: at rho_s $rho, U = $u m/s balances (37) with gcsphDrag's (38) (1e-6)" $?
done
(cd "$work/sphereDensity" && source "$src/bin/tools/gcsphFunctions" && source "$src/bin/tools/gcsphSingleBody" &&
    singleBodyResults rho1100 rho1250 rho1500) > "$work/results" 2>&1
cat "$work/results" | sed 's/^/  /'
# (4 significant digits in the table: 1e-3)
awk '$1 == "rho1250" { q = $7 / $6 / 5 } $1 == "rho1500" { p = $7 / $6 / 3 }
     END { exit !(q > 0.999 && q < 1.001 && p > 0.999 && p < 1.001) }' "$work/results" &&
    [ "$(grep -c '^rho1' "$work/results")" = 3 ]
check "results table: every case, C_D in the paper's convention = rho_s / (rho_s - rho_f) C_D (37)" $?
checkPlotSettling "$work/sphereDensity" sphereDensity "$work/log.plot"

# -------------------------------------------------------------------------- ringConfinement
newFamily ringConfinement
for c in half twoThirds full; do gcsphDictionary "$work/ringConfinement/$c/system/particleDict" -entry writeFormat -set ascii > /dev/null; done
(cd "$work/ringConfinement" && ./Allrun -quick -pre half twoThirds > "$work/log.ring" 2>&1); check "ringConfinement: Allrun -quick -pre" $?
checkCase ringConfinement half ring 7.5e-3
checkCase ringConfinement twoThirds ring 10e-3
[ "$(gcsphDictionary "$src/tutorials/ringConfinement/full/system/particleDict" -entry domain/max)" = "(15e-3 50e-3 15e-3)" ] &&
    diff <(sed 1,4d "$src/tutorials/ringConfinement/full/constant/solidsDict") <(sed 1,4d "$src/tutorials/shapes/ring/constant/solidsDict") > /dev/null
check "ringConfinement/full: the box and the ring of shapes/ring" $?

echo "shapeTutorialsTest: $fails failed"
[ $fails -eq 0 ]
