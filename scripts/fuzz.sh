#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) in build-fuzz/ with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (the planner library instrumented too) and runs each for
# SECONDS_PER_TARGET seconds (default 600, as ISSUE15 asks) on a copy of its seed corpus.
# Prints per target: executions, coverage (libFuzzer's final "cov:"), time, and any crash file.
# Exits 1 when any target found something (a crash, leak, timeout or out-of-memory file, or a
# non-zero exit), after running them all; the finding's input is kept in build-fuzz/runs/TARGET/
# artifacts/ (add it to tests/fuzz/corpus/TARGET/ with the fix: ctest's FuzzCorpus.TARGET then
# replays it for good).
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]   (targets without the _fuzz suffix)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${1:-600}
shift || true
build=$root/build-fuzz
jobs=${FUZZ_JOBS:-2}
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DBULLDOZER_FUZZ=ON -DBULLDOZER_BUILD_GUI=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$san -fsanitize=fuzzer-no-link" \
  -DCMAKE_CXX_FLAGS="$san -fsanitize=fuzzer-no-link" >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in "$root"/tests/fuzz/*_fuzz.cpp; do
    t=$(basename "$f" _fuzz.cpp)
    targets+=("$t")
  done
fi
cmake --build "$build" -j"$jobs" --target "${targets[@]/%/_fuzz}"

out=$build/runs
mkdir -p "$out"
failed=()
printf '%-18s %12s %8s %8s  %s\n' target executions cov seconds crash
for t in "${targets[@]}"; do
  work=$out/$t
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp -r "$root/tests/fuzz/corpus/$t/." "$work/corpus/"
  start=$(date +%s)
  set +e
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/tests/fuzz/${t}_fuzz" "$work/corpus" -max_total_time="$seconds" -rss_limit_mb=2048 \
    -timeout=20 -print_final_stats=1 -artifact_prefix="$work/artifacts/" >"$work/log" 2>&1
  rc=$?
  set -e
  end=$(date +%s)
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o "[0-9]*$" | tail -1 || true)
  cov=$(grep -oE '(#[0-9]+|DONE) +.*cov: [0-9]+' "$work/log" | grep -oE 'cov: [0-9]+' | tail -1 | grep -o "[0-9]*" || true)
  crash=$(ls "$work/artifacts" 2>/dev/null | head -1)
  printf '%-18s %12s %8s %8s  %s\n' "$t" "${execs:-?}" "${cov:-?}" "$((end - start))" \
    "${crash:+$work/artifacts/$crash}"
  if [ "$rc" -ne 0 ] || [ -n "$crash" ]; then
    failed+=("$t")
    tail -30 "$work/log" >&2
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in ${failed[*]} (logs and inputs in $out/)" >&2
  exit 1
fi
