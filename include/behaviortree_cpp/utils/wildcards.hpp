// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string_view>

namespace BT {

/// Whole-string match of `str` against `pattern`, where '*' matches any
/// sequence (also empty) and '?' exactly one character. Linear in practice
/// (greedy with one back-track point), never recursive. Thread-safe.
bool wildcards_match(std::string_view str, std::string_view pattern);

}  // namespace BT
