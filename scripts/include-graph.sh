#!/usr/bin/env bash
# Usage: scripts/include-graph.sh [--check] [SOURCE_DIR]
# Prints which room of core/ includes which (project includes only), as "room -> rooms". With
# --check, prints instead each include that runs against the order of the rooms' table in
# docs/architecture.md (a room includes only rooms listed above it) and exits 1 if there is one.
check=false
if [ "$1" = --check ]; then check=true; shift; fi
source_dir=${1:-$(dirname "$0")/..}
cd "$source_dir/core" || exit 2

includes_of() {
  grep -rhoE '^#include "[^"]+"' "$1" | sed -E 's/#include "([^"]+)"/\1/' | while read -r inc; do
    case "$inc" in
      aolab/*) echo include ;;
      */*) [ -d "${inc%%/*}" ] && echo "${inc%%/*}" ;;
      *) ;;
    esac
  done | sort -u | grep -vx "$1"
}

if ! $check; then
  for room in */; do
    room=${room%/}
    echo "$room -> $(includes_of "$room" | tr '\n' ' ')"
  done
  exit 0
fi

# The first column of the table under "The rooms of core/": `include/aolab/`, `io/`, ...
mapfile -t order < <(sed -n '/^### The rooms of core/,/^### /p' ../docs/architecture.md |
                       grep -oE '^\| `[a-z_]+/' | sed -E 's/^\| `([a-z_]+)\//\1/')
[ "${#order[@]}" -gt 0 ] || { echo "docs/architecture.md: no table of rooms" >&2; exit 2; }
rank_of() {
  for i in "${!order[@]}"; do [ "${order[$i]}" = "$1" ] && { echo "$i"; return; }; done
  echo -1
}
status=0
for room in */; do
  room=${room%/}
  rank=$(rank_of "$room")
  if [ "$rank" -lt 0 ]; then echo "core/$room: not in docs/architecture.md's table of rooms"; status=1; continue; fi
  for dep in $(includes_of "$room"); do
    if [ "$(rank_of "$dep")" -ge "$rank" ] || [ "$(rank_of "$dep")" -lt 0 ]; then
      echo "core/$room includes $dep/, which is not above it: $(grep -rlE "^#include \"$dep/" "$room" | tr '\n' ' ')"
      status=1
    fi
  done
done
exit $status
