#!/usr/bin/env bash
# Sanitizer builds of the test suite (ISSUE15), gcc, -O1 -g, ccache, two jobs.
#   asan: build-asan/, AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer), everything
#         built, the whole ctest suite run.
#   tsan: build-tsan/, ThreadSanitizer, the test binaries of the code that starts threads, whole
#         (transport_tests: the link session; widgets_tests: every main window has a planning
#         worker, a map reader, a robot link and a tracking simulator; the planner has no threads).
# Any sanitizer report fails the test; suppressions (third-party code only) in tests/sanitizers/.
# Usage: scripts/sanitize.sh asan|tsan [TEST_BINARY...]
#   With test binaries (e.g. transport_tests planner_tests) only those are built and run, whole.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
supp=$root/tests/sanitizers
mode=${1:-}
case "$mode" in
  asan | tsan) shift ;;
  *) echo "usage: scripts/sanitize.sh asan|tsan [TEST_BINARY...]" >&2 && exit 2 ;;
esac
binaries=("$@")
common="-fno-omit-frame-pointer -O1 -g -DNDEBUG"

configure() {  # configure BUILD_DIR SANITIZER_FLAGS [CMAKE_ARGS...]
  local dir=$1 flags=$2
  shift 2
  CC=gcc CXX=g++ cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$common" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
    -DCMAKE_SHARED_LINKER_FLAGS="$flags" "$@" >/dev/null
}

nodeDeps() {  # node-mavlink for the link interop tests, as scripts/install-deps.sh installs it
  mkdir -p "$1/node"
  cp tests/interop/package.json tests/interop/package-lock.json "$1/node/"
  [ -d "$1/node/node_modules/node-mavlink" ] || npm ci --prefix "$1/node" --no-audit --no-fund >/dev/null
}

stamp() { echo "== sanitize.sh $mode: $1 $(date -u +%T), load $(cut -d' ' -f1-3 /proc/loadavg)"; }

export QT_QPA_PLATFORM=offscreen
stamp start
case "$mode" in
  asan)
    # Set before the build too: gtest_discover_tests runs the test binaries at build time.
    asan=halt_on_error=1:abort_on_error=0:strict_string_checks=1:suppressions=$supp/asan.supp
    export ASAN_OPTIONS=$asan:detect_leaks=1
    export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp
    export LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0
    configure build-asan "-fsanitize=address,undefined -fno-sanitize-recover=undefined"
    if [ ${#binaries[@]} -eq 0 ]; then
      cmake --build build-asan -j2
      nodeDeps build-asan
      stamp built
      (cd build-asan && ctest -j2 --timeout 1800 --output-on-failure -E '^FieldView3D\.OpenGL$')
      # The one test on a real GL driver (xvfb, Mesa llvmpipe) runs with ASan and UBSan but without
      # LeakSanitizer: Mesa unloads its driver at exit, so the driver's and libdbus's allocations are
      # reported from an "<unknown module>" that no suppression can name.
      (cd build-asan && ASAN_OPTIONS=$asan:detect_leaks=0 ctest --timeout 1800 --output-on-failure \
        -R '^FieldView3D\.OpenGL$')
    else
      cmake --build build-asan -j2 --target "${binaries[@]}"
      nodeDeps build-asan
      stamp built
      for b in "${binaries[@]}"; do build-asan/tests/"$b"; done
    fi
    stamp tested
    ;;
  tsan)
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp
    configure build-tsan "-fsanitize=thread"
    [ ${#binaries[@]} -gt 0 ] || binaries=(transport_tests widgets_tests)
    cmake --build build-tsan -j2 --target "${binaries[@]}"
    stamp built
    for b in "${binaries[@]}"; do build-tsan/tests/"$b"; done
    stamp tested
    ;;
esac
