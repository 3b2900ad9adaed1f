#!/usr/bin/env bash
# gcsphSolve through its command line on the cavity at delta0 = 0.05 (20 x 20 x 2):
# -help, a short run (time folders, clouds, diagnostics, settings in the log), the
# restart (endTime T in one go against T/2 then startFrom latestTime to T: the files must
# be equal byte for byte), SIGTERM (the step finishes, the time is written, exit 0), an
# instability (clear message, exit 1, last good time kept), bad input, and the scheme's
# switches (wallViscousTerm, shifting boundaries, laplacianCorrection), the mass correction's
# stability number (logged; warned and named in the stop above its bound), and the writes in the
# background (the same files as in the step; a failed background write stops the run).
# Usage: gcsphSolveTest.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
solve="$bin/gcsphSolve"; fill="$bin/gcsphFillFluid"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../common/checks.sh"
newCase() { # dir
    rm -rf "$1"; cp -r "$src/tutorials/cavity" "$1"
    sed -i 's/^delta0 .*/delta0      0.05;/' "$1/system/particleDict"
    # The paper's symmetry planes on z (the tutorial's periodic z needs a period of 2R = 0.3 at
    # delta0 = 0.05): these checks use the symmetry layers.
    sed -i 's/type periodic;/type symmetry;/' "$1"/constant/boundaryConditions
    # Gamma 10, 20 steps: far from the coarse cavity's instability (tutorials/cavity/README.md).
    sed -i 's/Gamma .*/Gamma 10;/' "$1/system/sphSchemes"
    local cd="$1/system/controlDict"
    setKey "$cd" deltaT 0.0005; setKey "$cd" endTime 0.01; setKey "$cd" writeControl timeStep
    setKey "$cd" writeInterval 10; setKey "$cd" writeFormat binary; setKey "$cd" precision double
    setKey "$cd" backend cpu
    "$fill" -case "$1" > "$1/log.fill" 2>&1 || { echo "gcsphFillFluid failed"; cat "$1/log.fill"; exit 1; }
}

# runWith NAME FILE KEY VALUE: a new case with one setting changed, run; its status.
runWith() {
    newCase "$work/$1"
    setKey "$work/$1/$2" "$3" "$4"
    "$solve" -case "$work/$1" > "$work/$1/log" 2>&1
}
# refusedChoice NAME KEY BAD CHOICE: sphSchemes KEY set to BAD stops the solver with an
# error that names KEY and lists CHOICE among the allowed values.
refusedChoice() {
    runWith "$1" system/sphSchemes "$2" "$3"
    [ $? -ne 0 ] && grep -q "$2" "$work/$1/log" && grep -q "$4" "$work/$1/log"
}
# sameAsOne NAME: the case wrote the run "one"'s diagnostics and time folders, byte for byte.
sameAsOne() {
    cmp -s "$work/one/postProcessing/diagnostics/0/diagnostics.dat" "$work/$1/postProcessing/diagnostics/0/diagnostics.dat" &&
        diff -r "$work/one/0.005" "$work/$1/0.005" > /dev/null && diff -r "$work/one/0.01" "$work/$1/0.01" > /dev/null
}

"$solve" -help > "$work/help" 2>&1; check "-help exits 0" $?
grep -q -- "-backend" "$work/help"; check "-help lists -backend" $?

# One run to 0.01 (20 steps).
newCase "$work/one"
"$solve" -case "$work/one" > "$work/one/log" 2>&1; check "runs 20 steps" $?
[ -f "$work/one/0.005/lagrangian/fluid/positions" ] && [ -f "$work/one/0.01/lagrangian/boundary/p" ]; check "writes times 0.005 and 0.01" $?
for f in positions U p rho mass kind; do [ -f "$work/one/0.01/lagrangian/fluid/$f" ] || false; done; check "fluid cloud fields" $?
for f in positions U p rho mass kind n dS bodyId; do [ -f "$work/one/0.01/lagrangian/boundary/$f" ] || false; done; check "boundary cloud fields" $?
dat="$work/one/postProcessing/diagnostics/0/diagnostics.dat"
[ "$(grep -vc '^#' "$dat")" = "2" ]; check "diagnostics: one row per write" $?
grep -q "^0.01 " "$dat"; check "diagnostics row of time 0.01" $?
# The fluid's mean density (10th column, named in the header) of a lattice that starts at
# rest at rho0: within 1e-3 of 1 after 20 steps, and in the log's write line too.
awk '/^# time/ { ok = $11 == "meanRho/rho0" } !/^#/ { m = $10 - 1; if (m < 0) m = -m; if (!(NF == 10 && m < 1e-3)) ok = 0 } END { exit !ok }' "$dat"
check "diagnostics: the fluid's mean rho/rho0, near 1" $?
grep -qE "^Wrote time 0.01: .*\] \(mean [0-9.]+\), fallbacks" "$work/one/log"; check "mean rho/rho0 in the write line" $?
grep -qE "maxDensityVariation +0.1 +\(default\)" "$work/one/log"; check "settings logged with defaults" $?
grep -q "particle-steps/s" "$work/one/log" && grep -q "ETA" "$work/one/log"; check "progress lines" $?
grep -q "guard interventions" "$work/one/log"; check "guard count per write" $?

# controlDict writeInBackground (yes in the tutorial and by default): the time folders are written on a host
# thread while the steps go on; "no" writes them in the step. The files are the same, byte
# for byte, and both logs report each write.
grep -qE "writeInBackground +yes$" "$work/one/log"; check "writeInBackground yes (the tutorial's), logged" $?
runWith fgWrite system/controlDict writeInBackground no; check "writeInBackground no runs" $?
sameAsOne fgWrite; check "writeInBackground no: the same time folders and diagnostics, byte for byte" $?
for l in "$work/one/log" "$work/fgWrite/log"; do
    grep -q "^Wrote time 0.005: " "$l" && grep -q "^Wrote time 0.01: " "$l" || false
done; check "both logs report each write" $?
# A write that fails on the write thread (files limited to 10 KiB: the positions field is
# 19.8 KB) stops the run with the error naming the time and the file, exit 1; the start
# time is untouched and no half-written folder or temporary is left.
newCase "$work/bgFail"
sum0=$(cd "$work/bgFail/0" && find . -type f -exec md5sum {} + | sort)
( trap '' XFSZ; ulimit -f 10; exec "$solve" -case "$work/bgFail" ) > "$work/bgFail/log" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "time 0.005 was not written" "$work/bgFail/log" && grep -q "lagrangian/fluid/positions" "$work/bgFail/log"
check "a failed background write is the run's error (exit $rc)" $?
[ ! -e "$work/bgFail/0.005" ] && [ -z "$(cd "$work/bgFail" && ls -A | grep '^\.')" ] &&
    [ "$(cd "$work/bgFail/0" && find . -type f -exec md5sum {} + | sort)" = "$sum0" ]
check "after the failed write: no 0.005, no temporary, 0/ unchanged" $?

# The same run split in two: to 0.005, then startFrom latestTime to 0.01.
newCase "$work/split"
setKey "$work/split/system/controlDict" endTime 0.005
"$solve" -case "$work/split" > "$work/split/log1" 2>&1; check "first half" $?
setKey "$work/split/system/controlDict" endTime 0.01
setKey "$work/split/system/controlDict" startFrom latestTime
"$solve" -case "$work/split" > "$work/split/log2" 2>&1; check "restart from latestTime" $?
grep -q "starting from time 0.005" "$work/split/log2"; check "restart starts at 0.005" $?
diff -r "$work/one/0.01" "$work/split/0.01" > /dev/null; check "split run equals one run, byte for byte" $?
[ -f "$work/split/postProcessing/diagnostics/0.005/diagnostics.dat" ]; check "restart diagnostics under postProcessing/diagnostics/0.005" $?

# SIGTERM: finish the step, write the current time, exit 0.
newCase "$work/sig"
setKey "$work/sig/system/controlDict" endTime 10
"$solve" -case "$work/sig" > "$work/sig/log" 2>&1 &
pid=$!
for _ in $(seq 1 300); do grep -q "Step " "$work/sig/log" 2>/dev/null && break; sleep 0.05; done
kill -TERM $pid; wait $pid; rc=$?
[ $rc -eq 0 ]; check "SIGTERM exits 0" $?
grep -q "Stop requested" "$work/sig/log"; check "SIGTERM: message" $?
latest=$(ls "$work/sig" | grep -E '^[0-9.e-]+$' | sort -g | tail -1)
[ "$latest" != "0" ] && [ -f "$work/sig/$latest/lagrangian/fluid/positions" ]; check "SIGTERM: time $latest written" $?

# Instability: a speed of sound below the lid speed must stop the run (cavitation of a
# wall, or |u| > cs in the fluid), naming the particle.
newCase "$work/bad"
sed -i 's/^cs .*/cs 0.5;/' "$work/bad/constant/transportProperties"
setKey "$work/bad/system/controlDict" endTime 1
"$solve" -case "$work/bad" > "$work/bad/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "went unstable at step" "$work/bad/log" && grep -qE "(fluid|boundary) particle [0-9]+ at" "$work/bad/log"; check "instability: message and exit 1" $?
[ -z "$(ls -A "$work/bad" | grep -E '^\.')" ] && [ -f "$work/bad/0/lagrangian/fluid/positions" ]; check "instability: time 0 intact, no temporary left" $?

# The mass correction's stability number (sph/MassCorrectionStability.hpp): Gamma 10 at
# cs dt / delta0 = 0.1 logs N = 0.1 without a warning; Gamma 50 (N = 0.5, the lattice's
# bound) is warned at the start and goes unstable at the corner within the 20 steps, its
# stop naming the number instead of the generic advice.
grep -q "mass correction (14): Gamma (cs dt / delta0)^2 = 0.1, stable on a regular lattice up to 0.5" "$work/one/log" &&
    ! grep -q "gcsph warning: mass correction" "$work/one/log"
check "mass correction number logged (0.1), no warning" $?
newCase "$work/mcHigh"
sed -i 's/Gamma .*/Gamma 50;/' "$work/mcHigh/system/sphSchemes"
"$solve" -case "$work/mcHigh" > "$work/mcHigh/log" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "gcsph warning: mass correction (14): Gamma (cs dt / delta0)^2 = 0.5, .*above 0.3" "$work/mcHigh/log" &&
    grep -q "went unstable at step .*Gamma (cs dt / delta0)^2 = 0.5 is above 0.3 (warned at the start)" "$work/mcHigh/log"
ok=$?
check "mass correction at N = 0.5: warned, unstable within 20 steps, the stop names N (exit $rc)" $ok
grep -q "Reduce deltaT (courantFactor), raise cs" "$work/bad/log"; check "other instabilities keep the generic advice" $?

# Bad input.
newCase "$work/typo"
echo "endTmie 1;" >> "$work/typo/system/controlDict"
"$solve" -case "$work/typo" > "$work/typo/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "endTmie" "$work/typo/log"; check "unknown controlDict key is an error" $?
"$solve" -case "$work/nonexistent" > "$work/log" 2>&1; [ $? -ne 0 ]; check "missing case is an error" $?

# constant/g: the body force reaches the fluid only with applyToFluid yes.
gDict() { # dir, entries
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object g; }\n%s\n' "$2" > "$1/constant/g"
}
newCase "$work/gOff"
gDict "$work/gOff" "g (0 -9.81 0);"
"$solve" -case "$work/gOff" > "$work/gOff/log" 2>&1; check "constant/g without applyToFluid runs" $?
grep -q "Settings of constant/g" "$work/gOff/log" && grep -q "applyToFluid  false  (default)" "$work/gOff/log"
check "constant/g settings logged, applyToFluid off by default" $?
newCase "$work/gOn"
gDict "$work/gOn" "g (0 -9.81 0); applyToFluid yes;"
"$solve" -case "$work/gOn" > "$work/gOn/log" 2>&1; check "constant/g with applyToFluid runs" $?
! diff -q "$work/gOff/0.01/lagrangian/fluid/U" "$work/gOn/0.01/lagrangian/fluid/U" > /dev/null
check "applyToFluid yes changes the flow" $?
diff -q "$work/gOff/0.01/lagrangian/fluid/U" "$work/one/0.01/lagrangian/fluid/U" > /dev/null
check "applyToFluid no leaves the flow as without constant/g" $?
newCase "$work/gBad"
gDict "$work/gBad" "applyToFluid yes;"
"$solve" -case "$work/gBad" > "$work/gBad/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "constant/g" "$work/gBad/log" && grep -q "'g'" "$work/gBad/log"; check "constant/g without g is an error naming the file" $?

# sphSchemes wallViscousTerm: where the viscous term of (25) comes from.
for v in boundary fluidMean; do
    newCase "$work/visc-$v"
    setKey "$work/visc-$v/system/sphSchemes" wallViscousTerm $v
    "$solve" -case "$work/visc-$v" > "$work/visc-$v/log" 2>&1; check "wallViscousTerm $v runs" $?
    grep -qE "wallViscousTerm +$v" "$work/visc-$v/log"; check "wallViscousTerm $v logged" $?
done
! diff -q "$work/visc-boundary/0.01/lagrangian/boundary/p" "$work/visc-fluidMean/0.01/lagrangian/boundary/p" > /dev/null
check "wallViscousTerm fluidMean and boundary give different wall pressures" $?
refusedChoice viscBad wallViscousTerm fluid fluidMean
check "unknown wallViscousTerm is an error listing the choices" $?

# sphSchemes symmetryPlanes: the fluid's sums at the symmetry z planes over the layer
# (default) or the mirrored domain (sph/MirroredNeighbourView.hpp): another run, logged;
# an unknown choice is refused.
newCase "$work/mirror"
setKey "$work/mirror/system/sphSchemes" symmetryPlanes mirror
"$solve" -case "$work/mirror" > "$work/mirror/log" 2>&1 && grep -qE "symmetryPlanes +mirror" "$work/mirror/log" &&
    grep -qE "symmetryPlanes +layer +\(default\)" "$work/one/log"
check "symmetryPlanes mirror runs and is logged" $?
! cmp -s "$work/one/postProcessing/diagnostics/0/diagnostics.dat" "$work/mirror/postProcessing/diagnostics/0/diagnostics.dat"
check "symmetryPlanes mirror gives another run" $?
refusedChoice mirrorBad symmetryPlanes mirrored layer
check "unknown symmetryPlanes is an error listing the choices" $?

# sphSchemes velocityDerivatives: grad u and lap u in their own pass (default) or inside the
# correction pass: a choice of speed, the same run to round-off (kinetic energy at 0.01).
newCase "$work/velCorr"
setKey "$work/velCorr/system/sphSchemes" velocityDerivatives correctionPass
"$solve" -case "$work/velCorr" > "$work/velCorr/log" 2>&1; check "velocityDerivatives correctionPass runs" $?
grep -qE "velocityDerivatives +correctionPass" "$work/velCorr/log" && grep -qE "velocityDerivatives +ownPass" "$work/one/log"
check "velocityDerivatives logged" $?
ke() { awk '!/^#/ && $1 == 0.01 {print $2}' "$1/postProcessing/diagnostics/0/diagnostics.dat"; }
awk -v a="$(ke "$work/one")" -v b="$(ke "$work/velCorr")" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(a > 0 && d <= 1e-8 * a)}'
rc=$?  # before the description's $(...) resets $?
check "velocityDerivatives correctionPass: kinetic energy at 0.01 as ownPass's to 1e-8 ($(ke "$work/one") / $(ke "$work/velCorr"))" $rc

# sphSchemes correctionTensors: B, Bhat and V at every stage (default) or once per step: a
# choice of speed that changes the run by far less than its time error (tests/sph
# FluidStepTest): the kinetic energy at 0.01 as perStage's to 1e-4; the profile shows one
# correction pass per step; an unknown value is an error listing the choices.
newCase "$work/perStep"
setKey "$work/perStep/system/sphSchemes" correctionTensors perStep
"$solve" -case "$work/perStep" -profile > "$work/perStep/log" 2>&1; check "correctionTensors perStep runs" $?
grep -qE "correctionTensors +perStep" "$work/perStep/log" && grep -qE "correctionTensors +perStage" "$work/one/log"
check "correctionTensors logged" $?
awk -v a="$(ke "$work/one")" -v b="$(ke "$work/perStep")" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(a > 0 && d <= 1e-4 * a && d > 0)}'
rc=$?
check "correctionTensors perStep: kinetic energy at 0.01 as perStage's to 1e-4, not the same ($(ke "$work/one") / $(ke "$work/perStep"))" $rc
awk '$1 == "correction" && $2 == "B," { n = $NF } END { exit !(n == 20) }' "$work/perStep/log"
check "correctionTensors perStep: one correction pass per step (20 in 20 steps)" $?
refusedChoice perBad correctionTensors perSecond perStep
check "unknown correctionTensors is an error listing the choices" $?

# sphSchemes specialisedKernels (default yes): these cases have no periodic axis, so they
# take the kernels without the minimum image; "no" takes the general ones, and the two runs
# write the same diagnostics. neighbourCellsPerSupport 1 gives the run of the default 2 to
# round-off (the same pairs, another order), and 4 is an error naming the key.
grep -q "kernels specialised" "$work/one/log"; check "a case without periodic axes takes the specialised kernels" $?
runWith general system/sphSchemes specialisedKernels no; check "specialisedKernels no runs" $?
grep -q "kernels general" "$work/general/log" && sameAsOne general
check "specialisedKernels no: the general kernels, the same diagnostics and time folders" $?
newCase "$work/cells1"
setKey "$work/cells1/system/sphSchemes" neighbourCellsPerSupport 1
"$solve" -case "$work/cells1" > "$work/cells1/log" 2>&1; check "neighbourCellsPerSupport 1 runs" $?
awk -v a="$(ke "$work/one")" -v b="$(ke "$work/cells1")" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(a > 0 && d <= 1e-8 * a)}'
rc=$?
check "neighbourCellsPerSupport 1: kinetic energy at 0.01 as 2's to 1e-8 ($(ke "$work/one") / $(ke "$work/cells1"))" $rc
runWith rows system/sphSchemes neighbourList rows && sameAsOne rows; check "neighbourList rows runs as auto" $?
runWith slices system/sphSchemes neighbourList slices && sameAsOne slices
check "neighbourList slices: the run of rows, byte for byte" $?
grep -q "neighbour list in rows" "$work/one/log" && grep -q "neighbour list in rows" "$work/rows/log" &&
    grep -q "neighbour list in slices" "$work/slices/log"
check "the list's layout logged (auto on the CPU: rows)" $?
runWith listBad system/sphSchemes neighbourList columns; rc=$?
[ $rc -ne 0 ] && grep -q "neighbourList" "$work/listBad/log" && grep -q "slices" "$work/listBad/log"
check "neighbourList columns is an error naming the key and the choices" $?
newCase "$work/cells4"
setKey "$work/cells4/system/sphSchemes" neighbourCellsPerSupport 4
"$solve" -case "$work/cells4" > "$work/cells4/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "neighbourCellsPerSupport" "$work/cells4/log" && grep -q "sphSchemes" "$work/cells4/log"
check "neighbourCellsPerSupport 4 is an error naming the key and the file" $?

# sphSchemes neighbourListSkin: the list kept over the steps (logged, with how often it was
# built); the kinetic energy as the list of every step's to 5e-4 (measured 1.4e-4; not to
# round-off: shifting (17), a sum with a hard cut at R, sees the pairs within R at the
# moved positions, the list of every step those of the step's start;
# tests/sph/NeighbourListSkinTest.cpp: without shifting the same to round-off); split at a
# write, the run equals one run byte for byte (the write renews the list as the restart
# builds it); out of 0..1 an error naming the key.
runWith skin system/sphSchemes neighbourListSkin 0.05; check "neighbourListSkin 0.05 runs" $?
grep -q "kept until a particle has moved half its skin of 0.05 delta0" "$work/skin/log" &&
    builds=$(grep -oE "Neighbour list built [0-9]+ times in 20 steps" "$work/skin/log" | grep -oE "built [0-9]+" | grep -oE "[0-9]+") &&
    [ "$builds" -ge 2 ] && [ "$builds" -lt 20 ] && grep -q "built every step" "$work/one/log"
check "neighbourListSkin: logged, the list built ${builds:-?} times in 20 steps (at least the start and the write)" $?
awk -v a="$(ke "$work/one")" -v b="$(ke "$work/skin")" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(a > 0 && d <= 5e-4 * a)}'
rc=$?
check "neighbourListSkin: kinetic energy at 0.01 as the list of every step's to 5e-4 ($(ke "$work/one") / $(ke "$work/skin"))" $rc
newCase "$work/skinSplit"
setKey "$work/skinSplit/system/sphSchemes" neighbourListSkin 0.05
setKey "$work/skinSplit/system/controlDict" endTime 0.005
"$solve" -case "$work/skinSplit" > "$work/skinSplit/log1" 2>&1 &&
    setKey "$work/skinSplit/system/controlDict" endTime 0.01 &&
    setKey "$work/skinSplit/system/controlDict" startFrom latestTime &&
    "$solve" -case "$work/skinSplit" > "$work/skinSplit/log2" 2>&1 &&
    diff -r "$work/skin/0.01" "$work/skinSplit/0.01" > /dev/null
check "neighbourListSkin: split run equals one run, byte for byte" $?
runWith skinBad system/sphSchemes neighbourListSkin -0.1; rc=$?
[ $rc -ne 0 ] && grep -q "neighbourListSkin must be 0 to 1" "$work/skinBad/log" && grep -q "sphSchemes" "$work/skinBad/log"
check "neighbourListSkin -0.1 is an error naming the key and the file" $?

# sphSchemes shifting/boundaries: mirror (default) or the boundary particles in (17).
newCase "$work/shiftLayer"
sed -i 's/boundaries .*/boundaries particles;/' "$work/shiftLayer/system/sphSchemes"
"$solve" -case "$work/shiftLayer" > "$work/shiftLayer/log" 2>&1; check "shifting boundaries particles runs" $?
grep -qE "shifting/boundaries +particles" "$work/shiftLayer/log" && grep -qE "shifting/boundaries +mirror" "$work/one/log"
check "shifting boundaries logged" $?
! diff -q "$work/shiftLayer/0.01/lagrangian/fluid/positions" "$work/one/0.01/lagrangian/fluid/positions" > /dev/null
check "shifting boundaries particles moves the fluid differently" $?
newCase "$work/shiftBad"
sed -i 's/boundaries .*/boundaries ghost;/' "$work/shiftBad/system/sphSchemes"
"$solve" -case "$work/shiftBad" > "$work/shiftBad/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "boundaries" "$work/shiftBad/log" && grep -q "mirror" "$work/shiftBad/log"
check "unknown shifting boundaries is an error listing the choices" $?

# sphSchemes laplacianCorrection no: Bhat = I (sph/CorrectionSettings.hpp), logged, another
# flow; gradientCorrection no stays an error.
newCase "$work/lapOff"
setKey "$work/lapOff/system/sphSchemes" laplacianCorrection no
"$solve" -case "$work/lapOff" > "$work/lapOff/log" 2>&1; check "laplacianCorrection no runs" $?
grep -qE "laplacianCorrection +no" "$work/lapOff/log" && grep -qE "laplacianCorrection +yes" "$work/one/log"
check "laplacianCorrection logged" $?
! diff -q "$work/lapOff/0.01/lagrangian/fluid/U" "$work/one/0.01/lagrangian/fluid/U" > /dev/null
check "laplacianCorrection no changes the flow" $?
newCase "$work/gradOff"
setKey "$work/gradOff/system/sphSchemes" gradientCorrection no
"$solve" -case "$work/gradOff" > "$work/gradOff/log" 2>&1; rc=$?
[ $rc -ne 0 ] && grep -q "gradientCorrection no" "$work/gradOff/log"; check "gradientCorrection no is an error" $?

if [ $fails -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "all checks passed"
