// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The keys a blackboard entry can have: Blackboard::createEntryImpl refuses
// the others, and ImportBlackboardFromJSON skips them.
#pragma once

#include <string_view>

namespace BT::detail {

/// A name, or "@" and a name without another '@' (the root's entry).
inline bool isEntryKey(std::string_view key) {
  if (!key.empty() && key.front() == '@') {
    return key.size() > 1 && key.find('@', 1) == std::string_view::npos;
  }
  return !key.empty();
}

}  // namespace BT::detail
