#!/usr/bin/env bash
# Regenerates the measured tables of BENCHMARKS.md ("bulldozer bench" sections) in place.
#   bash scripts/regenerate-benchmarks.sh            # the full set (tens of minutes on 2 cores)
#   RUNS=3 SAMPLE=10 bash scripts/regenerate-benchmarks.sh   # quicker, coarser
# Environment: RUNS (warm runs per measurement, default 5), SAMPLE (Moving AI queries per map,
# default 20; each query runs once cold and MOVINGAI_RUNS times warm, default 1), TIMEOUT
# (seconds per plan, default 2), MOVINGAI (folder with the .scen files, default
# ../shared/benchmarks/movingai next to the main clone), BUILD_DIR (default build). Raw CSV/JSON go to
# $BUILD_DIR/benchmarks/. SPLICE_ONLY=1 skips the runs and splices the last results again.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-5}
SAMPLE=${SAMPLE:-20}
TIMEOUT=${TIMEOUT:-2}
if [ -z "${MOVINGAI:-}" ]; then
  # Next to the repository; from a git worktree, next to its main clone.
  MOVINGAI=../shared/benchmarks/movingai
  common=$(git rev-parse --path-format=absolute --git-common-dir 2>/dev/null || true)
  if [ ! -d "$MOVINGAI" ] && [ -n "$common" ]; then MOVINGAI=$common/../../shared/benchmarks/movingai; fi
fi
BUILD_DIR=${BUILD_DIR:-build}
MOVINGAI_RUNS=${MOVINGAI_RUNS:-1}

launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if [ -z "${SPLICE_ONLY:-}" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
  cmake --build "$BUILD_DIR" -j2 --target bulldozer >/dev/null
fi
bin=$BUILD_DIR/app/bulldozer
out=$BUILD_DIR/benchmarks
mkdir -p "$out"

run() {  # name, then the bench arguments
  local name=$1
  shift
  echo "bench $* ..." >&2
  "$bin" bench "$@" --csv "$out/$name.csv" --json "$out/$name.json" >"$out/$name.md"
}

if [ -z "${SPLICE_ONLY:-}" ]; then
run paper paper --runs "$RUNS" --timeout "$TIMEOUT"
run optimizers optimizers --runs "$RUNS" --timeout "$TIMEOUT"
run scaling scaling --runs "$(( RUNS < 3 ? RUNS : 3 ))" --timeout 60
for scen in "$MOVINGAI"/*.scen; do
  [ -e "$scen" ] || { echo "no .scen files in $MOVINGAI" >&2; exit 1; }
  name=movingai-$(basename "$scen" .map.scen)
  run "$name" movingai "$scen" --sample "$SAMPLE" --runs "$MOVINGAI_RUNS" --timeout "$TIMEOUT" \
    --planners bulldozer,astar,prm,rrt-connect,rrt,fluid,apf,adaptive-apf
done
fi

# Replace the text between "<!-- bench:NAME:begin -->" and "<!-- bench:NAME:end -->".
splice() {
  local name=$1 file=$2
  grep -q "^<!-- bench:$name:begin -->\$" BENCHMARKS.md || { echo "BENCHMARKS.md: no bench:$name markers" >&2; exit 1; }
  awk -v begin="<!-- bench:$name:begin -->" -v end="<!-- bench:$name:end -->" -v file="$file" '
    $0 == begin { print; while ((getline line < file) > 0) print line; skip = 1; next }
    $0 == end { skip = 0 }
    !skip { print }' BENCHMARKS.md >BENCHMARKS.md.tmp
  mv BENCHMARKS.md.tmp BENCHMARKS.md
}
splice paper "$out/paper.md"
splice optimizers "$out/optimizers.md"
splice scaling "$out/scaling.md"
for md in "$out"/movingai-*.md; do
  splice "$(basename "$md" .md)" "$md"
done
echo "BENCHMARKS.md updated (raw data in $out)" >&2
