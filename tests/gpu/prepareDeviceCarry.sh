#!/usr/bin/env bash
# Builds the binaries for the GPU machine (preset cuda-device: CUDA back-end, no VTK or
# assimp, Boost/libstdc++ static) and gathers the test, benchmark and application
# executables, stripped, in .device-carry/ (git-ignored), which the device call carries,
# with the OpenMP runtime beside them (the GPU machine's may be missing), and packs that
# folder into .device-carry.tar.xz (git-ignored, ~8 times smaller: the folder alone is
# larger than the 64 MiB a device call carries with the tree). A device call carries the
# archive and unpacks it first:
#   run(command: "tar xJf .device-carry.tar.xz && tests/gpu/runOnDevice.sh", carry: [".device-carry.tar.xz"])
# Usage: tests/gpu/prepareDeviceCarry.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --preset cuda-device > /dev/null
# Only what runs there: the executables with device code and the applications of the device
# scripts (a whole build of the preset takes twice as long on a 2-core machine).
targets=(gcsphSolve gcsphFillFluid gcsphDictionary gcsphCheckParticles gcsphMeshSolids gcsphSample deviceBandwidth
         gcsphCloudIOTest gcsphHostMirrorTest gcsphNeighbourSearchTests gcsphParticleStoreTest sphNeighbourListSkinTest parallelSumByKeyTest
         parallelTests solidsCoupledSolverTest solidsCouplingKernelsTest solidsCoveredSymmetryParticlesTest sphFluidStepTest sphMirrorPartnersTest sphMirroredNeighbourViewTest
         sphOperatorsTest sphSolverTest gcsphOperatorBenchmark gcsphNeighbourBenchmark gcsphParallelBenchmark
         ${GCSPH_DEVICE_EXTRA_TARGETS:-})
cmake --build --preset cuda-device -j "${GCSPH_JOBS:-2}" --target "${targets[@]}"
rm -rf .device-carry && mkdir -p .device-carry/bin .device-carry/lib
build=build/cuda-device
# The built targets: the tests and benchmarks with device code (a .nv_fatbin section; the
# host-only tests run in CI) and the applications
# (gcsphMeshSolids: the cases with bodies of tests/stability are pre-processed there).
for t in "${targets[@]}"; do
    f=$(find "$build/bin" "$build/tests" -type f -executable -name "$t" | head -n 1)
    [ -n "$f" ] || { echo "prepareDeviceCarry: target $t built no executable" >&2; exit 1; }
    case "$f" in
        "$build/bin/"*) cp "$f" .device-carry/bin/ ;;
        *) case "$(readelf -S "$f")" in *nv_fatbin*) cp "$f" .device-carry/bin/ ;; esac ;;
    esac
done
strip .device-carry/bin/*
cp "$(g++ -print-file-name=libgomp.so.1)" .device-carry/lib/
# Google Benchmark is a shared library in Debian; the GPU machine has none.
cp -L /lib/x86_64-linux-gnu/libbenchmark.so.1debian .device-carry/lib/
du -sh .device-carry
tar cJf .device-carry.tar.xz .device-carry
ls -l .device-carry.tar.xz
