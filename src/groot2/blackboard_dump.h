// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The `B` request: the blackboards of the named subtrees as one JSON
// document, with the external root blackboard under "ROOT".
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "behaviortree_cpp/blackboard.h"

namespace BT::detail {

using NamedBlackboards = std::vector<std::pair<std::string, Blackboard::Ptr>>;

/// `names` is the request text, subtree names separated by ';'. Unknown
/// names are ignored. std::runtime_error for the ambiguous cases of the spec
/// (a subtree named ROOT together with a root export, several roots). The
/// exports wait at most `lock_wait` in all for entries other threads hold
/// locked; one still held then is null (json/blackboard_export.h).
nlohmann::json dumpBlackboards(const std::string& names, const NamedBlackboards& subtrees,
                               std::chrono::nanoseconds lock_wait);

}  // namespace BT::detail
