// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A JSON value as an error message quotes it. nlohmann's dump() recurses
// once per level of nesting: a value nested 100,000 deep (a `json:` port
// literal in a tree file, a blackboard import, a Groot2 request) overflowed
// the stack while its error message was being written.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace BT::detail {

/// Whether `value` nests at most `levels` arrays or objects (bounded
/// recursion: it stops at the first deeper one).
template <typename Json>
bool nestsAtMost(const Json& value, int levels) {
  if (!value.is_structured()) {
    return true;
  }
  if (levels == 0) {
    return false;
  }
  for (const auto& element : value) {
    if (!nestsAtMost(element, levels - 1)) {
      return false;
    }
  }
  return true;
}

/// `value`'s JSON text, cut after `max_bytes` ("..."), or for an array or
/// object nested more than 16 levels its kind and size.
template <typename Json>
std::string shownJson(const Json& value, size_t max_bytes = 200) {
  if (!nestsAtMost(value, 16)) {
    return std::string(value.is_array() ? "an array" : "an object") + " of " +
           std::to_string(value.size()) + (value.is_array() ? " elements" : " members") +
           " nested more than 16 levels";
  }
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > max_bytes) {
    text.resize(max_bytes > 3 ? max_bytes - 3 : 0);
    text += "...";
  }
  return text;
}

}  // namespace BT::detail
