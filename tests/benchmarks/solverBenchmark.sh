#!/usr/bin/env bash
# Issue 7's solver benchmark, one run on the GPU machine (the device tool, .device-carry
# carried; the binaries are built here by tests/gpu/prepareDeviceCarry.sh, since that
# machine has no VTK, assimp or Boost libraries to build with):
#   1. the copy bandwidth and the fp32 rate of the card (deviceBandwidth), for the floor;
#   2. CPU against CUDA on the same short run (tests/gpu/compareBackends.sh, float);
#   3. the lid-driven cavity (periodic z, B = 0.1, the full scheme of the tutorial) at
#      about 10^5, 10^6 and 4 x 10^6 fluid particles, each precision and support given,
#      STEPS steps each with `gcsphSolve -profile`;
# and prints one table: particles, precision, support, ms per step, particle-steps per
# second, device memory per particle, the floor and the fraction of it reached.
#
# The floor (bytes that must move per particle-step over the measured copy bandwidth):
# per stage, three dependent neighbour sweeps over the CSR list (B, Bhat, grad u and lap u
# need only x, V, u; grad p and L1 of (14) need the boundary values (25)/(27), which need
# lap u; L2 of (14) needs a_j = grad p_j / rho_j of every neighbour), each reading the list
# (4 B offset + 4 B per neighbour) and each particle's own data once (sweep 1: x, V, u in,
# B, Bhat, grad u, lap u out = 124 B; sweep 2: x, V, p, rho, B, Bhat in, a and L1 out = 88 B;
# sweep 3: x, V, a, B in, d rho/dt out = 56 B), a boundary sweep over ~10 % of the particles
# and the stage update (60 B); two stages; shifting (a sweep, 92 B of fields); the list
# build (positions twice, the list written) and the sort (every field gathered, ~250 B).
# Neighbours per particle: 4/3 pi s^3 - 1 for support s delta0. Neighbour data is assumed
# to come from cache (particles sorted by cell), so this is a floor, not a model.
# The arithmetic floor (flops per particle-step over the measured fp32 rate), per neighbour
# pair (an FMA is 2 flops; rij, r^2, sqrt and the kernel's dW/dr, ~25, in each pass):
# correction (10)-(11) 185, counted from CorrectionSums::addPair (e = rij/r, the 6 + 10 +
# 10 + 15 moment sums); the others estimated from the number of sums each pass keeps, not
# counted instruction by instruction: grad u + lap u 65, grad p + L1 35, continuity L2 35,
# the boundary pass 60 over ~10 % of the particles; twice (two stages); shifting 30; the
# list build 45 (rij, r^2 and the test, ~9, for each of ~2.5 candidates per neighbour,
# counted and filled): 727 flops per neighbour per particle-step. The floor is the larger.
# Double rows use the same fp32 rate, which understates their arithmetic floor.
# Then the variants, each measured twice in turn (A B A B) on the 10^6 float support 3
# cavity: the kernels specialised on the scene against the general path on the paper's
# cavity (symmetry planes on z, no periodic axis: sphSchemes specialisedKernels yes | no),
# the neighbour search's cells per support radius 2 against 1 (the table's periodic
# cavity: neighbourCellsPerSupport), the stored list in slices against rows (sphSchemes
# neighbourList), and the time folders written on a host thread against
# in the step (controlDict writeInBackground, a write every STEPS/4 steps; the loop's wall
# time, since the writes are host work outside the device stages), what those writes in
# the background cost against a run that writes only at its end, and the neighbour list
# kept over the steps with a skin of 0.1 delta0 against a list built every step (sphSchemes
# neighbourListSkin; the run starts from rest, so the list outlives more steps than in a
# developed flow: the log says how many builds), and the correction tensors B, Bhat (with
# V) at every stage against once per step (sphSchemes correctionTensors: one correction
# pass fewer per step); then with the fluid moving at 1 m/s along z (a list with a skin
# rebuilt every few steps, as in a developed flow) the skin against none, and the
# tutorial's settings against the skin and per-step tensors together; each with the ratio
# of the means.
# Usage: tests/benchmarks/solverBenchmark.sh BIN_DIR
# Environment: STEPS (100), SIZES (fluid particles, "1e5 1e6 4e6"), PRECISIONS ("float
# double"), SUPPORTS ("3 2.4"), OUT (logs; default a temporary folder), CHECK (1: run step 2),
# BACKEND (cuda; cpu runs the same table on the host, e.g. to try the script out),
# VELOCITY_DERIVATIVES (sphSchemes velocityDerivatives: ownPass | correctionPass; default
# the tutorial's), VARIANT_SIZE (fluid particles of the variants, 1e6; 0 skips them),
# VARIANTS (which: "specialised cells layout writes writecost skin perstep skinmoving combined", the
# default, or a subset).
set -uo pipefail
[ $# -ge 1 ] || { sed -n 2,57p "$0"; exit 2; }
bin=$(cd "$1" && pwd)
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${OUT:-$(mktemp -d)}
mkdir -p "$out"
export LD_LIBRARY_PATH=$bin/../lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
steps=${STEPS:-100}
status=0

backend=${BACKEND:-cuda}
"$bin/deviceBandwidth" -backend "$backend" > "$out/bandwidth.txt" 2>&1 || { cat "$out/bandwidth.txt"; exit 1; }
gbs=$(grep -oE 'copy bandwidth [0-9.]+' "$out/bandwidth.txt" | grep -oE '[0-9.]+$')
gflops=$(grep -oE 'fp32 rate [0-9.]+' "$out/bandwidth.txt" | grep -oE '[0-9.]+$')
echo "== $(grep '^device' "$out/bandwidth.txt"); copy bandwidth $gbs GB/s, fp32 rate $gflops GFLOP/s"
if [ "${CHECK:-1}" = 1 ] && [ "$backend" = cuda ]; then
    "$root/tests/gpu/compareBackends.sh" "$bin" "$out/compare" float || status=1
fi

rows=()
work=$(mktemp -d)
# runCavity NAME SIZE PRECISION SUPPORT [FILE:KEY=VALUE...]: fills and runs the cavity;
# sets ms (per step over all stages), wallMs (per step, wall time of the loop: writes
# included), particles and bpp (device bytes per particle).
runCavity() {
    local name=$1 size=$2 precision=$3 support=$4 n delta0 c log kv
    shift 4
    # n x n x n/10 lattice sites in the 1 x 1 x 0.1 cavity: n a multiple of 10 near (10 N)^(1/3).
    n=$(awk -v N="$size" 'BEGIN { n = 10 * int(exp(log(10 * N) / 3) / 10 + 0.5); print n }')
    delta0=$(awk -v n="$n" 'BEGIN { printf "%.15g", 1 / n }')
    c=$work/$name
    rm -rf "$c" && cp -r "$root/tutorials/cavity" "$c"
    set_() { "$bin/gcsphDictionary" "$c/$1" -entry "$2" -set "$3" > /dev/null; }
    set_ system/particleDict delta0 "$delta0"
    set_ system/sphSchemes support "$support"
    set_ system/controlDict precision "$precision"
    set_ system/controlDict backend "$backend"
    set_ system/controlDict writeVTK no
    [ -z "${VELOCITY_DERIVATIVES:-}" ] || set_ system/sphSchemes velocityDerivatives "$VELOCITY_DERIVATIVES"
    # (24) with courantFactor 0.1, cs 10, expected max speed 1: dt = 0.1 delta0 / 11.
    set_ system/controlDict endTime "$(awk -v d="$delta0" -v s="$steps" 'BEGIN { printf "%.12g", s * 0.1 * d / 11 }')"
    set_ system/controlDict writeInterval 1000
    for kv in "$@"; do set_ "${kv%%:*}" "$(echo "${kv#*:}" | cut -d= -f1)" "${kv#*=}"; done
    ms=nan wallMs=nan particles=0 bpp=-
    "$bin/gcsphFillFluid" -case "$c" -noBanner > "$out/$name-fill.log" 2>&1 || { status=1; tail -3 "$out/$name-fill.log"; return; }
    log=$out/$name-solve.log
    "$bin/gcsphSolve" -case "$c" -profile -noBanner > "$log" 2>&1 || { status=1; tail -3 "$log"; }
    particles=$(grep -oE '[0-9]+ particles \(' "$log" | head -1 | grep -oE '^[0-9]+')
    ms=$(grep -E '^ +all stages' "$log" | awk '{print $4}')
    wallMs=$(grep -E '^ +wall time of the loop' "$log" | awk '{print $7}')
    bpp=$(grep -oE '[0-9]+ bytes per particle' "$log" | grep -oE '^[0-9]+')
    rm -rf "$c"
}
for size in ${SIZES:-1e5 1e6 4e6}; do
    for precision in ${PRECISIONS:-float double}; do
        for support in ${SUPPORTS:-3 2.4}; do
            runCavity "cavity-$size-$precision-$support" "$size" "$precision" "$support"
            rows+=("$(awk -v N="${particles:-0}" -v p="$precision" -v s="$support" -v ms="${ms:-nan}" -v b="${bpp:--}" -v g="$gbs" -v gf="${gflops:-0}" 'BEGIN {
                nb = 4 / 3 * 3.14159265 * s * s * s - 1; list = 4 + 4 * nb
                stage = list + 124 + list + 88 + list + 56 + 0.1 * list + 60
                bytes = 2 * stage + (list + 92) + (24 + list) + 250
                byteMs = N * bytes / (g * 1e9) * 1e3
                flops = 727 * nb; flopMs = gf > 0 ? N * flops / (gf * 1e9) * 1e3 : 0  # (no rate measured: bytes only)
                floorMs = byteMs > flopMs ? byteMs : flopMs
                printf "| %d | %s | %s | %.4g | %.3g | %s | %.0f | %.3f | %.0f | %.3f | %.1f %% |", N, p, s, ms, N / (ms * 1e-3), b, bytes, byteMs, flops, flopMs, 100 * floorMs / ms }')")
            echo "${rows[-1]}"  # as it comes, in case the run is cut short
        done
    done
done
echo "== cavity, full scheme, $steps steps (device time over all stages of gcsphSolve -profile), velocityDerivatives ${VELOCITY_DERIVATIVES:-as the tutorial}"
echo "| particles (fluid + boundary) | precision | support [delta0] | ms per step | particle-steps/s | device bytes per particle | floor bytes per particle-step | byte floor ms per step | floor flops per particle-step | flop floor ms per step (fp32 rate) | fraction of the floor (the larger) |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
printf '%s\n' "${rows[@]}"

# The variants: A B A B, then the ratio of the means (B / A: above 1, A is faster).
vsize=${VARIANT_SIZE:-1e6}
want() { case " ${VARIANTS:-specialised cells layout writes writecost skin perstep skinmoving combined} " in *" $1 "*) return 0 ;; esac; return 1; }
variant() { # metric (ms | wallMs), title, A label, B label, then A's settings, "--", B's settings
    local metric=$1 title=$2 la=$3 lb=$4 a=() b=() k msA=() msB=()
    shift 4
    while [ $# -gt 0 ] && [ "$1" != -- ]; do a+=("$1"); shift; done
    shift
    b=("$@")
    for k in 1 2; do
        runCavity "variant-a$k" "$vsize" float 3 "${a[@]}"; msA+=("${!metric}")
        runCavity "variant-b$k" "$vsize" float 3 "${b[@]}"; msB+=("${!metric}")
    done
    echo "| $title, $particles particles, $([ "$metric" = ms ] && echo "device time" || echo "wall time") | $la ${msA[*]} ms | $lb ${msB[*]} ms | $(awk -v a1="${msA[0]}" -v a2="${msA[1]}" -v b1="${msB[0]}" -v b2="${msB[1]}" 'BEGIN { printf "%.3f", (b1 + b2) / (a1 + a2) }') |"
}
if [ "$vsize" != 0 ]; then
    echo "== variants: float, support 3, $steps steps each, A B A B (ms per step: device time over all stages, or the loop's wall time)"
    echo "| case | A | B | B / A |"
    echo "| --- | --- | --- | --- |"
    sym=(constant/boundaryConditions:zMin/type=symmetry constant/boundaryConditions:zMax/type=symmetry)
    want specialised && variant ms "paper's cavity (symmetry z)" specialised general "${sym[@]}" system/sphSchemes:specialisedKernels=yes \
        -- "${sym[@]}" system/sphSchemes:specialisedKernels=no
    want cells && variant ms "cavity (periodic z)" "2 cells/R" "1 cell/R" system/sphSchemes:neighbourCellsPerSupport=2 \
        -- system/sphSchemes:neighbourCellsPerSupport=1
    want layout && variant ms "cavity (periodic z)" "list in slices" "list in rows" system/sphSchemes:neighbourList=slices \
        -- system/sphSchemes:neighbourList=rows
    writes=(system/controlDict:writeControl=timeStep system/controlDict:writeInterval=$(( steps / 4 > 0 ? steps / 4 : 1 )))
    want writes && variant wallMs "cavity (periodic z), a write every $(( steps / 4 > 0 ? steps / 4 : 1 )) steps" "in the background" "in the step" \
        "${writes[@]}" system/controlDict:writeInBackground=yes -- "${writes[@]}" system/controlDict:writeInBackground=no
    want writecost && variant wallMs "cavity (periodic z), writes in the background" "a write at the end" \
        "a write every $(( steps / 4 > 0 ? steps / 4 : 1 )) steps" -- "${writes[@]}" system/controlDict:writeInBackground=yes
    want skin && variant ms "cavity (periodic z)" "list every step" "skin 0.1 delta0" \
        system/sphSchemes:neighbourListSkin=0 -- system/sphSchemes:neighbourListSkin=0.1
    want perstep && variant ms "cavity (periodic z)" "B, Bhat per stage" "B, Bhat per step" \
        system/sphSchemes:correctionTensors=perStage -- system/sphSchemes:correctionTensors=perStep
    # In motion: the fluid started at U = (0 0 1) m/s along the periodic z axis (a uniform
    # translation of 0.0091 delta0 a step, as a developed cavity's fastest particles), so a
    # skin of 0.1 delta0 is rebuilt about every 5 steps instead of once.
    moving=("system/particleDict:fluidRegions/cavity/U=(0 0 1)")
    want skinmoving && variant ms "cavity (periodic z), fluid moving at 1 m/s" "list every step" "skin 0.1 delta0" \
        "${moving[@]}" system/sphSchemes:neighbourListSkin=0 -- "${moving[@]}" system/sphSchemes:neighbourListSkin=0.1
    want combined && variant ms "cavity (periodic z), fluid moving at 1 m/s" "the tutorial's settings" \
        "skin 0.1 delta0 + B, Bhat per step" "${moving[@]}" -- "${moving[@]}" system/sphSchemes:neighbourListSkin=0.1 \
        system/sphSchemes:correctionTensors=perStep
fi
rm -rf "$work"
exit $status
