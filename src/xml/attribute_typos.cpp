// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Attributes that look like a misspelt pre- or post-condition. 4.x keeps any
// attribute it does not know among a node's other attributes without a word,
// so `_skipif="true"` (for `_skipIf`) left the node to run every time. Only
// near misses are reported: a program may give its nodes attributes of its
// own, also with a leading underscore.
#include <array>
#include <string_view>
#include <vector>

#include "util/strings.h"
#include "xml/tree_builder.h"

namespace BT::detail {

std::string misspeltConditionProblem(std::string_view name, bool is_subtree) {
  // What the loader or the writers give a meaning to: never a typo.
  constexpr std::array<std::string_view, 3> kKnown = {"_uid", "_fullpath", "_autoremap"};
  for (std::string_view known : kKnown) {
    if (name == known) {
      return {};
    }
  }
  std::vector<std::string_view> meant;
  for (const auto& pre : PreCondNames) {
    meant.emplace_back(pre);
  }
  for (const auto& post : PostCondNames) {
    meant.emplace_back(post);
  }
  if (is_subtree) {
    meant.emplace_back("_autoremap");
  }
  const std::string closest = closestName(name, meant);
  if (closest.empty()) {
    return {};
  }
  return "the attribute [" + shownInMessage(name) +
         "] is no pre- or post-condition and is ignored; did you mean '" + closest + "'?";
}

}  // namespace BT::detail
