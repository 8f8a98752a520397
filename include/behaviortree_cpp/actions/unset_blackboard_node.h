// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// Removes the entry `key` from the node's own blackboard: SUCCESS.
class UnsetBlackboardNode : public SyncActionNode {
 public:
  UnsetBlackboardNode(const std::string& name, const NodeConfig& config);

  static PortsList providedPorts();

 private:
  NodeStatus tick() override;
  std::string key_;  // kept across ticks: a long key reuses its capacity
};

}  // namespace BT
