#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite with ctest, then the whole suite
# again under ASan + UBSan + LSan (scripts/sanitize.sh asan), then the threaded tests under
# ThreadSanitizer (scripts/sanitize.sh tsan) when there is time left.
# The sanitizer suite costs a second build (about 30 min cold on 2 cores, a minute with a warm
# ccache) and about 6-8 min of tests (BENCHMARKS.md, SANITIZERS). It runs whole when the first part
# took less than RUN_TESTS_ASAN_BUDGET seconds (default 35 min), so that a cold machine still ends
# inside CI's 90 minutes; otherwise only the link's part (transport_tests) runs, and this says so.
# ThreadSanitizer (a third build, of the link's and the widget tests, about 20 min cold, a minute
# warm; 4 min of tests) runs when less than RUN_TESTS_TSAN_BUDGET seconds (default 60 min) have
# passed by then; otherwise this says it was left out.
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${RUN_TESTS_ASAN_BUDGET:-2100}
tsanBudget=${RUN_TESTS_TSAN_BUDGET:-3600}
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j2 --timeout 900)
if [ "$SECONDS" -lt "$budget" ]; then
  echo "run-tests.sh: the whole suite under ASan + UBSan + LSan (after ${SECONDS} s)"
  bash scripts/sanitize.sh asan
else
  echo "run-tests.sh: ${SECONDS} s used (budget ${budget} s): only the link session and transports" \
    "(transport_tests) under ASan + UBSan + LSan, the whole sanitizer suite would not fit CI's time"
  bash scripts/sanitize.sh asan transport_tests
fi
if [ "$SECONDS" -lt "$tsanBudget" ]; then
  echo "run-tests.sh: the threaded tests under ThreadSanitizer (after ${SECONDS} s)"
  bash scripts/sanitize.sh tsan
else
  echo "run-tests.sh: ${SECONDS} s used (budget ${tsanBudget} s): ThreadSanitizer left out," \
    "it would not fit CI's time (run: bash scripts/sanitize.sh tsan)"
fi
