#!/usr/bin/env bash
# Installs the Debian 12 packages aolab builds and runs with, and any packages given as arguments
# (scripts/configure-instrumented.sh adds clang). Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake pkg-config python3-glad
  libosmesa6-dev libglfw3-dev libglm-dev libyaml-cpp-dev libstb-dev
  libegl-dev libegl-mesa0  # libglvnd's EGL to build against, and Mesa's EGL driver (surfaceless, llvmpipe)
  libtinygltf-dev libtinyobjloader-dev libembree-dev libimgui-dev
  libnlopt-dev  # aolab tune's derivative-free search
  nlohmann-json3-dev  # JSON written and read (timings.json, results.jsonl, ...)
  libcli11-dev  # the aolab command line: every command's options, parse and help
  glmark2-data  # the Stanford bunny of the scene "bunny"
  libgtest-dev libbenchmark-dev python3-matplotlib
  xvfb xauth  # a display for the viewer's tests (xvfb-run)
)
packages+=("$@")
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "aolab: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
