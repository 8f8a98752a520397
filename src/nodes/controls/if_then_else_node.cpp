// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/if_then_else_node.h"

#include <stdexcept>

#include "node/inline_tick.h"
#include "nodes/child_status.h"

namespace BT {

IfThenElseNode::IfThenElseNode(const std::string& name) : ControlNode(name, {}) {
  setRegistrationID("IfThenElse");
}

IfThenElseNode::IfThenElseNode(const std::string& name, const NodeConfig& config,
                   detail::FactoryBuilt)
    : ControlNode(name, config) {
  setRegistrationID("IfThenElse");
}

void IfThenElseNode::halt() {
  child_idx_ = 0;
  ControlNode::halt();
}

NodeStatus IfThenElseNode::tick() {
  const size_t children_count = children_nodes_.size();
  if (children_count != 2 && children_count != 3) {
    throw std::logic_error("IfThenElseNode must have either 2 or 3 children");
  }
  setStatus(NodeStatus::RUNNING);

  if (child_idx_ == 0) {
    const NodeStatus condition_status = detail::InlineTick::run(*children_nodes_[0]);
    if (condition_status == NodeStatus::RUNNING) {
      return condition_status;
    }
    if (condition_status == NodeStatus::IDLE) {
      detail::throwChildReturnedIdle(*this);  // not "was skipped", below
    }
    if (condition_status == NodeStatus::SUCCESS) {
      child_idx_ = 1;
    } else if (condition_status == NodeStatus::FAILURE) {
      if (children_count == 3) {
        child_idx_ = 2;
      } else {
        // 4.x returned without resetting the condition, so its
        // pre-conditions were not evaluated on the next activation.
        resetChildren();
        return condition_status;
      }
    }
  }
  if (child_idx_ > 0) {
    const NodeStatus status = detail::InlineTick::run(*children_nodes_[child_idx_]);
    if (status == NodeStatus::RUNNING) {
      return NodeStatus::RUNNING;
    }
    resetChildren();
    child_idx_ = 0;
    return status;
  }
  throw std::logic_error(StrCat("Something unexpected happened in IfThenElseNode '",
                                fullPath(), "': its condition (first child) was skipped"));
}

}  // namespace BT
