#!/usr/bin/env bash
# Compares the Bulldozer paths of two builds (before / after a planner change):
#   bash scripts/compare-paths.sh OLD_BUILD_DIR NEW_BUILD_DIR [SEEDS_PER_FAMILY=75]
# bulldozer_path_dump (tools/path_dump.cpp) of both builds plans the property
# test's random maps (7 families x N seeds, paper and flood fill, every fourth with a robot radius)
# and every map in maps/ (paper and flood fill, point robot and 0.05 m), printing every path point
# with 17 significant digits (what path.csv is written from); the outputs are compared line by line.
# A build directory or the bulldozer_path_dump binary itself may be given (/work/baseline holds one).
# OLD_SET / NEW_SET: planner parameters for that side's plans ("stages=paper": the paper's
# construction of a build with issue #25's stages against one from before them).
set -euo pipefail
cd "$(dirname "$0")/.."
old=$1 new=$2 seeds=${3:-75}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# A bare binary, or a build dir: tools/ since issue #24, tests/ in a build from before it.
dump() {
  if [ -x "$1" ] && [ ! -d "$1" ]; then echo "$1"
  elif [ -x "$1/tools/bulldozer_path_dump" ]; then echo "$1/tools/bulldozer_path_dump"
  else echo "$1/tests/bulldozer_path_dump"; fi
}
BULLDOZER_DUMP_SET="${OLD_SET:-}" "$(dump "$old")" "$seeds" maps/*.yaml >"$tmp/old.txt"
BULLDOZER_DUMP_SET="${NEW_SET:-}" "$(dump "$new")" "$seeds" maps/*.yaml >"$tmp/new.txt"
total=$(wc -l <"$tmp/new.txt")
changed=$(diff "$tmp/old.txt" "$tmp/new.txt" | grep -c '^>' || true)
echo "$total plans, $((total - changed)) identical paths, $changed different"
diff "$tmp/old.txt" "$tmp/new.txt" | grep '^>' | cut -d' ' -f2-7 || true
