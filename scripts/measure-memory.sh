#!/usr/bin/env bash
# Peak memory (max RSS, /usr/bin/time -v) of `bulldozer plan`, `bulldozer bulldoze` and
# `bulldozer-studio --screenshot` on map4 resized to each size (scripts/scale-map.py), as a
# Markdown table on stdout (BENCHMARKS.md "Memory"):
#   bash scripts/measure-memory.sh [SIZES="100 250 500 1000 2000 4000 8000"]
# BUILD_DIR (default build); the maps go to $BUILD_DIR/memory/. A program that is not built is
# skipped ("-").
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
sizes=${1:-"100 250 500 1000 2000 4000 8000"}
out=$BUILD_DIR/memory
mkdir -p "$out"
cli=$BUILD_DIR/app/bulldozer
studio=$BUILD_DIR/app/studio/bulldozer-studio

peak() {  # command...: prints "max RSS in MB / wall seconds", or "-" when it failed
  local log
  log=$(mktemp)
  if /usr/bin/time -v "$@" >/dev/null 2>"$log"; then
    awk -F': ' '/Maximum resident set size/ { kb = $2 }
      /Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = t[n] + (n > 1 ? 60 * t[n-1] : 0) }
      END { printf "%.0f MB / %.2f s", kb / 1024, s }' "$log"
  else
    printf -- "- (%s)" "$(grep -v '^\s' "$log" | head -1)"
  fi
  rm -f "$log"
}

echo "| Size (px) | pixels | plan | plan, robot radius and clearance 3 px | bulldoze | bulldozer-studio --screenshot |"
echo "|--:|--:|--:|--:|--:|--:|"
for s in $sizes; do
  map=$out/map4-$s.yaml
  [ -e "$map" ] || python3 scripts/scale-map.py maps/map4.yaml "$s" "$map"
  res=$(awk '/^resolution:/ { print $2 }' "$map")
  radius=$(awk -v r="$res" 'BEGIN { printf "%.6g", 3 * r }')  # 3 px
  row="| $s | $((s * s)) | $(peak "$cli" plan --map "$map" --out "$out/path-$s.csv")"
  row="$row | $(peak "$cli" plan --map "$map" --robot-radius "$radius" --clearance "$radius" --out "$out/path-r-$s.csv")"
  row="$row | $(peak "$cli" bulldoze --map "$map" --trace "$out/trace-$s.json")"
  if [ -x "$studio" ]; then
    row="$row | $(QT_QPA_PLATFORM=offscreen peak "$studio" --screenshot "$out/studio-$s.png" "$map")"
  else
    row="$row | -"
  fi
  echo "$row |"
done
