#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (VOMCTS_SANITIZE=ON), in a tree of its own (${VOMCTS_ASAN_BUILD_DIR:-build-asan}).
# Any sanitizer report fails the test that triggered it (UBSan does not
# recover; ASan aborts). Left out, by name (VOMCTS_ASAN_EXCLUDE, a ctest -E
# regex): the slowest behaviour gate, 300 VO-planner episodes that take
# ~25 s normally and ~110 s here; it runs in the normal build. Also left out:
# the `sdk` label (install + out-of-tree example, .deb): the installed
# libraries would be instrumented and the user's project is not, so the link
# means nothing; both run in the normal build. And the `python` label: an
# ASan-built extension cannot load into the uninstrumented interpreter (the
# sanitized build does not build the package at all; this keeps it so).
set -euo pipefail
cd "$(dirname "$0")/.."
SOURCE_DIR=$PWD
BUILD_DIR=${VOMCTS_ASAN_BUILD_DIR:-build-asan}
JOBS=${VOMCTS_JOBS:-$(nproc)}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOMCTS_SANITIZE=ON ${VOMCTS_CMAKE_ARGS:-} >/dev/null
nice cmake --build "$BUILD_DIR" -j"$JOBS"
cd "$BUILD_DIR"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$SOURCE_DIR/scripts/lsan_suppressions.txt:print_suppressions=0}
EXCLUDE=${VOMCTS_ASAN_EXCLUDE:-'^Behaviour\.StaticObstaclesVoPlannersNeverCollide$'}
nice ctest --output-on-failure -j"$JOBS" --timeout 900 -E "$EXCLUDE" -LE "^(sdk|python)$"
