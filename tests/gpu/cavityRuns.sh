#!/usr/bin/env bash
# Runs on the GPU machine (the device tool), from the repository root, with .device-carry
# carried: the cavity tutorial on the CUDA back-end at the resolutions and scheme settings
# given as arguments, each for a wall-clock budget, logging progress to $OUT.
# Usage: tests/gpu/cavityRuns.sh NAME:DELTA0:ENDTIME:BUDGET_S[:KEY=VALUE,...] ...
#   KEY is a sphSchemes or controlDict entry (e.g. shifting/beta=0.1, courantFactor=0.2).
set -uo pipefail
out=${OUT:-/tmp/gcsph-device}
mkdir -p "$out"
bin=$PWD/.device-carry/bin
export LD_LIBRARY_PATH=$PWD/.device-carry/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
work=$(mktemp -d)
for spec in "$@"; do
    IFS=: read -r name delta0 endTime budget extra <<< "$spec"
    run=$work/$name
    cp -r tutorials/cavity "$run"
    "$bin/gcsphDictionary" "$run/system/particleDict" -entry delta0 -set "$delta0" > /dev/null
    for kv in endTime=$endTime writeVTK=no backend=cuda writeInterval=$endTime ${extra//,/ }; do
        key=${kv%%=*}; value=${kv#*=}
        for d in controlDict sphSchemes; do
            "$bin/gcsphDictionary" "$run/system/$d" -entry "$key" > /dev/null 2>&1 &&
                { "$bin/gcsphDictionary" "$run/system/$d" -entry "$key" -set "$value" > /dev/null; break; }
        done
    done
    "$bin/gcsphFillFluid" -case "$run" -noBanner > "$out/$name-fill.log" 2>&1
    start=$SECONDS
    timeout "$budget" "$bin/gcsphSolve" -case "$run" -noBanner > "$out/$name-solve.log" 2>&1
    rc=$?
    wall=$((SECONDS - start))
    echo "== $name delta0=$delta0 endTime=$endTime $extra: rc=$rc wall=${wall}s"
    grep -E '^Time step|particles \(' "$out/$name-solve.log" | head -2
    grep -E '^Step' "$out/$name-solve.log" | tail -1
    grep -E '^Wrote|unstable|FATAL' "$out/$name-solve.log" | tail -3 | cut -c1-260
done
