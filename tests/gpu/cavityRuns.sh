#!/usr/bin/env bash
# Runs on the GPU machine (the device tool), from the repository root, with .device-carry
# carried: the cavity tutorial on the CUDA back-end at the resolutions and scheme settings
# given as arguments, each for a wall-clock budget, logging progress to $OUT.
# Usage: tests/gpu/cavityRuns.sh NAME:DELTA0:ENDTIME:BUDGET_S[:KEY=VALUE,...] ...
#   KEY is an entry of system/controlDict, system/sphSchemes, constant/boundaryConditions,
#   constant/transportProperties or system/particleDict (e.g. shifting/beta=0.1, courantFactor=0.2, writeInterval=0.01,
#   zMin/type=periodic, cs=20, domain/max=(1_1_0.2) with '_' for a blank); the first file that
#   has it gets the value.
# Environment: CAVITY_PARALLEL=1 runs the cases at the same time (small cases leave the GPU
# mostly idle); CAVITY_KEEP=N copies the last N time folders of each case (and its
# constant/, system/, postProcessing/) to $OUT/NAME for analysis on the development machine;
# CAVITY_RESUME=DIR continues each case whose DIR/NAME holds such a copy (carried in, e.g.
# .device-runs/, git-ignored) from its latest time (startFrom latestTime), without a new fill.
set -uo pipefail
out=${OUT:-/tmp/gcsph-device}
mkdir -p "$out"
bin=$PWD/.device-carry/bin
export LD_LIBRARY_PATH=$PWD/.device-carry/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
work=$(mktemp -d)
src=$PWD/tutorials/cavity

runCase() { # spec; writes $out/NAME-result.txt
    local name delta0 endTime budget extra run start rc wall kv key value d
    IFS=: read -r name delta0 endTime budget extra <<< "$1"
    run=$work/$name
    local resume=no startFrom=startTime
    if [ -n "${CAVITY_RESUME:-}" ] && [ -d "$CAVITY_RESUME/$name/system" ]; then
        cp -r "$CAVITY_RESUME/$name" "$run"
        resume=yes startFrom=latestTime
    else
        cp -r "$src" "$run"
        "$bin/gcsphDictionary" "$run/system/particleDict" -entry delta0 -set "$delta0" > /dev/null
    fi
    for kv in endTime=$endTime writeVTK=no backend=cuda writeInterval=$endTime startFrom=$startFrom ${extra//,/ }; do
        key=${kv%%=*}; value=${kv#*=}; value=${value//_/ }  # '_' stands for a blank: domain/max=(1_1_0.2)
        local set=no
        for d in system/controlDict system/sphSchemes constant/boundaryConditions constant/transportProperties system/particleDict; do
            "$bin/gcsphDictionary" "$run/$d" -entry "$key" > /dev/null 2>&1 &&
                { "$bin/gcsphDictionary" "$run/$d" -entry "$key" -set "$value" > /dev/null; set=yes; break; }
        done
        [ $set = yes ] || { echo "== $name: $key is in none of system/controlDict, system/sphSchemes, constant/boundaryConditions, constant/transportProperties, system/particleDict" \
                                > "$out/$name-result.txt"; return; }
    done
    [ $resume = yes ] || "$bin/gcsphFillFluid" -case "$run" -noBanner > "$out/$name-fill.log" 2>&1
    start=$SECONDS
    timeout "$budget" "$bin/gcsphSolve" -case "$run" -noBanner > "$out/$name-solve.log" 2>&1
    rc=$?
    wall=$((SECONDS - start))
    {
        echo "== $name delta0=$delta0 endTime=$endTime $extra (resumed: $resume): rc=$rc wall=${wall}s"
        grep -E '^Time step|particles \(' "$out/$name-solve.log" | head -2
        grep -E '^Step' "$out/$name-solve.log" | tail -1
        grep -E '^Wrote|unstable|FATAL' "$out/$name-solve.log" | tail -3 | cut -c1-400
    } > "$out/$name-result.txt"
    if [ "${CAVITY_KEEP:-0}" -gt 0 ]; then
        mkdir -p "$out/$name"
        cp -r "$run/constant" "$run/system" "$out/$name/"
        [ -d "$run/postProcessing" ] && cp -r "$run/postProcessing" "$out/$name/"
        for t in $(ls -d "$run"/[0-9]* | xargs -n1 basename | sort -g | tail -n "$CAVITY_KEEP"); do
            cp -r "$run/$t" "$out/$name/"
        done
    fi
}

names=()
for spec in "$@"; do
    names+=("${spec%%:*}")
    if [ "${CAVITY_PARALLEL:-0}" = 1 ]; then runCase "$spec" & else runCase "$spec"; fi
done
wait
for name in "${names[@]}"; do cat "$out/$name-result.txt"; done
