#!/bin/bash
# Builds the dictionary fuzzer (preset `fuzz`) and runs it for N seconds (default 60)
# from a seed corpus of tests/core/dictionaryCases. Exits non-zero when it finds a crash;
# the crashing input is left as crash-* in the build folder's fuzz/artifacts.
#   tests/fuzz/runFuzz.sh [SECONDS]        GCSPH_FUZZ_BUILD_DIR overrides build/fuzz
set -euo pipefail
seconds=${1:-60}
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${GCSPH_FUZZ_BUILD_DIR:-$root/build/fuzz}
jobs=${GCSPH_FUZZ_BUILD_JOBS:-2}

cmake --preset fuzz -S "$root" -B "$build" > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; echo "runFuzz.sh: configuring the fuzz preset failed" >&2; exit 2; }
cmake --build "$build" --target gcsphDictionaryFuzz -j"$jobs"

work=$build/fuzz
corpus=$work/corpus
artifacts=$work/artifacts
mkdir -p "$corpus" "$artifacts"
cp "$root"/tests/core/dictionaryCases/* "$corpus"/
# The error table's inputs are good seeds too: one file per row is not needed, the cases
# folder already holds each syntax (includes are refused when fuzzing from memory).

# -timeout: a legal dictionary near the parser's size limit (Parser::maxValues, 4e6 values
# from one N{v}; a slow unit found on 2026-12-17, "x 2932649{54}") took the target 8.2 s
# under the sanitizers with its round trip, 1.0 s since the target parses such a one only;
# the timeout leaves room for a slower CI machine, so that only a real hang fails.
"$build"/tests/fuzz/gcsphDictionaryFuzz "$corpus" -max_total_time="$seconds" -max_len=4096 \
  -rss_limit_mb=2048 -timeout=30 -artifact_prefix="$artifacts"/ -print_final_stats=1
