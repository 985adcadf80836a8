#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite headless: on OSMesa, and the
# viewer's tests in a window on a virtual X display (Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
xvfb-run -a -s "-screen 0 1280x800x24" ctest --test-dir build --output-on-failure --parallel "$(nproc)" "$@"
