#!/usr/bin/env bash
# One device call's worth of work (the device tool; carry .device-carry.tar.xz, made by
# tests/gpu/prepareDeviceCarry.sh): unpacks the carry; the step's profile at ~1e5 and ~1e6
# particles with the card to itself (tests/benchmarks/solverProfile.sh, cuda, float, 100
# steps; skip with -noProfile); then the CUDA tests against the CPU (tests/gpu/runOnDevice.sh,
# in the background, $OUT/tests.tar.gz) beside the tutorial runs named
# (tests/gpu/tutorialRuns.sh -fresh, one $OUT/<run>.tar.gz each), all cut off to end
# within TOTAL seconds; finally the latest time folder of each run named with -last, as
# $OUT/<run>.last.tar.xz (for a restart on the CPU; the device returns files up to 16 MiB).
# Usage: tests/gpu/deviceSession.sh TOTAL [-noProfile] [-last run]... run...
#   -last: a run whose case is its tutorial's own folder (dkt, settlingCylinder/-coarse).
#   e.g. tests/gpu/deviceSession.sh 470 -last dkt settlingCylinder/-coarse dkt multiParticle/spheres
set -u
total=${1:?usage: tests/gpu/deviceSession.sh TOTAL [-noProfile] [-last run]... run...}
shift
profile=yes; last=()
while [ $# -gt 0 ]; do
    case "$1" in
        -noProfile) profile=no; shift ;;
        -last) last+=("$2"); shift 2 ;;
        *) break ;;
    esac
done
t0=$(date +%s)
out=${OUT:-/tmp/gcsph-device}
mkdir -p "$out"
[ -d .device-carry ] || tar xJf .device-carry.tar.xz || exit 1
if [ $profile = yes ]; then
    OUT=$out/p timeout 90 tests/benchmarks/solverProfile.sh .device-carry/bin cuda float 100 0.01 0.005 > "$out/profile.log" 2>&1
    echo "profile rc=$? $(( $(date +%s) - t0 )) s"
    grep -E "^==|all stages|particle-steps|^ +[a-z]" "$out/profile.log" | head -70
    rm -rf "$out/p"
fi
mkdir -p "$out/t"
( OUT=$out/t GCSPH_DEVICE_BENCH=0 OMP_NUM_THREADS=4 timeout 200 tests/gpu/runOnDevice.sh > "$out/t/runOnDevice.log" 2>&1
  echo "rc=$? $(( $(date +%s) - t0 )) s" >> "$out/t/runOnDevice.log"
  tar czf "$out/tests.tar.gz" -C "$out" t && rm -rf "$out/t" ) &
tp=$!
if [ $# -gt 0 ]; then
    left=$(( total - ( $(date +%s) - t0 ) - 20 - 15 * ${#last[@]} ))
    OUT=$out tests/gpu/tutorialRuns.sh -limit $left -fresh "$@" 2>&1 | grep -v "^Running\|^  \|^Particles" | tail -40
fi
for r in "${last[@]}"; do
    c=.device-runs/${r//\//_}
    t=$(cd "$c" 2>/dev/null && ls -d [0-9]* | sort -g | tail -n 1)
    [ -n "$t" ] && XZ_OPT="-3 -T0" tar cJf "$out/${r//\//_}.last.tar.xz" -C "$c" "$t" && ls -la "$out/${r//\//_}.last.tar.xz"
done
wait $tp
tar xzf "$out/tests.tar.gz" -O t/runOnDevice.log | tail -20
