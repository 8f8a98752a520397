// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>
#include <utility>
#include <vector>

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

  /// Canopy: the ports the element did not remap that took their default
  /// from the subtree's model in <TreeNodesModel> (port name, default text),
  /// set by the parser. WriteTreeToXML writes them on the element, so that
  /// its output loads back as the same tree without the model.
  const std::vector<std::pair<std::string, std::string>>& modelDefaults() const {
    return model_defaults_;
  }
  void addModelDefault(std::string port, std::string text) {
    model_defaults_.emplace_back(std::move(port), std::move(text));
  }

 private:
  NodeStatus tick() override;

  std::string subtree_id_;
  std::vector<std::pair<std::string, std::string>> model_defaults_;
};

}  // namespace BT
