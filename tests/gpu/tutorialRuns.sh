#!/usr/bin/env bash
# Runs on the GPU machine (the device tool), from the repository root, with .device-carry
# carried (tests/gpu/prepareDeviceCarry.sh): the full cases of the tutorials named, each with
# its own Allrun on a copy under .device-runs/ (git-ignored), all at once on the one card
# (backend cuda; the CPU threads shared out), each cut off after the limit. For each run,
# $OUT/<run>.tar.gz holds the logs, postProcessing/ (with what the tutorial's scripts sample
# there, e.g. multiParticle's snapshot slabs), the log.* of the tutorial's own scripts, and
# log.wall: the wall time of its Allrun in seconds and Allrun's exit status (the device
# returns at most 8 files: one per run). The archive is renewed every 30 s while a run goes
# on, so a call that ends first (its device time spent) still returns what the runs had
# written.
# Resuming: a run cut off at the limit leaves its copy in .device-runs/, which stays on the
# machine while it is held (a next call within its idle time, 30 s). Called again, the
# script continues each such case from its latest time folder (gcsphSolve, startFrom
# latestTime: bitwise as one run) and appends the continuation's rows to the series of the
# run from 0 (postProcessing/{solids,contacts,diagnostics}/0), so the tutorials' scripts
# read one run; log.wall gets a line per call. -fresh starts over.
# Usage: tests/gpu/tutorialRuns.sh [-limit S] [-fresh] run...
#   run: dkt | multiParticle/spheres | multiParticle/rings | <tutorial> (Allrun with no arguments)
#        | <tutorial>/-option (Allrun with that option, e.g. settlingCylinder/-coarse)
set -uo pipefail
limit=540; fresh=no
while [ $# -gt 0 ]; do
    case "$1" in
        -limit) limit=$2; shift 2 ;;
        -fresh) fresh=yes; shift ;;
        *) break ;;
    esac
done
[ $# -gt 0 ] || { echo "usage: tests/gpu/tutorialRuns.sh [-limit S] [-fresh] run..." >&2; exit 1; }
out=${OUT:-/tmp/gcsph-device}
mkdir -p "$out"
root=$PWD
export GCSPH_ROOT=$root
export PATH=$root/.device-carry/bin:$PATH
export LD_LIBRARY_PATH=$root/.device-carry/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
cores=$(nproc)
export OMP_NUM_THREADS=$(( cores / $# > 0 ? cores / $# : 1 ))
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | tee "$out/gpu.txt"
work=$root/.device-runs
mkdir -p "$work"
# resume CASE LIMIT: continues CASE from its latest time to endTime; appends the new rows to
# the series of the run from 0. Status: gcsphSolve's (0 when there was nothing left to do).
resume() {
    local c=$1 latest rc f
    latest=$(cd "$c" && ls -d [0-9]* 2>/dev/null | sort -g | tail -n 1)
    [ -n "$latest" ] && [ "$latest" != 0 ] || return 1
    gcsphDictionary "$c/system/controlDict" -entry startFrom -set latestTime > /dev/null || return 1
    timeout "$2" gcsphSolve -case "$c" -noBanner > "$c/log.gcsphSolve.from$latest" 2>&1
    rc=$?
    # Rows after the start time (the run from 0 has that one).
    for f in "$c/postProcessing/solids/$latest"/*.dat; do
        [ -f "$f" ] && awk '!/^#/ && seen++' "$f" >> "$c/postProcessing/solids/0/$(basename "$f")"
    done
    for f in contacts/contacts.dat diagnostics/diagnostics.dat; do
        local from=$c/postProcessing/${f%%/*}/$latest/${f#*/}
        [ -f "$from" ] && awk -v t="$latest" '!/^#/ && $1 + 0 > t + 0' "$from" >> "$c/postProcessing/${f%%/*}/0/${f#*/}"
    done
    rm -rf "$c/postProcessing"/{solids,contacts,diagnostics}/"$latest"
    return $rc
}
pids=()
for run in "$@"; do
    tutorial=${run%%/*}
    name=${run//\//_}
    args=""
    [ "$tutorial" != "$run" ] && args=${run#*/}
    # The case folder: the sub-case named (multiParticle/spheres), or the tutorial's own
    # folder for an Allrun option (settlingCylinder/-coarse).
    caseDir=.
    [ -n "$args" ] && [ "${args#-}" = "$args" ] && caseDir=$args
    copy=$work/$name
    mode=run
    # A copy whose case got past time 0 continues; one cut off before that starts over.
    if [ $fresh = no ] && [ -f "$copy/log.Allrun" ] &&
        ls -d "$copy/$caseDir"/[0-9]* 2> /dev/null | grep -qv '/0$'; then
        mode=resume
    else
        rm -rf "$copy" && cp -r "tutorials/$tutorial" "$copy"
        # The cases' backend: cuda, in the case's controlDict or the common one it includes.
        for d in "$copy"/system/controlDict "$copy"/*/system/controlDict "$copy"/common/controlDict; do
            [ -f "$d" ] && grep -q '^backend' "$d" && gcsphDictionary "$d" -entry backend -set cuda > /dev/null
        done
    fi
    (
        cd "$copy" || exit 1
        pack() { # the archive, renamed into place: a call cut off leaves the last whole one
            tar czf "$out/.$name.tar.gz" $(ls -d log.* */log.* postProcessing */postProcessing 2>/dev/null) &&
                mv "$out/.$name.tar.gz" "$out/$name.tar.gz"
        }
        start=$(date +%s.%N)
        # Allrun's (or the continuation's) end time and status from its own subshell (the
        # loop below sleeps).
        if [ $mode = run ]; then
            ( timeout "$limit" ./Allrun $args > log.Allrun 2>&1; echo "$? $(date +%s.%N)" > .allrunEnd ) &
        else
            ( resume "./$caseDir" "$limit"; echo "$? $(date +%s.%N)" > .allrunEnd ) &
        fi
        allrun=$!
        # Every 10 s a look, every 30 s the archive so far, in case the device call ends first.
        k=0
        while kill -0 $allrun 2> /dev/null; do
            sleep 10
            k=$((k + 1))
            if [ $((k % 3)) -eq 0 ]; then
                echo "$mode: cut off after $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }') s" > log.wall.now
                cat log.wall.done log.wall.now > log.wall 2> /dev/null
                pack
            fi
        done
        wait $allrun
        read -r rc end < .allrunEnd
        awk -v m=$mode -v a="$start" -v b="$end" -v rc="$rc" 'BEGIN { printf "%s: %.1f s rc=%d\n", m, b - a, rc }' >> log.wall.done
        rm -f log.wall.now
        cp log.wall.done log.wall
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
