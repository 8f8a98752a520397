// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/tree_node.h"

namespace BT {

/// Common base of actions and conditions (nodes without children).
class LeafNode : public TreeNode {
 public:
  LeafNode(const std::string& name, const NodeConfig& config) : TreeNode(name, config) {}
  ~LeafNode() override = default;
};

}  // namespace BT
