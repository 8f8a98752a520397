// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/control_node.h"

namespace BT {

ControlNode::ControlNode(const std::string& name, const NodeConfig& config)
    : TreeNode(name, config) {
  // The family is known here for free; found later it costs a dynamic_cast.
  flags_.fetch_or(kKindKnown | kIsControl, std::memory_order_relaxed);
}

void ControlNode::addChild(TreeNode* child) {
  if (child == nullptr) {
    throw LogicError("Control node [", name(), "]: addChild(nullptr)");
  }
  children_nodes_.push_back(child);
}

void ControlNode::halt() {
  resetChildren();
  resetStatus();
}

}  // namespace BT
