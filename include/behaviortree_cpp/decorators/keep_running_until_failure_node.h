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
  ~KeepRunningUntilFailureNode() override = default;

 private:
  NodeStatus tick() override;
};

}  // namespace BT
