// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// ForceFailure: SUCCESS or FAILURE of the child -> FAILURE; RUNNING and
/// SKIPPED pass through.
class ForceFailureNode : public DecoratorNode {
 public:
  explicit ForceFailureNode(const std::string& name);
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  ForceFailureNode(const std::string& name, const NodeConfig& config, detail::FactoryBuilt);
  ~ForceFailureNode() override = default;

 private:
  NodeStatus tick() override;
};

}  // namespace BT
