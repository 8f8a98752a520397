// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <functional>

#include "behaviortree_cpp/tree_node.h"

namespace BT {

/// Base of nodes with exactly one child.
class DecoratorNode : public TreeNode {
 public:
  DecoratorNode(const std::string& name, const NodeConfig& config);
  ~DecoratorNode() override = default;

  /// Sets the child; throws BehaviorTreeException when one is already set.
  void setChild(TreeNode* child);

  const TreeNode* child() const { return child_node_; }
  TreeNode* child() { return child_node_; }

  /// Resets the child (halting it if RUNNING), then this node.
  void halt() override;

  /// Same as resetChild().
  void haltChild() { resetChild(); }

  NodeType type() const override { return NodeType::DECORATOR; }

  /// The TreeNode algorithm, then the child is set IDLE if it completed.
  NodeStatus executeTick() override;

  /// Halts the child if RUNNING and sets it IDLE. No-op without a child.
  void resetChild() {
    if (child_node_ == nullptr) {
      return;
    }
    if (child_node_->status() == NodeStatus::RUNNING) {
      child_node_->haltFromParent();
    }
    child_node_->resetStatus();
  }

 protected:
  /// resetChild() for a child that has just returned SUCCESS or FAILURE:
  /// there is nothing to halt.
  void resetCompletedChild() { child_node_->resetStatus(); }
  /// The same, for `child` (the child_node_ the caller read before ticking
  /// it: the member would be loaded again after the child's virtual call).
  static void resetCompletedChild(TreeNode& child) { child.resetStatus(); }

  /// The child, for a tick: a decorator built by hand without one (or whose
  /// tree was destroyed while it was kept) throws a LogicError naming it
  /// instead of dereferencing null.
  TreeNode& tickedChild() {
    if (__builtin_expect(child_node_ == nullptr, 0)) {
      throwNoChild();
    }
    return *child_node_;
  }

  TreeNode* child_node_ = nullptr;

 private:
  friend class Tree;  // detaches the children a kept node would outlive (Tree::release)
  [[noreturn]] void throwNoChild() const;
};

/// A decorator whose tick is a function of the child's result
/// (registerSimpleDecorator).
class SimpleDecoratorNode : public DecoratorNode {
 public:
  using TickFunctor = std::function<NodeStatus(NodeStatus, TreeNode&)>;

  SimpleDecoratorNode(const std::string& name, TickFunctor tick_functor,
                      const NodeConfig& config);
  ~SimpleDecoratorNode() override = default;

 protected:
  NodeStatus tick() override;

  TickFunctor tick_functor_;
};

}  // namespace BT
