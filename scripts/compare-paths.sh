#!/usr/bin/env bash
# Compares the Bulldozer paths of two builds (before / after a planner change):
#   bash scripts/compare-paths.sh OLD_BUILD_DIR NEW_BUILD_DIR [SEEDS_PER_FAMILY=75]
# - path.csv of `bulldozer plan` (defaults, paper fill and flood fill, point robot and 0.05 m
#   radius) on every map in maps/, compared byte for byte;
# - every path of the property test's random maps (bulldozer_path_dump: 7 families x N seeds, paper
#   and flood fill), compared line by line.
# Needs the targets bulldozer and bulldozer_path_dump built in both directories.
set -euo pipefail
cd "$(dirname "$0")/.."
old=$1 new=$2 seeds=${3:-75}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
same=0 differ=0
for map in maps/*.yaml; do
  for opts in "" "--fill flood" "--robot-radius 0.05"; do
    for side in old new; do
      dir=$old; [ "$side" = new ] && dir=$new
      "$dir/app/bulldozer" plan --map "$map" $opts --out "$tmp/$side.csv" >/dev/null 2>&1 || true
    done
    if cmp -s "$tmp/old.csv" "$tmp/new.csv"; then same=$((same + 1)); else
      differ=$((differ + 1)); echo "path.csv differs: $map $opts"; fi
    rm -f "$tmp/old.csv" "$tmp/new.csv"
  done
done
echo "maps/: $same path.csv identical, $differ different"
"$old/tests/bulldozer_path_dump" "$seeds" >"$tmp/old.txt"
"$new/tests/bulldozer_path_dump" "$seeds" >"$tmp/new.txt"
total=$(wc -l <"$tmp/new.txt")
changed=$(diff "$tmp/old.txt" "$tmp/new.txt" | grep -c '^>' || true)
echo "random maps: $total plans, $((total - changed)) identical paths, $changed different"
diff "$tmp/old.txt" "$tmp/new.txt" | grep '^>' | cut -d' ' -f2-6 || true
