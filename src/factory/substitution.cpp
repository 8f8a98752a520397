// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Substitution rules: replacing nodes by name, ID or path when trees are built.
#include "behaviortree_cpp/utils/wildcards.hpp"
#include "factory/factory_impl.h"

namespace BT {

const BehaviorTreeFactory::SubstitutionRule* BehaviorTreeFactory::PImpl::findRule(
    const std::string& name, const std::string& ID, const std::string& path) const {
  for (const auto& filter : substitution_order) {
    if (filter == name || filter == ID || wildcards_match(path, filter)) {
      return &substitution_rules.at(filter);
    }
  }
  return nullptr;
}

std::unique_ptr<TreeNode> BehaviorTreeFactory::PImpl::buildSubstitute(
    const std::string& name, const std::string& ID, const NodeConfig& config) const {
  const SubstitutionRule* rule = findRule(name, ID, config.path);
  if (rule == nullptr) {
    return nullptr;
  }
  if (const auto* substitute_id = std::get_if<std::string>(rule)) {
    auto builder = builders.find(*substitute_id);
    if (builder == builders.end()) {
      throw RuntimeError("Substituted Node ID [", *substitute_id, "] not found");
    }
    // Called through a copy: the node's constructor may unregister or
    // replace this very builder, which destroys the factory's entry.
    const NodeBuilder make = builder->second;
    return make(name, config);
  }
  std::shared_ptr<TestNodeConfig> test_config;
  if (const auto* by_value = std::get_if<TestNodeConfig>(rule)) {
    test_config = std::make_shared<TestNodeConfig>(*by_value);
  } else {
    test_config = std::get<std::shared_ptr<TestNodeConfig>>(*rule);
  }
  return std::make_unique<TestNode>(name, config, test_config);
}

}  // namespace BT
