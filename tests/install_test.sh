#!/bin/bash
# The install stands alone: installed to a temporary prefix and copied elsewhere (the prefix itself
# removed), run from another folder with no AOLAB_* variables, it resolves every path inside the copy
# (never the build or source tree: what it prints and what the dynamic loader opens are checked),
# renders the default config, and a `new-plugin` skeleton built against it with find_package passes
# `aolab check` and renders.
# usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
work=$(mktemp -d)
trap '[ -n "${AOLAB_KEEP_INSTALL_TEST:-}" ] || rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/staged" > /dev/null
cp -a "$work/staged" "$work/copy"
rm -rf "$work/staged"
prefix="$work/copy"
mkdir "$work/cwd"
cd "$work/cwd"
clean_env=(env -i "PATH=/usr/bin:/bin" "HOME=$work" "AOLAB_CACHE_DIR=$work/cache")
for sanitizer in ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS; do  # scripts/sanitize.sh's settings stay
  if [ -n "${!sanitizer:-}" ]; then clean_env+=("$sanitizer=${!sanitizer}"); fi
done

# Every path it resolves lies in the copy.
"${clean_env[@]}" "$prefix/bin/aolab" plugins --paths > paths.txt
grep -q "^core library: $prefix/lib/libaolab_core.so$" paths.txt || fail "core library not the copy's: $(cat paths.txt)"
grep -q "^plugin alchemy: $prefix/" paths.txt || fail "alchemy not loaded from the copy: $(cat paths.txt)"
if grep -v ": $prefix/" paths.txt; then fail "paths outside the installed copy (above)"; fi

# The default config renders, and the loader opens nothing from the build or source tree.
"${clean_env[@]}" LD_DEBUG=files "$prefix/bin/aolab" run "$prefix/share/aolab/configs/alchemy.yaml" \
  --size 96x54 --frames 1 --warmup 0 --out "$work/default" > run.txt 2> loader.txt || fail "run: $(cat run.txt)"
[ -s "$work/default/final.png" ] || fail "no final.png from the installed copy"
grep -q "file=$prefix/lib/aolab/plugins/aolab_alchemy.so" loader.txt || fail "alchemy not opened from the copy"
if grep -F -e "$build" -e "$source/" loader.txt; then fail "opened files of the build or source tree (above)"; fi

# The skeleton, built against the copy, passes the checks and renders.
"${clean_env[@]}" "$prefix/bin/aolab" new-plugin my_ao --dir "$work/my_ao" > /dev/null
cmake -S "$work/my_ao" -B "$work/my_ao/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DAOLAB_WARNINGS_AS_ERRORS=ON > cmake.txt || fail "configure: $(cat cmake.txt)"
cmake --build "$work/my_ao/build" > build.txt || fail "build: $(cat build.txt)"
plugin_env=("${clean_env[@]}" "AOLAB_PLUGIN_PATH=$work/my_ao/build/plugins")
"${plugin_env[@]}" "$prefix/bin/aolab" check my_ao > check.txt || fail "check: $(cat check.txt)"
grep -q "every check passed" check.txt || fail "check: $(cat check.txt)"
"${plugin_env[@]}" "$prefix/bin/aolab" run "$work/my_ao/my_ao.yaml" --size 96x54 --frames 1 --warmup 0 \
  --strict --out "$work/my_ao/out" > run.txt 2>&1 || fail "run my_ao: $(cat run.txt)"
[ -s "$work/my_ao/out/final.png" ] || fail "no final.png from my_ao"
echo "install stands alone; my_ao: $(grep -c '^ok' check.txt) checks passed"
