// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// ForceSuccess: SUCCESS or FAILURE of the child -> SUCCESS; RUNNING and
/// SKIPPED pass through.
class ForceSuccessNode : public DecoratorNode {
 public:
  explicit ForceSuccessNode(const std::string& name);
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  ForceSuccessNode(const std::string& name, const NodeConfig& config, detail::FactoryBuilt);
  ~ForceSuccessNode() override = default;

 private:
  NodeStatus tick() override;
};

}  // namespace BT
