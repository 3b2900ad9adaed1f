#!/usr/bin/env bash
# Runs on the GPU machine (the device tool), from the repository root, with .device-carry
# carried: every test executable (the CUDA cases compare with the CPU back-end on the same
# input), then the benchmarks. Logs go to $OUT; a summary table is printed last.
set -uo pipefail
out=${OUT:-/tmp/gcsph-device}
mkdir -p "$out"
nvidia-smi --query-gpu=name,driver_version,memory.total,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1
cat "$out/gpu.txt"
summary=()
status=0
for t in .device-carry/bin/*Tests; do
    [ -x "$t" ] || continue
    name=$(basename "$t")
    "$t" --gtest_brief=1 > "$out/$name.log" 2>&1
    rc=$?
    passed=$(grep -oE '\[  PASSED  \] [0-9]+' "$out/$name.log" | grep -oE '[0-9]+$' || echo 0)
    skipped=$(grep -oE '\[  SKIPPED \] [0-9]+' "$out/$name.log" | head -1 | grep -oE '[0-9]+$' || echo 0)
    failed=$(grep -oE '\[  FAILED  \] [0-9]+ test' "$out/$name.log" | grep -oE '[0-9]+' | head -1 || echo 0)
    summary+=("$(printf '%-28s rc=%d passed=%s skipped=%s failed=%s' "$name" "$rc" "$passed" "$skipped" "${failed:-0}")")
    [ $rc -ne 0 ] && { status=1; grep -E 'FAILED|Failure|error' "$out/$name.log" | head -20; }
done
for b in .device-carry/bin/*Benchmark; do
    [ -x "$b" ] || continue
    name=$(basename "$b")
    GCSPH_BENCH_BACKEND=cuda "$b" --benchmark_min_time=0.2 --benchmark_format=console > "$out/$name.txt" 2>&1
    summary+=("$(printf '%-28s rc=%d (see %s.txt)' "$name" "$?" "$name")")
done
[ -x .device-carry/bin/deviceBandwidth ] && .device-carry/bin/deviceBandwidth | tee "$out/bandwidth.txt"
echo "==== summary"
printf '%s\n' "${summary[@]}"
exit $status
