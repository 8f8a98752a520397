// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// Returns SUCCESS.
class AlwaysSuccessNode : public SyncActionNode {
 public:
  explicit AlwaysSuccessNode(const std::string& name) : SyncActionNode(name, {}) {}

 private:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

}  // namespace BT
