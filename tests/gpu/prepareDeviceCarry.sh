#!/usr/bin/env bash
# Builds the binaries for the GPU machine (preset cuda-device: CUDA back-end, no VTK or
# assimp, Boost/libstdc++ static) and gathers the test and benchmark executables, stripped,
# in .device-carry/ (git-ignored), which the device call carries.
# Usage: tests/gpu/prepareDeviceCarry.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --preset cuda-device > /dev/null
cmake --build --preset cuda-device -j "${GCSPH_JOBS:-2}"
rm -rf .device-carry && mkdir -p .device-carry/bin
build=build/cuda-device
# Every GoogleTest executable (they end in Tests) and every benchmark (Benchmark suffix).
find "$build/tests" -type f -executable \( -name '*Tests' -o -name '*Benchmark' -o -name 'deviceBandwidth' \) \
    -exec cp {} .device-carry/bin/ \;
[ -d "$build/bin" ] && cp "$build/bin"/* .device-carry/bin/ 2>/dev/null || true
strip .device-carry/bin/* 2>/dev/null || true
cp tests/gpu/runOnDevice.sh .device-carry/
du -sh .device-carry
