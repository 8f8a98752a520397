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

# The concurrency tests again, with ThreadSanitizer.
tsan_dir=${CANOPY_TSAN_BUILD_DIR:-build/tsan}
cmake -S . -B "$tsan_dir" -DCMAKE_BUILD_TYPE=Debug -DBTCPP_SANITIZE=thread \
  -DBTCPP_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$tsan_dir" -j2 --target unit_async
TSAN_OPTIONS="halt_on_error=1" "$tsan_dir/tests/unit_async" --gtest_brief=1
