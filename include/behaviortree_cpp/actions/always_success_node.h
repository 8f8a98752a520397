// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// Returns SUCCESS.
class AlwaysSuccessNode : public SyncActionNode {
 public:
  explicit AlwaysSuccessNode(const std::string& name) : SyncActionNode(name, {}) {}
  /// The factory's constructor: the node keeps (or, built from XML, takes
  /// over) `config` instead of copying it in after construction.
  AlwaysSuccessNode(const std::string& name, const NodeConfig& config) : SyncActionNode(name, config) {}
  static PortsList providedPorts() { return {}; }

 private:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

}  // namespace BT
