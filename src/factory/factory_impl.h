// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/xml_parsing.h"

namespace BT {

struct BehaviorTreeFactory::PImpl {
  std::unordered_map<std::string, NodeBuilder> builders;
  std::unordered_map<std::string, TreeNodeManifest> manifests;
  std::set<std::string> builtin_IDs;
  std::shared_ptr<std::unordered_map<std::string, int>> scripting_enums;
  std::shared_ptr<PolymorphicCastRegistry> polymorphic_registry;
  std::unordered_map<std::string, SubstitutionRule> substitution_rules;
  std::vector<std::string> substitution_order;  // rules are tried in insertion order
  std::unique_ptr<XMLParser> parser;
  bool strict = false;
  std::shared_ptr<TreeClock> clock;  // for new trees; null: the steady clock
  std::vector<CreationWarning> warnings;
  std::unordered_set<std::string> warned;  // each warning is printed once

  /// Adds or replaces the rule of `filter` in `rules`, keeping its first
  /// place in `order`: both or neither (out of memory, the order named a
  /// filter with no rule).
  static void addRule(std::unordered_map<std::string, SubstitutionRule>& rules,
                      std::vector<std::string>& order, const std::string& filter,
                      SubstitutionRule&& rule);

  /// The tree to create after createTreeFromText/File loaded a document.
  std::string mainTreeOfLastLoad() const;

  /// The first rule (in insertion order) matching the node, or nullptr.
  const SubstitutionRule* findRule(const std::string& name, const std::string& ID,
                                   const std::string& path) const;

  /// The substitute node, or nullptr when no rule applies.
  std::unique_ptr<TreeNode> buildSubstitute(const std::string& name, const std::string& ID,
                                            const NodeConfig& config) const;
};

}  // namespace BT
