#!/usr/bin/env bash
# For a machine with a GPU (its driver's EGL installed, e.g. NVIDIA's libEGL_nvidia through
# libglvnd): installs the packages, builds aolab, prints the EGL renderer, renders every config at
# 1920x1080 and 3840x2160 through `--backend egl` and prints the per-pass table of GL_TIME_ELAPSED
# medians, then runs the quick sweep through EGL. Stops when EGL gives a software renderer. Meant to
# take under 5 minutes, the build being most of it. Writes into build-gpu/ and out/gpu-check/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build-gpu -DCMAKE_BUILD_TYPE=Release -DAOLAB_BUILD_TESTS=OFF > /dev/null
cmake --build build-gpu --parallel "$(nproc)" > /dev/null
aolab=build-gpu/aolab
out=out/gpu-check
rm -rf "$out" && mkdir -p "$out"

"$aolab" run configs/alchemy.yaml --backend egl --size 64x36 --frames 1 --warmup 0 --out "$out/probe" | grep '^renderer:'
if ! grep -q '"clock": "gpu"' "$out/probe/timings.json"; then
  echo "gpu-check: EGL renders on a software renderer: no GPU driver's EGL is installed (NVIDIA's comes with" \
    "its driver as libEGL_nvidia; in a container it needs NVIDIA_DRIVER_CAPABILITIES to include graphics)" >&2
  exit 1
fi

runs=()
for config in configs/*.yaml; do
  for size in 1920x1080 3840x2160; do
    runs+=("$(basename "$config" .yaml) $size=$config@--backend,egl,--size,$size")
  done
done
python3 scripts/timing-table.py "$aolab" "${runs[@]}"

"$aolab" bench configs/bench/quick.yaml --backend egl --out "$out/quick" --no-report > /dev/null
echo "quick sweep: $(($(wc -l < "$out/quick/results.csv") - 1)) rows in $out/quick/results.csv"
