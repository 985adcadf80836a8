#!/usr/bin/env bash
# Configures and builds aolab into build/ (warnings are errors when CI=true).
set -euo pipefail
cd "$(dirname "$0")/.."
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAOLAB_WARNINGS_AS_ERRORS=$werror
cmake --build build --parallel "$(nproc)"
