// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/utils/wildcards.hpp"

namespace BT {

// Greedy matching with a single back-track point (the last '*' seen): each
// '*' only ever moves forward, so the cost is O(|str| * |pattern|) worst case
// and linear in practice, with no recursion to overflow on long inputs.
bool wildcards_match(std::string_view str, std::string_view pattern) {
  size_t s = 0;
  size_t p = 0;
  size_t star = std::string_view::npos;
  size_t star_match = 0;
  while (s < str.size()) {
    // '*' first: a '*' in the text (a node may be named "*wip*") must not
    // consume the pattern's '*' as a literal character.
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      star_match = s;
    } else if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == str[s])) {
      s++;
      p++;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      s = ++star_match;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') {
    p++;
  }
  return p == pattern.size();
}

}  // namespace BT
