#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# The test command: installs the Debian packages, builds everything with
# AddressSanitizer and UndefinedBehaviorSanitizer and runs the whole suite,
# then runs the concurrency tests under ThreadSanitizer, then builds the
# libFuzzer targets with clang and runs them over their seeds.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh

# Every test, with AddressSanitizer and UndefinedBehaviorSanitizer.
build_dir=${CANOPY_TEST_BUILD_DIR:-build/asan}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug -DBTCPP_SANITIZE="address;undefined" \
  -DBTCPP_WERROR=ON >/dev/null
cmake --build "$build_dir" -j2
ctest --test-dir "$build_dir" --output-on-failure -j2

# The multi-threaded tests again, with ThreadSanitizer: async actions, the
# loggers' writer threads, the Groot2 server and breakpoints, ManualClock timers.
tsan_dir=${CANOPY_TSAN_BUILD_DIR:-build/tsan}
cmake -S . -B "$tsan_dir" -DCMAKE_BUILD_TYPE=Debug -DBTCPP_SANITIZE=thread \
  -DBTCPP_BUILD_EXAMPLES=OFF -DBTCPP_WERROR=ON >/dev/null
tsan_tests=(unit_async unit_loggers unit_groot2 unit_factory)
cmake --build "$tsan_dir" -j2 --target "${tsan_tests[@]}"
for t in "${tsan_tests[@]}"; do
  echo "ThreadSanitizer: $t"
  TSAN_OPTIONS="halt_on_error=1 suppressions=$PWD/tests/tsan.supp" \
    "$tsan_dir/tests/$t" --gtest_brief=1
done

# The libFuzzer targets, built with clang as a real fuzzing run builds them,
# and run once over their seeds. The gcc build above links them with a
# standalone driver, so an error only clang reports (its -Werror warnings
# differ) would otherwise go unseen until the next fuzzing run.
fuzz_dir=${CANOPY_FUZZ_BUILD_DIR:-build/fuzz}
CC=clang CXX=clang++ cmake -S . -B "$fuzz_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBTCPP_BUILD_FUZZERS=ON -DBTCPP_BUILD_TESTS=OFF -DBTCPP_BUILD_EXAMPLES=OFF \
  -DBTCPP_SANITIZE="address;undefined" -DBTCPP_WERROR=ON >/dev/null
fuzz_targets=(script_fuzzer:script xml_fuzzer:xml xml_scan_fuzzer:xml btlog_fuzzer:btlog json_fuzzer:json)
cmake --build "$fuzz_dir" -j2 --target "${fuzz_targets[@]%%:*}"
for entry in "${fuzz_targets[@]}"; do
  target=${entry%%:*}
  log="$fuzz_dir/$target.seeds.log"
  # Files, not the directory: libFuzzer only reads them, it never adds inputs.
  if ! "$fuzz_dir/fuzz/$target" -runs=0 fuzz/corpus/"${entry##*:}"/* >"$log" 2>&1; then
    cat "$log"
    exit 1
  fi
  echo "libFuzzer seeds: $target, $(grep -c '^Executed' "$log") inputs"
done
