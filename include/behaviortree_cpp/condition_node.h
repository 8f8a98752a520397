// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <functional>

#include "behaviortree_cpp/leaf_node.h"

namespace BT {

/// A check without side effects; should return SUCCESS or FAILURE.
class ConditionNode : public LeafNode {
 public:
  ConditionNode(const std::string& name, const NodeConfig& config);
  ~ConditionNode() override = default;

  /// Conditions have nothing to stop: resets the status.
  void halt() override final { resetStatus(); }

  NodeType type() const override final { return NodeType::CONDITION; }
};

/// A condition whose tick is a function (registerSimpleCondition).
class SimpleConditionNode : public ConditionNode {
 public:
  using TickFunctor = std::function<NodeStatus(TreeNode&)>;

  SimpleConditionNode(const std::string& name, TickFunctor tick_functor,
                      const NodeConfig& config);
  ~SimpleConditionNode() override = default;

 protected:
  NodeStatus tick() override;

  TickFunctor tick_functor_;
};

}  // namespace BT
