#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j2 --timeout 900)
# The whole suite under ASan/UBSan is estimated at about 20-25 min on a fresh 2-core machine but has
# not yet run to its end (BENCHMARKS.md, SANITIZERS); the link's Qt side has, and runs here.
echo "run-tests.sh: the link session and transports (transport_tests) under ASan + UBSan + LSan"
bash scripts/sanitize.sh asan transport_tests
