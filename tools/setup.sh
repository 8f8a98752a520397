#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# Installs the Debian 12 packages Canopy needs to build, test and benchmark.
# Idempotent: packages already present are skipped, and nothing is printed then.
set -euo pipefail

packages=(
  build-essential cmake pkg-config python3
  libexpat1-dev              # XML parsing (no nesting cap, line numbers)
  libtinyxml2-dev            # XML writing (the printer format of spec 14)
  nlohmann-json3-dev         # "json:" values, JSON export
  libboost-context-dev       # CoroActionNode (stackful coroutines)
  libgtest-dev libgmock-dev  # unit tests
  libbenchmark-dev           # bench/ (not part of the default test run)
  clang libclang-rt-14-dev   # libFuzzer targets and sanitizer runtimes
  valgrind                   # callgrind instruction counts in bench/
  libsqlite3-dev             # SqliteLogger (BTCPP_SQLITE_LOGGING)
  libzmq3-dev cppzmq-dev     # Groot2Publisher (BTCPP_GROOT_INTERFACE)
  libxml2-utils              # xmllint: the XSD test validates our XML with it
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
