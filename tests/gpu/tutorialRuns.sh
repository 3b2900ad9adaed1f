#!/usr/bin/env bash
# Runs on the GPU machine (the device tool), from the repository root, with .device-carry
# carried (tests/gpu/prepareDeviceCarry.sh): the full cases of the tutorials named, each with
# its own Allrun on a copy under /tmp, all at once on the one card (backend cuda; the CPU
# threads shared out), each cut off after the limit. For each run, $OUT/<run>.tar.gz holds
# the logs, postProcessing/ (with what the tutorial's scripts sample there, e.g.
# multiParticle's snapshot slabs), the log.* of the tutorial's own scripts, and log.wall: the wall time of its Allrun
# in seconds and Allrun's exit status (the device returns at most 8 files: one per run).
# The archive is renewed every 30 s while a run goes on, so a call that ends first (its
# device time spent) still returns what the runs had written.
# Usage: tests/gpu/tutorialRuns.sh [-limit S] run...
#   run: dkt | multiParticle/spheres | multiParticle/rings | <tutorial> (Allrun with no arguments)
set -uo pipefail
limit=540
[ "${1:-}" = -limit ] && { limit=$2; shift 2; }
[ $# -gt 0 ] || { echo "usage: tests/gpu/tutorialRuns.sh [-limit S] run..." >&2; exit 1; }
out=${OUT:-/tmp/gcsph-device}
mkdir -p "$out"
root=$PWD
export GCSPH_ROOT=$root
export PATH=$root/.device-carry/bin:$PATH
export LD_LIBRARY_PATH=$root/.device-carry/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
cores=$(nproc)
export OMP_NUM_THREADS=$(( cores / $# > 0 ? cores / $# : 1 ))
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | tee "$out/gpu.txt"
work=$(mktemp -d)
pids=()
for run in "$@"; do
    tutorial=${run%%/*}
    name=${run//\//_}
    args=""
    [ "$tutorial" != "$run" ] && args=${run#*/}
    copy=$work/$name
    cp -r "tutorials/$tutorial" "$copy"
    # The cases' backend: cuda, in the case's controlDict or the common one it includes.
    for d in "$copy"/system/controlDict "$copy"/*/system/controlDict "$copy"/common/controlDict; do
        [ -f "$d" ] && grep -q '^backend' "$d" && gcsphDictionary "$d" -entry backend -set cuda > /dev/null
    done
    (
        cd "$copy" || exit 1
        pack() { # the archive, renamed into place: a call cut off leaves the last whole one
            tar czf "$out/.$name.tar.gz" $(ls -d log.* */log.* postProcessing */postProcessing 2>/dev/null) &&
                mv "$out/.$name.tar.gz" "$out/$name.tar.gz"
        }
        start=$(date +%s.%N)
        # Allrun's end time and status from its own subshell (the loop below sleeps).
        ( timeout "$limit" ./Allrun $args > log.Allrun 2>&1; echo "$? $(date +%s.%N)" > .allrunEnd ) &
        allrun=$!
        # Every 10 s a look, every 30 s the archive so far, in case the device call ends first.
        k=0
        while kill -0 $allrun 2> /dev/null; do
            sleep 10
            k=$((k + 1))
            if [ $((k % 3)) -eq 0 ]; then
                echo "cut off after $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }') s" > log.wall
                pack
            fi
        done
        wait $allrun
        read -r rc end < .allrunEnd
        awk -v a="$start" -v b="$end" -v rc="$rc" 'BEGIN { printf "%.1f s rc=%d\n", b - a, rc }' > log.wall
        # A tutorial's snapshot slabs at the times it reached (multiParticle/snapshots).
        if [ -x ./snapshots ]; then
            times=""
            for t in 0.175 0.35 0.525 0.7; do
                for d in "$t" */"$t"; do [ -d "$d" ] && { times="$times $t"; break; }; done
            done
            [ -n "$times" ] && ./snapshots -sampleOnly -times "${times# }" $args >> log.Allrun 2>&1
        fi
        pack
    ) &
    pids+=($!)
done
for p in "${pids[@]}"; do wait "$p"; done
for run in "$@"; do
    name=${run//\//_}
    echo "== $run: $(tar xzf "$out/$name.tar.gz" -O log.wall 2>/dev/null)"
    tar xzf "$out/$name.tar.gz" -O log.Allrun 2>/dev/null | tail -15
done
