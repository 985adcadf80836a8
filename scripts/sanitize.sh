#!/usr/bin/env bash
# Builds aolab, its plugins and the test suite with AddressSanitizer + UndefinedBehaviorSanitizer
# into build-asan/ and runs the whole suite there (the viewer's tests on Xvfb, as scripts/test.sh
# does): a memory error, undefined behaviour or leak in project code fails the test that caused it.
# The window's tests (ViewCli, ViewerWindowTest) run without leak checking: Mesa's GLX driver,
# built without frame pointers, leaves leaks whose stacks end inside it, with no library for a
# suppression to name (the slow unwinder that would find one made the viewer hang here).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/configure-instrumented.sh build-asan
cmake --build build-asan --parallel "$(nproc)"
source scripts/sanitizer-env.sh
suite() { xvfb-run -a -s "-screen 0 1280x800x24" ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" "$@"; }
suite -E '^(ViewCli|ViewerWindowTest)\.' "$@"
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" suite -R '^(ViewCli|ViewerWindowTest)\.' "$@"
