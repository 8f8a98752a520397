// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Structural checks of a document, done when it is loaded: element forms,
// known node IDs, children counts, names. Each failure is a RuntimeError
// located at the offending element.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "behaviortree_cpp/basic_types.h"
#include "xml/parser_state.h"

namespace BT::detail {

/// Where the verifier learns which node IDs exist.
struct NodeTypeLookup {
  std::function<std::optional<NodeType>(const std::string&)> type_of;
  std::function<std::vector<std::string_view>()> all_ids;  // for "did you mean"
};

/// Checks the <BehaviorTree> element `tree` (with ID `tree_id`) of `document`.
void verifyTree(const XmlElement* tree, const std::string& tree_id,
                std::string_view file, const NodeTypeLookup& lookup);

/// Checks a name used as a model (tree ID, SubTree ID, compact element name).
/// Returns the error text, or empty.
std::string modelNameError(std::string_view name);
/// modelNameError(name).empty(), without building a string.
bool modelNameOk(std::string_view name);

/// What refuses `element` when its node is created, not when the document
/// is loaded (05 §1, §6: a tree that is never instantiated may carry it):
/// an ID attribute on a compact element, a control character in the
/// instance name. Empty if none.
std::string instantiationError(const XmlElement* element);

/// True for Action, Condition, Control, Decorator and SubTree.
bool isExplicitCategory(std::string_view element_name);

/// The registration ID of a node element (its ID attribute in explicit form).
std::string registrationIdOf(const XmlElement* element);
/// The same, viewing the document.
std::string_view registrationIdView(const XmlElement* element);

}  // namespace BT::detail
