// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/strings.h"

#include <algorithm>

namespace BT::detail {

size_t editDistance(std::string_view a, std::string_view b) {
  // Two rolling rows of the Wagner-Fischer table.
  std::vector<size_t> prev(b.size() + 1);
  std::vector<size_t> cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); j++) {
    prev[j] = j;
  }
  for (size_t i = 1; i <= a.size(); i++) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); j++) {
      const size_t substitution = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, substitution});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closestName(std::string_view name,
                        const std::vector<std::string_view>& candidates) {
  // A suggestion is for a typo in a name someone wrote. Past this length
  // there is none to make, and the table would cost length x length per
  // candidate (a 10,000-character ID took seconds to be refused).
  constexpr size_t kLongestSuggested = 256;
  if (name.size() > kLongestSuggested) {
    return {};
  }
  const size_t limit = std::max<size_t>(2, name.size() / 3);
  size_t best = limit + 1;
  std::string_view winner;
  for (const auto& candidate : candidates) {
    if (candidate == name) {
      continue;
    }
    // The distance is at least the difference of the lengths.
    const size_t length_gap = candidate.size() > name.size() ? candidate.size() - name.size()
                                                             : name.size() - candidate.size();
    if (length_gap >= best) {
      continue;
    }
    const size_t distance = editDistance(name, candidate);
    if (distance < best) {
      best = distance;
      winner = candidate;
    }
  }
  return std::string(winner);
}

std::string shownInMessage(std::string_view text) {
  constexpr size_t kShownWhole = 256;
  constexpr size_t kShownStart = 200;
  if (text.size() <= kShownWhole) {
    return std::string(text);
  }
  size_t cut = kShownStart;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    cut--;  // not inside a UTF-8 sequence
  }
  std::string shown(text.substr(0, cut));
  shown += "... (";
  shown += std::to_string(text.size());
  shown += " bytes)";
  return shown;
}

std::string didYouMean(std::string_view name,
                       const std::vector<std::string_view>& candidates) {
  std::string best = closestName(name, candidates);
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

}  // namespace BT::detail
