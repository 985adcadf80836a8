#!/usr/bin/env bash
# Installs dependencies, builds, and renders configs/alchemy.yaml headless into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build/aolab run configs/alchemy.yaml --out out --dump "$@"
