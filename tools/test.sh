#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# The test command: installs the Debian packages, builds everything with
# AddressSanitizer and UndefinedBehaviorSanitizer, runs the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh

build_dir=${CANOPY_TEST_BUILD_DIR:-build/asan}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug -DBTCPP_SANITIZE="address;undefined" >/dev/null
cmake --build "$build_dir" -j2
ctest --test-dir "$build_dir" --output-on-failure -j2
