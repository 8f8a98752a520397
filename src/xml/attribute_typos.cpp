// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Attributes that look like a misspelt pre- or post-condition. 4.x keeps any
// attribute it does not know among a node's other attributes without a word,
// so `_skipif="true"` (for `_skipIf`) left the node to run every time. Only
// near misses are reported: a program may give its nodes attributes of its
// own, also with a leading underscore (`_pose` is no typo of `_post`).
#include <array>
#include <cctype>
#include <string_view>

#include "util/strings.h"
#include "xml/tree_builder.h"

namespace BT::detail {

namespace {

bool equalIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (size_t i = 0; i < a.size(); i++) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

// A typo of `meant`: the same letters in another case (`_skipif`,
// `_OnSuccess`), or, for a name long enough that one edit cannot turn a
// word into it, one letter added, dropped or changed (`_sucessIf`).
bool looksLikeATypoOf(std::string_view name, std::string_view meant) {
  constexpr size_t kLongEnoughForOneEdit = 8;
  if (equalIgnoringCase(name, meant)) {
    return true;
  }
  const size_t gap = name.size() > meant.size() ? name.size() - meant.size()
                                                : meant.size() - name.size();
  return meant.size() >= kLongEnoughForOneEdit && gap <= 1 &&
         editDistance(name, meant) == 1;
}

}  // namespace

std::string misspeltConditionProblem(std::string_view name, bool is_subtree) {
  constexpr std::string_view kAutoremap = "_autoremap";
  if (name == kAutoremap) {
    return {};
  }
  std::string_view meant;
  for (const auto& condition : PreCondNames) {
    if (meant.empty() && looksLikeATypoOf(name, condition)) {
      meant = condition;
    }
  }
  for (const auto& condition : PostCondNames) {
    if (meant.empty() && looksLikeATypoOf(name, condition)) {
      meant = condition;
    }
  }
  if (meant.empty() && is_subtree && looksLikeATypoOf(name, kAutoremap)) {
    meant = kAutoremap;
  }
  if (meant.empty()) {
    return {};
  }
  return "the attribute [" + shownInMessage(name) +
         "] is no pre- or post-condition and is ignored; did you mean '" +
         std::string(meant) + "'?";
}

}  // namespace BT::detail
