// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// Returns SUCCESS.
class AlwaysSuccessNode : public SyncActionNode {
 public:
  explicit AlwaysSuccessNode(const std::string& name) : SyncActionNode(name, {}) {}
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  AlwaysSuccessNode(const std::string& name, const NodeConfig& config, detail::FactoryBuilt)
      : SyncActionNode(name, config) {}

 private:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

}  // namespace BT
