// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// Returns FAILURE.
class AlwaysFailureNode : public SyncActionNode {
 public:
  explicit AlwaysFailureNode(const std::string& name) : SyncActionNode(name, {}) {}

 private:
  NodeStatus tick() override { return NodeStatus::FAILURE; }
};

}  // namespace BT
