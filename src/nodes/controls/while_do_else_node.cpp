// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/while_do_else_node.h"

#include <stdexcept>

#include "node/inline_tick.h"
#include "nodes/child_status.h"

namespace BT {

WhileDoElseNode::WhileDoElseNode(const std::string& name) : ControlNode(name, {}) {
  setRegistrationID("WhileDoElse");
}

WhileDoElseNode::WhileDoElseNode(const std::string& name, const NodeConfig& config,
                   detail::FactoryBuilt)
    : ControlNode(name, config) {
  setRegistrationID("WhileDoElse");
}

void WhileDoElseNode::halt() { ControlNode::halt(); }

NodeStatus WhileDoElseNode::tick() {
  const size_t children_count = children_nodes_.size();
  if (children_count != 2 && children_count != 3) {
    throw std::logic_error("WhileDoElseNode must have either 2 or 3 children");
  }
  setStatus(NodeStatus::RUNNING);

  const NodeStatus condition_status = detail::InlineTick::run(*children_nodes_[0]);
  if (condition_status == NodeStatus::RUNNING) {
    return condition_status;
  }
  if (condition_status == NodeStatus::IDLE) {
    detail::throwChildReturnedIdle(*this);  // as every other parent (it was taken for SKIPPED)
  }
  NodeStatus status = NodeStatus::SKIPPED;  // a skipped condition skips the node (4.x threw)
  if (condition_status == NodeStatus::SUCCESS) {
    if (children_count == 3) {
      haltChild(2);
    }
    status = detail::InlineTick::run(*children_nodes_[1]);
  } else if (condition_status == NodeStatus::FAILURE) {
    if (children_count == 3) {
      haltChild(1);
      status = detail::InlineTick::run(*children_nodes_[2]);
    } else {
      status = NodeStatus::FAILURE;
    }
  }
  if (status == NodeStatus::RUNNING) {
    return NodeStatus::RUNNING;
  }
  resetChildren();
  return status;
}

}  // namespace BT
