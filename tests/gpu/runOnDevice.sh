#!/usr/bin/env bash
# Runs on the GPU machine (the device tool), from the repository root, with .device-carry
# carried (tests/gpu/prepareDeviceCarry.sh): every test executable (the CUDA cases compare
# with the CPU back-end on the same input), the cavity check on both back-ends, then the
# benchmarks. Logs go to $OUT; a summary is printed last.
set -uo pipefail
out=${OUT:-/tmp/gcsph-device}
mkdir -p "$out"
bin=$PWD/.device-carry/bin
export LD_LIBRARY_PATH=$PWD/.device-carry/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
nvidia-smi --query-gpu=name,driver_version,memory.total,clocks.max.sm --format=csv,noheader > "$out/gpu.txt" 2>&1
echo "GPU: $(cat "$out/gpu.txt")"
summary=()
status=0
for t in "$bin"/*Test "$bin"/*Tests; do
    [ -x "$t" ] || continue
    name=$(basename "$t")
    "$t" --gtest_brief=1 > "$out/$name.log" 2>&1
    rc=$?
    passed=$(grep -oE '\[  PASSED  \] [0-9]+' "$out/$name.log" | grep -oE '[0-9]+$')
    skipped=$(grep -oE '\[  SKIPPED \] [0-9]+' "$out/$name.log" | head -1 | grep -oE '[0-9]+$')
    # Each failed test's own line ("[  FAILED  ] Name (N ms)"; --gtest_brief prints no list).
    failed=$(grep -E '^\[  FAILED  \] .* \([0-9]+ ms\)$' "$out/$name.log" | sort -u | wc -l)
    summary+=("$(printf '%-30s rc=%d passed=%s skipped=%s failed=%s' "$name" "$rc" "${passed:-0}" "${skipped:-0}" "${failed:-0}")")
    if [ $rc -ne 0 ]; then status=1; grep -E 'FAILED|Failure' -A3 "$out/$name.log" | head -30; fi
done

# The cavity at the paper's resolution (125k particles): fill, then the operator check on
# both back-ends and in both precisions.
case=$(mktemp -d)/cavity
cp -r tutorials/cavity "$case"
"$bin/gcsphFillFluid" -case "$case" -noBanner > "$out/cavity-fill.log" 2>&1 || status=1
for p in float double; do
    for b in cpu cuda; do
        /usr/bin/time -f "%e s wall" "$bin/gcsphCheckParticles" -case "$case" -backend $b -precision $p \
            > "$out/cavity-check-$b-$p.log" 2>&1 || status=1
        sed -n '/^Operator check/,/neighbours: min/p' "$out/cavity-check-$b-$p.log"
        tail -1 "$out/cavity-check-$b-$p.log"
    done
done

# The solver on both back-ends on the same input (compareBackends.sh).
tests/gpu/compareBackends.sh "$bin" "$out" || status=1

[ "${GCSPH_DEVICE_BENCH:-1}" = 0 ] && { echo "==== summary"; printf '%s\n' "${summary[@]}"; exit $status; }
"$bin/deviceBandwidth" | tee "$out/bandwidth.txt"
bench() { # name, backend, filter
    "$bin/$1" --backend="$2" --benchmark_min_time=0.1 ${3:+--benchmark_filter="$3"} \
        --benchmark_format=console > "$out/$1-$2.txt" 2>&1
    summary+=("$(printf '%-30s %s rc=%d' "$1" "$2" "$?")")
}
bench gcsphOperatorBenchmark cuda
bench gcsphNeighbourBenchmark cuda
bench gcsphParallelBenchmark cuda
bench gcsphOperatorBenchmark cpu "float.*N:100000/R/delta0\\*10:30"
bench gcsphNeighbourBenchmark cpu "float.*N:100000/"
cat "$out"/gcsphOperatorBenchmark-cuda.txt | grep -E 'operatorPass' | sed 's/ \{2,\}/ /g'
echo "==== summary"
printf '%s\n' "${summary[@]}"
exit $status
