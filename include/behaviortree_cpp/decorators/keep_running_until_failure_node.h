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
  /// The factory's constructor: the node keeps (or, built from XML, takes
  /// over) `config` instead of copying it in after construction.
  KeepRunningUntilFailureNode(const std::string& name, const NodeConfig& config);
  static PortsList providedPorts() { return {}; }
  ~KeepRunningUntilFailureNode() override = default;

 private:
  NodeStatus tick() override;
};

}  // namespace BT
