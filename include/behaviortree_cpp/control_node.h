// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <exception>
#include <vector>

#include "behaviortree_cpp/tree_node.h"

namespace BT {

/// Base of nodes with one or more children, ticked in XML order.
class ControlNode : public TreeNode {
 public:
  ControlNode(const std::string& name, const NodeConfig& config);
  ~ControlNode() override = default;

  /// Appends a child (not owned: the Tree owns every node).
  void addChild(TreeNode* child);

  size_t childrenCount() const { return children_nodes_.size(); }
  const std::vector<TreeNode*>& children() const { return children_nodes_; }
  /// Child `index`; throws std::out_of_range when out of bounds.
  const TreeNode* child(size_t index) const { return children_nodes_.at(index); }

  /// Resets every child (halting the RUNNING ones), then this node.
  void halt() override;

  /// Resets child i: halts it if RUNNING, then sets it IDLE.
  void haltChild(size_t i) { resetChildNode(children_nodes_[i]); }

  /// Resets every child.
  void haltChildren() { resetChildren(); }

  [[deprecated("use resetChildren() or haltChild(i)")]] void haltChildren(size_t first) {
    for (size_t i = first; i < children_nodes_.size(); i++) {
      resetChildNode(children_nodes_[i]);
    }
  }

  /// Resets every child: halts the RUNNING ones, sets all IDLE. A child
  /// whose halt throws does not stop the others from being halted: the
  /// first exception is rethrown once every child is reset.
  void resetChildren() {
    std::exception_ptr first_error;
    for (TreeNode* child : children_nodes_) {
      try {
        resetChildNode(child);
      } catch (...) {
        if (!first_error) {
          first_error = std::current_exception();
        }
      }
    }
    if (first_error) {
      std::rethrow_exception(first_error);
    }
  }

  NodeType type() const override final { return NodeType::CONTROL; }

 protected:
  /// Halts the child if RUNNING, then sets it IDLE (notifying observers).
  static void resetChildNode(TreeNode* child) {
    const NodeStatus status = child->status_.load(std::memory_order_relaxed);
    if (status == NodeStatus::RUNNING) {
      child->haltFromParent();
      child->resetStatus();
      return;
    }
    // Storing IDLE over IDLE is cheaper than testing for it.
    child->status_.store(NodeStatus::IDLE, std::memory_order_release);
    if ((child->flags_.load(std::memory_order_relaxed) & TreeNode::kObserved) &&
        status != NodeStatus::IDLE) {
      child->notifyStatusChange(status, NodeStatus::IDLE);
    }
  }

  std::vector<TreeNode*> children_nodes_;
 private:
  friend class Tree;  // detaches the children a kept node would outlive (Tree::release)
};

}  // namespace BT
