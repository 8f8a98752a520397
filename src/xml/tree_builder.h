// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>
#include <string_view>

#include "xml/parser_state.h"

namespace BT::detail {

/// Instantiates the loaded tree `main_id` on `root_blackboard`: nodes,
/// ports (resolved to blackboard entries, types checked), subtrees with
/// their blackboards and remapping. Errors are located (file, line, tree,
/// node); problems 4.x reports only at tick time become warnings (or errors
/// in strict mode) in state.warnings.
Tree buildTree(ParserState& state, const Blackboard::Ptr& root_blackboard,
               const std::string& main_id);

/// Creation-time checks of built-in nodes that 4.x only makes when the node
/// is ticked. Returns the warning texts (not yet located).
std::vector<std::string> builtinNodeProblems(const std::string& id, const NodeConfig& config,
                                             size_t children);

/// The warning for attribute `name` (which starts with '_' and is no
/// condition) when it looks like a typo of a pre- or post-condition's name
/// (or, on a SubTree, of `_autoremap`): the same letters in another case, or
/// one edit from a name of 8 characters or more; empty otherwise.
std::string misspeltConditionProblem(std::string_view name, bool is_subtree);

}  // namespace BT::detail
