#!/usr/bin/env bash
# gcsphDrag through its command line, on synthetic series written here: a sphere settling
# as u(t) = U (1 - exp(-t/tau)) to U = 0.05 m/s, held there by a drag 1/2 C_D rho_f A_p u^2
# with C_D = 3 (60 % pressure, 40 % viscous), then slowing down near the bottom after
# t = 0.6 s; gravity is chosen so that the force balance (37) holds at U. gcsphDrag must
# find the window (ends at 0.6 s, starts where the approach is within 1 %: tau ln 100 =
# 0.23 s), U_t, Re = U l_c / nu = 12.5 and C_D; merge a restart; and refuse bad input
# (missing series, no plateau, malformed row) with a clear message and a non-zero exit.
# Usage: gcsphDragTest.sh <bin dir>
set -u
bin=$1
drag="$bin/gcsphDrag"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../common/checks.sh"
# series FILE BODY T0 T1 [mode]: rows every 0.005 s from T0 to T1; mode "ramp" never
# reaches a plateau (tau = 1 s), "garbage" writes a wrong speed (as a superseded run would).
series() {
    mkdir -p "$(dirname "$1")"
    awk -v body="$2" -v t0="$3" -v t1="$4" -v mode="${5:-}" 'BEGIN {
        pi = 3.141592653589793; r = 1.25e-3; rhoS = 1250; rhoF = 1000; nu = 1e-5
        U = 0.05; tau = (mode == "ramp") ? 1 : 0.05; tStop = 0.6; cd = 3
        V = 4 / 3 * pi * r^3; A = pi * r^2
        g = 0.5 * cd * rhoF * U^2 * A / ((rhoS - rhoF) * V)
        print "# gcsph solids series 1: one rigid body, SI units, world frame, moments about the centre of mass"
        print "# body " body
        printf "# density %.17g\n# volume %.17g\n# mass %.17g\n# projectedArea %.17g\n", rhoS, V, rhoS * V, A
        printf "# characteristicLength %.17g\n# rhoFluid %.17g\n# nu %.17g\n# gravity 0 %.17g 0\n", 2 * r, rhoF, nu, -g
        print "# time x y z qw qx qy qz Ux Uy Uz omegax omegay omegaz Fpx Fpy Fpz Fvx Fvy Fvz Fcx Fcy Fcz Mpx Mpy Mpz Mvx Mvy Mvz Mcx Mcy Mcz"
        for (i = int(t0 / 0.005 + 0.5); i <= int(t1 / 0.005 + 0.5); ++i) {
            t = i * 0.005
            s = (t <= tStop) ? U * (1 - exp(-t / tau)) : U * (1 - exp(-tStop / tau)) * exp(-(t - tStop) / 0.02)
            if (mode == "garbage") s = 0.5 * s
            f = 0.5 * cd * rhoF * A * s * s
            printf "%.17g 0.0075 %.17g 0.00125 1 0 0 0 0 %.17g 0 0 0 0 0 %.17g 0 0 %.17g 0 0 0 0 0 0 0 0 0 0 0 0 0\n", \
                   t, 0.04 - U * t, -s, 0.6 * f, 0.4 * f
        }
    }' > "$1"
}
newCase() { rm -rf "$work/c"; mkdir -p "$work/c/system" "$work/c/constant"; }
value() { # file column: the value of a column of the drag table's one row
    awk -v col="$2" '/^#/ { n = split(substr($0, 3), names, " "); next }
                     { for (k = 1; k <= n; ++k) if (names[k] == col) print $k }' "$1"
}
near() { # value expected relative tolerance
    awk -v v="$1" -v e="$2" -v tol="$3" 'BEGIN { d = v - e; if (d < 0) d = -d; exit !(v != "" && d <= tol * (e < 0 ? -e : e)) }'
}
between() { awk -v v="$1" -v a="$2" -v b="$3" 'BEGIN { exit !(v != "" && v >= a && v <= b) }'; }

newCase
series "$work/c/postProcessing/solids/0/sphere.dat" sphere 0 0.8
"$drag" -case "$work/c" -noBanner > "$work/log" 2>&1; check "finds the window of the sphere" $?
out="$work/c/postProcessing/drag/0/sphere.dat"
[ -f "$out" ]; check "writes postProcessing/drag/0/sphere.dat" $?
near "$(value "$out" t1)" 0.6 1e-9; check "window ends where the deceleration starts (0.6 s)" $?
between "$(value "$out" t0)" 0.22 0.28; check "window starts near tau ln 100 = 0.23 s" $?
near "$(value "$out" U_t)" 0.05 0.005; check "U_t = 0.05 m/s within 0.5 %" $?
near "$(value "$out" Re)" 12.5 0.005; check "Re = 12.5 within 0.5 %" $?
near "$(value "$out" C_D36)" 3 0.002; check "C_D (36) = 3 within 0.2 %" $?
near "$(value "$out" C_D37)" 3 0.01; check "C_D (37) = 3 within 1 %" $?
between "$(value "$out" residual37)" -0.01 0.01; check "residual of (37) within 1 %" $?
near "$(value "$out" F_Dpressure)" "$(awk -v f="$(value "$out" F_D)" 'BEGIN { printf "%.17g", 0.6 * f }')" 1e-9
check "pressure part 60 % of F_D" $?
# Morrison (38) at the Re found.
morrison=$(awk -v re="$(value "$out" Re)" 'BEGIN { a = re / 5; b = re / 2.63e5; c = re / 1e6
    printf "%.17g", 24 / re + 2.6 * a / (1 + a^1.52) + 0.411 * b^-7.94 / (1 + b^-8) + 0.25 * c / (1 + c) }')
near "$(value "$out" C_DMorrison)" "$morrison" 1e-9; check "Morrison (38) at Re" $?
grep -q "^sphere .*" "$work/log"; check "table on stdout" $?

# -window overrides the search.
"$drag" -case "$work/c" -noBanner -window 0.3 0.5 > "$work/log" 2>&1; check "-window T0 T1" $?
near "$(value "$out" t0)" 0.3 1e-9 && near "$(value "$out" t1)" 0.5 1e-9; check "window 0.3 to 0.5 used" $?
"$drag" -case "$work/c" -noBanner -characteristicLength 5e-3 > "$work/log" 2>&1
near "$(value "$out" Re)" 25 0.005; check "-characteristicLength sets l_c of Re" $?

# A restart at 0.4: the first run's rows after 0.4 are superseded (garbage here), the
# merged series gives the same window and values.
newCase
series "$work/c/postProcessing/solids/0/sphere.dat" sphere 0 0.4
series "$work/c/postProcessing/solids/0/tail.dat" sphere 0.405 0.5 garbage
sed -n '/^[0-9]/p' "$work/c/postProcessing/solids/0/tail.dat" >> "$work/c/postProcessing/solids/0/sphere.dat"
rm "$work/c/postProcessing/solids/0/tail.dat"
series "$work/c/postProcessing/solids/0.4/sphere.dat" sphere 0.4 0.8
"$drag" -case "$work/c" -noBanner > "$work/log" 2>&1; check "merges a restart" $?
near "$(value "$out" U_t)" 0.05 0.005 && near "$(value "$out" t1)" 0.6 1e-9; check "the restart's rows win" $?
"$drag" -case "$work/c" -noBanner -startTime 0 > "$work/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "no plateau of the settling speed" "$work/log"; check "-startTime 0 reads the first run alone" $?

expectError() { # description, expected message fragment, gcsphDrag arguments...
    local what=$1 message=$2; shift 2
    "$drag" -noBanner "$@" > "$work/log" 2>&1; local rc=$?
    [ $rc -ne 0 ] && grep -qF -- "$message" "$work/log"; local r=$?
    [ $r -ne 0 ] && { echo "  exit $rc, expected: $message"; echo "  got:"; sed 's/^/    /' "$work/log"; }
    check "$what" $r
}
newCase
expectError "no series at all" "postProcessing/solids has no start-time folders" -case "$work/c"
series "$work/c/postProcessing/solids/0/sphere.dat" sphere 0 0.8
expectError "missing body" "no series of body 'cube' (cube.dat) in the folders 0 of" -case "$work/c" -body cube
expectError "unknown start time" "-startTime 7: no folder" -case "$work/c" -startTime 7
expectError "not a case" "case directory '$work/nothing' does not exist" -case "$work/nothing"
expectError "bad tolerance" "-tolerance must be in (0, 1)" -case "$work/c" -tolerance 0
expectError "one time for -window" "-window takes two times T0 T1, found 1" -case "$work/c" -window 0.3
expectError "empty -window" "holds 0 row(s) of the series" -case "$work/c" -window 0.901 0.95
series "$work/c/postProcessing/solids/0/cube.dat" cube 0 0.5 ramp
expectError "no plateau (still accelerating)" "body 'cube' (" -case "$work/c"
grep -qF "no plateau of the settling speed" "$work/log" && grep -qF "still accelerating" "$work/log"
check "no plateau: says the body is still accelerating" $?
rm -f "$out"
"$drag" -case "$work/c" -noBanner > /dev/null 2>&1
[ -f "$out" ]; check "the other bodies are still written" $?
rm "$work/c/postProcessing/solids/0/cube.dat"
f="$work/c/postProcessing/solids/0/sphere.dat"
sed -i '20s/ 0.00125 / 0.00125 0 /' "$f"
expectError "row of the wrong length" "sphere.dat:20:1: error: row of 33 values, expected 32" -case "$work/c"
series "$f" sphere 0 0.8
sed -i '30s/ 0.0075 / 0.00x75 /' "$f"
col=$(awk 'NR == 30 { print length($1) + 2 }' "$f")
expectError "malformed number" "sphere.dat:30:$col: error: column x: expected a number, found '0.00x75'" -case "$work/c"
series "$f" sphere 0 0.8
sed -i '40s/^[^ ]* /nan /' "$f"
expectError "NaN in a row" "sphere.dat:40:1: error: column time is nan" -case "$work/c"
"$drag" -help > "$work/log" 2>&1 && grep -q -- "-tolerance" "$work/log"; check "-help" $?

echo "$fails failed"
[ $fails -eq 0 ]
