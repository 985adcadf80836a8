#!/usr/bin/env bash
# Builds the fuzz targets (tests/fuzz: libFuzzer, ASan + UBSan) and runs each for SECONDS
# (default 60) on its seed corpus, tests/fuzz/corpus/<target>/, and dictionary. New inputs go to
# BUILD_DIR/fuzz/found-<target>/; a crash leaves BUILD_DIR/fuzz/crash-<target>-* and fails the script.
# usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR]   (default build-fuzz; CI reuses build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build-fuzz}
scripts/configure-instrumented.sh "$build"
cmake --build "$build" --target aolab_fuzzers --parallel "$(nproc)"
source scripts/sanitizer-env.sh
for target in pipeline_yaml scene_yaml gltf obj pfm sweep cache_entry; do
  found="$build/fuzz/found-$target"
  mkdir -p "$found"
  echo "fuzz: $target for ${seconds} s"
  "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 \
    -dict="tests/fuzz/$target.dict" -artifact_prefix="$build/fuzz/crash-$target-" "$found" "tests/fuzz/corpus/$target"
done
