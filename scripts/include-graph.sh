#!/usr/bin/env bash
# Usage: scripts/include-graph.sh [SOURCE_DIR]. Prints, for each room of core/, the rooms it includes.
# Which room of core/ includes which (project includes only), as "room -> rooms".
cd "${1:-$(dirname "$0")/..}/core"
for room in */; do
  room=${room%/}
  deps=$(grep -rhoE '#include "[^"]+"' "$room" | sed -E 's/#include "([^"]+)"/\1/' | while read -r inc; do
    case "$inc" in
      aolab/*) echo include ;;
      */*) echo "${inc%%/*}" ;;
      *) ;;
    esac
  done | sort -u | grep -vx "$room" | tr '\n' ' ')
  echo "$room -> $deps"
done
