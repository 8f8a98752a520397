// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace BT::detail {

/// Edit distance (insertions, deletions, substitutions) between two names.
size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `name` if it is close enough to be a plausible
/// typo (distance <= max(2, |name|/3)), else empty. Ties keep the first.
std::string closestName(std::string_view name, const std::vector<std::string_view>& candidates);

/// "; did you mean 'X'?" for the closest candidate, or "" when none is close.
std::string didYouMean(std::string_view name, const std::vector<std::string_view>& candidates);

/// `text` as an error message quotes it: whole up to 256 characters, else its
/// first 200 bytes (cut at a character boundary) and "... (N bytes)". A message is read by a person (and
/// copied into logs): a 50 MB attribute value made a 100 MB one.
std::string shownInMessage(std::string_view text);

/// `text` without leading and trailing blanks. Inline: every port of every
/// node built goes through it (detail::remappedKey).
inline std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && is_space(text.front())) {
    text.remove_prefix(1);
  }
  while (!text.empty() && is_space(text.back())) {
    text.remove_suffix(1);
  }
  return text;
}

}  // namespace BT::detail
