#!/usr/bin/env bash
# Configures BUILD_DIR for the instrumented builds: clang with AddressSanitizer + UBSan, and the
# libFuzzer targets. scripts/sanitize.sh runs the test suite from it, scripts/fuzz.sh the fuzzers.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/configure-instrumented.sh BUILD_DIR}
scripts/install-deps.sh clang
cmake -S . -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DAOLAB_SANITIZE=ON -DAOLAB_FUZZ=ON
