#!/usr/bin/env bash
# README's test command: installs the dependencies, builds (scripts/build.sh: Release, ./build),
# and runs the whole ctest suite, which includes the fast checks: every fuzz target replaying its
# corpus (FuzzCorpus.*), the translations (Translations.CompleteAndCurrent) and the 3-D view on a
# real X server (FieldView3D.OpenGL). Any failure fails the command; a test that cannot run fails
# its configure or itself (nothing is left out quietly). CI's .ci/run adds the whole suite under
# ASan + UBSan + LSan (scripts/sanitize.sh asan); ThreadSanitizer, a short fuzz run per target and
# the benchmark tables' freshness check are .ci/run's too (README, "Tests").
set -euo pipefail
cd "$(dirname "$0")/.."
stamp() { echo "== run-tests.sh: $1 after ${SECONDS} s ($(date -u +%T), load $(cut -d' ' -f1-3 /proc/loadavg))"; }
bash scripts/install-deps.sh
stamp "dependencies installed"
bash scripts/build.sh
stamp "built"
(cd build && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j2 --timeout 900)
stamp "the whole suite passed"
