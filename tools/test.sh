#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# The test command: installs the Debian packages, builds everything with
# AddressSanitizer and UndefinedBehaviorSanitizer and runs the whole suite,
# then runs the concurrency tests under ThreadSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh

# Every test, with AddressSanitizer and UndefinedBehaviorSanitizer.
build_dir=${CANOPY_TEST_BUILD_DIR:-build/asan}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug -DBTCPP_SANITIZE="address;undefined" >/dev/null
cmake --build "$build_dir" -j2
ctest --test-dir "$build_dir" --output-on-failure -j2

# The multi-threaded tests again, with ThreadSanitizer: async actions, the
# loggers' writer threads, the Groot2 server and breakpoints, ManualClock timers.
tsan_dir=${CANOPY_TSAN_BUILD_DIR:-build/tsan}
cmake -S . -B "$tsan_dir" -DCMAKE_BUILD_TYPE=Debug -DBTCPP_SANITIZE=thread \
  -DBTCPP_BUILD_EXAMPLES=OFF >/dev/null
tsan_tests=(unit_async unit_loggers unit_groot2 unit_factory)
cmake --build "$tsan_dir" -j2 --target "${tsan_tests[@]}"
for t in "${tsan_tests[@]}"; do
  echo "ThreadSanitizer: $t"
  TSAN_OPTIONS="halt_on_error=1 suppressions=$PWD/tests/tsan.supp" \
    "$tsan_dir/tests/$t" --gtest_brief=1
done
