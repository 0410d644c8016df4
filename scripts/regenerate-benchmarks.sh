#!/usr/bin/env bash
# Regenerates every generated table of BENCHMARKS.md (the "<!-- bench:NAME:begin/end -->" blocks)
# in place, each stamped with the commit, the hash of the code it describes (scripts/benchmark-
# code.sh; scripts/check-benchmarks.sh fails CI when it is stale), the machine and the settings.
# Run it on a quiet machine, with the code committed (it refuses uncommitted changes to that code).
#   bash scripts/regenerate-benchmarks.sh          # the full set (about 30 minutes on 2 cores)
#   QUICK=1 OUT=/tmp/b.md bash scripts/regenerate-benchmarks.sh   # coarse settings, a few minutes,
#                                                  # stamped quick=1 (the check refuses those)
# Blocks:
#   headline            bench paper's and bench movingai's headline tables, merged
#   paper, optimizers, scaling, movingai-*   `bulldozer bench ...` as it prints them
#   tracking            planner_benchmarks BM_Tracking (the tracking figures, not speed)
#   field-fill          planner_benchmarks BM_RepulsiveField, BM_GaussianBlurSameSigma,
#                       BM_PotentialField, BM_Blocks, BM_BlockValues, BM_Fill
#   planning            planner_benchmarks BM_PaperMapWarm/Cold, BM_Big1000Warm/Cold
#   robot               planner_benchmarks BM_RobotPlan (footprint and clearance)
# Environment: RUNS (warm runs per `bench` measurement, default 5), SAMPLE (Moving AI queries per
# map, default 20; each once cold and MOVINGAI_RUNS times warm, default 1), TIMEOUT (s per plan,
# default 2), REPETITIONS and MIN_TIME (Google Benchmark's, default 3 and 0.5 s), MOVINGAI (folder
# of .scen files, default ../shared/benchmarks/movingai next to the main clone), BUILD_DIR (default
# build), OUT (the file to write, default BENCHMARKS.md), QUICK=1 (RUNS=1 SAMPLE=2 TIMEOUT=0.5
# REPETITIONS=1 MIN_TIME=0.01), SPLICE_ONLY=1 (no runs: splice the last results again). Raw CSV /
# JSON go to $BUILD_DIR/benchmarks/.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${QUICK:-}" ]; then
  RUNS=${RUNS:-1} SAMPLE=${SAMPLE:-2} TIMEOUT=${TIMEOUT:-0.5} REPETITIONS=${REPETITIONS:-1}
  MIN_TIME=${MIN_TIME:-0.01}
fi
RUNS=${RUNS:-5}
SAMPLE=${SAMPLE:-20}
TIMEOUT=${TIMEOUT:-2}
REPETITIONS=${REPETITIONS:-3}
MIN_TIME=${MIN_TIME:-0.5}
MOVINGAI_RUNS=${MOVINGAI_RUNS:-1}
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-BENCHMARKS.md}
if [ -z "${MOVINGAI:-}" ]; then
  # Next to the repository; from a git worktree, next to its main clone.
  MOVINGAI=../shared/benchmarks/movingai
  common=$(git rev-parse --path-format=absolute --git-common-dir 2>/dev/null || true)
  if [ ! -d "$MOVINGAI" ] && [ -n "$common" ]; then MOVINGAI=$common/../../shared/benchmarks/movingai; fi
fi
if [ -n "$(bash scripts/benchmark-code.sh dirty)" ] && [ -z "${QUICK:-}" ]; then
  echo "regenerate-benchmarks.sh: the code the tables describe has uncommitted changes;" \
    "commit them first (the stamp names the commit):" >&2
  bash scripts/benchmark-code.sh dirty >&2
  exit 1
fi
code=$(bash scripts/benchmark-code.sh hash)
settings="RUNS=$RUNS SAMPLE=$SAMPLE TIMEOUT=$TIMEOUT REPETITIONS=$REPETITIONS MIN_TIME=$MIN_TIME MOVINGAI_RUNS=$MOVINGAI_RUNS"
[ -z "${QUICK:-}" ] || settings="QUICK: $settings"

launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if [ -z "${SPLICE_ONLY:-}" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
  cmake --build "$BUILD_DIR" -j2 --target bulldozer planner_benchmarks >/dev/null
fi
bin=$BUILD_DIR/app/bulldozer
out=$BUILD_DIR/benchmarks
mkdir -p "$out"
tables="python3 scripts/benchmark_tables.py"

# Each block's text: the stamp, then what made it.
stamped() {  # NAME, then the command that prints the block's tables
  local name=$1
  shift
  {
    $tables stamp "$code" "$settings" | sed "1s/ -->\$/${QUICK:+ quick=1} -->/"
    "$@"
  } >"$out/$name.block.md"
}

run() {  # name, then the bench arguments
  local name=$1
  shift
  echo "bench $* ..." >&2
  "$bin" bench "$@" --csv "$out/$name.csv" --json "$out/$name.json" >"$out/$name.md"
}

gbench() {  # name, filter, extra Google Benchmark flags
  local name=$1 filter=$2
  shift 2
  echo "planner_benchmarks --benchmark_filter=$filter ..." >&2
  "$BUILD_DIR/tests/planner_benchmarks" --benchmark_filter="$filter" --benchmark_format=json \
    --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@" >/dev/null
}

if [ -z "${SPLICE_ONLY:-}" ]; then
  run paper paper --runs "$RUNS" --timeout "$TIMEOUT"
  run optimizers optimizers --runs "$RUNS" --timeout "$TIMEOUT"
  run scaling scaling --runs "$((RUNS < 3 ? RUNS : 3))" --timeout 60
  for scen in "$MOVINGAI"/*.scen; do
    [ -e "$scen" ] || { echo "no .scen files in $MOVINGAI" >&2; exit 1; }
    name=movingai-$(basename "$scen" .map.scen)
    run "$name" movingai "$scen" --sample "$SAMPLE" --runs "$MOVINGAI_RUNS" --timeout "$TIMEOUT" \
      --planners bulldozer,astar,prm,rrt-connect,rrt,fluid,apf,adaptive-apf
  done
  # The tracking figures are deterministic: one repetition, one iteration.
  gbench tracking '^BM_Tracking/' --benchmark_min_time=0.000001
  gbench field-fill '^BM_(RepulsiveField|GaussianBlurSameSigma|PotentialField|Blocks|BlockValues|Fill)/' \
    --benchmark_repetitions="$REPETITIONS" --benchmark_min_time="$MIN_TIME"
  gbench planning '^BM_(PaperMap|Big1000)' --benchmark_repetitions="$REPETITIONS" \
    --benchmark_min_time="$MIN_TIME"
  gbench robot '^BM_RobotPlan/' --benchmark_min_time="$MIN_TIME"
fi

for name in paper optimizers scaling; do
  stamped "$name" cat "$out/$name.md"
done
for md in "$out"/movingai-*[0-9].md; do
  stamped "$(basename "$md" .md)" cat "$md"
done
stamped headline $tables headline "$out/paper.json" "$out"/movingai-*[0-9].json
stamped tracking $tables gbench "$out/tracking.json" "Tracking: planner_benchmarks BM_Tracking (map, condition)"
stamped field-fill $tables gbench "$out/field-fill.json" "Field, blocks, fill: planner_benchmarks"
stamped planning $tables gbench "$out/planning.json" "Planning: planner_benchmarks BM_PaperMap*, BM_Big1000*"
stamped robot $tables gbench "$out/robot.json" "Robot footprint and clearance: planner_benchmarks BM_RobotPlan (map, robot)"

# Replace the text between "<!-- bench:NAME:begin -->" and "<!-- bench:NAME:end -->" in $OUT.
[ "$OUT" = BENCHMARKS.md ] || cp BENCHMARKS.md "$OUT"
splice() {
  local name=$1 file=$2
  grep -q "^<!-- bench:$name:begin -->\$" "$OUT" || { echo "$OUT: no bench:$name markers" >&2; exit 1; }
  awk -v begin="<!-- bench:$name:begin -->" -v end="<!-- bench:$name:end -->" -v file="$file" '
    $0 == begin { print; while ((getline line < file) > 0) print line; skip = 1; next }
    $0 == end { skip = 0 }
    !skip { print }' "$OUT" >"$OUT.tmp"
  mv "$OUT.tmp" "$OUT"
}
for block in "$out"/*.block.md; do
  splice "$(basename "$block" .block.md)" "$block"
done
# Every block of the file must have been regenerated now.
bash scripts/check-benchmarks.sh "$OUT" >/dev/null || [ -n "${QUICK:-}" ] ||
  { bash scripts/check-benchmarks.sh "$OUT"; exit 1; }
echo "$OUT updated (raw data in $out)" >&2
