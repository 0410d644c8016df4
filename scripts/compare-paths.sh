#!/usr/bin/env bash
# Compares the Bulldozer paths of two builds (before / after a planner change):
#   bash scripts/compare-paths.sh OLD_BUILD_DIR NEW_BUILD_DIR [SEEDS_PER_FAMILY=75]
# bulldozer_path_dump (tools/path_dump.cpp) of both builds plans the property
# test's random maps (7 families x N seeds, paper and flood fill, every fourth with a robot radius)
# and every map in maps/ (paper and flood fill, point robot and 0.05 m), printing every path point
# with 17 significant digits (what path.csv is written from); the outputs are compared line by line.
set -euo pipefail
cd "$(dirname "$0")/.."
old=$1 new=$2 seeds=${3:-75}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$old/tests/bulldozer_path_dump" "$seeds" maps/*.yaml >"$tmp/old.txt"
"$new/tests/bulldozer_path_dump" "$seeds" maps/*.yaml >"$tmp/new.txt"
total=$(wc -l <"$tmp/new.txt")
changed=$(diff "$tmp/old.txt" "$tmp/new.txt" | grep -c '^>' || true)
echo "$total plans, $((total - changed)) identical paths, $changed different"
diff "$tmp/old.txt" "$tmp/new.txt" | grep '^>' | cut -d' ' -f2-7 || true
