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

std::string_view trim(std::string_view text);

}  // namespace BT::detail
