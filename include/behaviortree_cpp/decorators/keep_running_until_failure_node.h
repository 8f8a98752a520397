// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// KeepRunningUntilFailure: SUCCESS of the child -> RUNNING (child reset);
/// FAILURE -> FAILURE; RUNNING -> RUNNING; SKIPPED -> RUNNING (as 4.x).
class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  explicit KeepRunningUntilFailureNode(const std::string& name);
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  KeepRunningUntilFailureNode(const std::string& name, const NodeConfig& config,
                              detail::FactoryBuilt);
  ~KeepRunningUntilFailureNode() override = default;

 private:
  NodeStatus tick() override;
};

}  // namespace BT
