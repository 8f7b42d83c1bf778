#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer) in ./build-asan.
# Any sanitizer report aborts the test process, so it fails that test. Extra arguments go to ctest
# (e.g. -R Kitchen). JOBS=n sets the build and ctest parallelism (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-$(nproc)}"
bash scripts/setup-debian.sh
# Set before the build too: gtest_discover_tests runs every test executable while building.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-tests.supp:print_suppressions=0"
cmake -S . -B build-asan -DKNOTSPAN_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="-O1 -g" >/dev/null
cmake --build build-asan -j"$jobs"
cd build-asan
ctest --output-on-failure -j"$jobs" --timeout 1800 "$@"
