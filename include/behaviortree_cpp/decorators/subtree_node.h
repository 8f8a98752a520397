// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// The node a <SubTree> element becomes; its child is the root of the
/// instantiated tree, which has its own blackboard.
class SubTreeNode : public DecoratorNode {
 public:
  SubTreeNode(const std::string& name, const NodeConfig& config);
  ~SubTreeNode() override = default;

  static PortsList providedPorts();

  void setSubtreeID(const std::string& ID) { subtree_id_ = ID; }
  /// ID of the referenced <BehaviorTree>.
  const std::string& subtreeID() const { return subtree_id_; }

  NodeType type() const override final { return NodeType::SUBTREE; }

 private:
  NodeStatus tick() override;

  std::string subtree_id_;
};

}  // namespace BT
