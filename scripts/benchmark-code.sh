#!/usr/bin/env bash
# The code BENCHMARKS.md's generated tables describe, and its hash (scripts/regenerate-benchmarks.sh
# stamps every table with it; scripts/check-benchmarks.sh compares). Usage:
#   scripts/benchmark-code.sh paths   # the paths, one a line
#   scripts/benchmark-code.sh hash    # the hash of those paths' trees at HEAD
#   scripts/benchmark-code.sh dirty   # the paths with changes HEAD does not have (none: nothing)
set -euo pipefail
cd "$(dirname "$0")/.."
# The planner's libraries but the robot link's (planner/link, planner/vehicle_sim: no generated
# table measures them), the command line's bench, the benchmark programs, their maps and random
# maps, and the scripts that make the tables.
paths=()
for p in planner/*; do
  case "$p" in planner/link | planner/vehicle_sim) ;; *) paths+=("$p") ;; esac
done
paths+=(app/cli tests/benchmark tests/support/random_maps.h tests/support/random_maps.cpp maps
  scripts/regenerate-benchmarks.sh scripts/benchmark_tables.py)
existing=()
for p in "${paths[@]}"; do [ -e "$p" ] && existing+=("$p"); done
case "${1:-}" in
  paths) printf '%s\n' "${existing[@]}" ;;
  hash) git ls-tree HEAD -- "${existing[@]}" | git hash-object --stdin | cut -c1-16 ;;
  dirty) git status --porcelain -- "${existing[@]}" ;;
  *) echo "usage: scripts/benchmark-code.sh paths|hash|dirty" >&2 && exit 2 ;;
esac
