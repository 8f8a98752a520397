#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# The demo command: installs the Debian packages, builds the library and the
# door-crossing tutorial, and runs it: it prints the tree, then every status
# change (except back to IDLE), tick by tick.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh

build_dir=${CANOPY_DEMO_BUILD_DIR:-build/release}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DBTCPP_BUILD_TESTS=OFF >/dev/null
cmake --build "$build_dir" -j2 --target t05_crossdoor
"$build_dir/examples/t05_crossdoor"
