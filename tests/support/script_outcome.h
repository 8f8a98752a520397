// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Text forms of script results and blackboards, for tests and fuzzers that
// compare two runs (the general code against the fast forms): equal texts
// mean equal types, values and sequence numbers.
#pragma once

#include <cstdio>
#include <string>

#include "behaviortree_cpp/blackboard.h"

namespace canopy_test {

/// "<mangled type>:<value>", "<empty>", or "<type>:?" for a value that is
/// neither a string nor a number.
inline std::string describeValue(const BT::Any& value) {
  if (value.empty()) {
    return "<empty>";
  }
  std::string text = value.type().name();
  text += ':';
  if (value.isString()) {
    return text + "'" + value.cast<std::string>() + "'";
  }
  double number = 0;
  if (value.isNumber() && value.convertTo(number) == BT::detail::CastError::OK) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.17g", number);
    return text + buffer;
  }
  return text + "?";
}

/// Every entry of `bb` (not its parents): key, value and sequence number.
inline std::string describeBlackboard(const BT::Blackboard& bb) {
  std::string out;
  for (const auto& key : bb.getKeys()) {
    const auto entry = bb.getEntry(std::string(key));
    out += std::string(key) + "=" + describeValue(entry->value) + " seq " +
           std::to_string(entry->sequence_id) + "; ";
  }
  return out;
}

}  // namespace canopy_test
