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

/// What the builder reads of a node element for every node it creates,
/// found with one pass over the attributes (a lookup per attribute and per
/// use cost create/10000 ≈75 instructions per node).
struct ElementIdentity {
  std::string_view element_name;
  bool explicit_form = false;       // Action, Condition, Control, Decorator, SubTree
  const char* id_attr = nullptr;    // nullptr when absent
  const char* name_attr = nullptr;  // nullptr when absent
  /// The registration ID: the ID attribute in explicit form ("" if absent),
  /// the element's name otherwise.
  std::string_view registrationId() const {
    if (explicit_form) {
      return id_attr != nullptr ? id_attr : "";
    }
    return element_name;
  }
};
ElementIdentity identityOf(const XmlElement* element);

/// What refuses an element when its node is created, not when the document
/// is loaded (05 §1, §6: a tree that is never instantiated may carry it).
/// A byte, not the message: the test runs for every node created.
enum class InstantiationProblem : uint8_t {
  NONE,
  ID_ON_COMPACT_ELEMENT,  // <MyAction ID="..."/>
  CONTROL_IN_NAME,        // a control character other than tab, CR, LF
};
InstantiationProblem instantiationProblem(const ElementIdentity& identity);
/// The message of a problem instantiationProblem() found.
std::string describe(InstantiationProblem problem, const ElementIdentity& identity);

/// True for Action, Condition, Control, Decorator and SubTree.
bool isExplicitCategory(std::string_view element_name);

/// The registration ID of a node element (its ID attribute in explicit form).
std::string registrationIdOf(const XmlElement* element);

}  // namespace BT::detail
