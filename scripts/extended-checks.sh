#!/usr/bin/env bash
# The checks that do not fit CI's 90 minutes beside README's test command and the ASan suite
# (.ci/run): run them before a release, after a change to threads, parsers or the planner's
# numbers. Every part runs; the first failure fails the command.
#   1. the threaded tests under ThreadSanitizer (scripts/sanitize.sh tsan: transport_tests and
#      widgets_tests, build-tsan/);
#   2. every fuzz target for FUZZ_SECONDS seconds (default 30) from its corpus (scripts/fuzz.sh);
#   3. BENCHMARKS.md's generated tables are not older than the code they describe
#      (scripts/check-benchmarks.sh; fails until scripts/regenerate-benchmarks.sh is re-run).
set -euo pipefail
cd "$(dirname "$0")/.."
part() { echo "== extended-checks.sh: $1 at ${SECONDS} s ($(date -u +%T), load $(cut -d' ' -f1-3 /proc/loadavg))"; }
part "1/3 ThreadSanitizer, the threaded tests"
bash scripts/sanitize.sh tsan
part "2/3 fuzzing, ${FUZZ_SECONDS:-30} s per target"
bash scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
part "3/3 benchmark tables against the code"
bash scripts/check-benchmarks.sh
part "all passed"
