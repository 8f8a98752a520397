// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/try_catch_node.h"
#include "node/inline_tick.h"

namespace BT {

TryCatchNode::TryCatchNode(const std::string& name, const NodeConfig& config)
    : ControlNode(name, config) {}

PortsList TryCatchNode::providedPorts() {
  return {InputPort<bool>("catch_on_halt", false,
                          "If true, the catch child is executed when the node is halted "
                          "while the try block is running")};
}

void TryCatchNode::halt() {
  bool catch_on_halt = false;
  static_cast<void>(getInput("catch_on_halt", catch_on_halt));
  const size_t children_count = children_nodes_.size();
  if (catch_on_halt && !in_catch_ && isStatusActive(status()) && children_count >= 2) {
    for (size_t i = 0; i + 1 < children_count; i++) {
      haltChild(i);
    }
    TreeNode* catch_child = children_nodes_.back();
    if (detail::InlineTick::run(*catch_child) == NodeStatus::RUNNING) {
      haltChild(children_count - 1);  // best effort: cleanup must not keep running
    }
  }
  current_child_idx_ = 0;
  skipped_count_ = 0;
  in_catch_ = false;
  ControlNode::halt();
}

NodeStatus TryCatchNode::tick() {
  const size_t children_count = children_nodes_.size();
  if (children_count < 2) {
    throw LogicError("[", name(), "]: TryCatch requires at least 2 children");
  }
  if (!isStatusActive(status())) {
    skipped_count_ = 0;
    in_catch_ = false;
  }
  setStatus(NodeStatus::RUNNING);

  const size_t try_count = children_count - 1;
  while (true) {
    if (in_catch_) {
      const NodeStatus catch_status = detail::InlineTick::run(*children_nodes_.back());
      if (catch_status == NodeStatus::RUNNING) {
        return NodeStatus::RUNNING;
      }
      resetChildren();
      current_child_idx_ = 0;
      in_catch_ = false;
      return NodeStatus::FAILURE;
    }
    bool entered_catch = false;
    while (current_child_idx_ < try_count) {
      const NodeStatus child_status = detail::InlineTick::run(*children_nodes_[current_child_idx_]);
      if (child_status == NodeStatus::RUNNING) {
        return NodeStatus::RUNNING;
      }
      if (child_status == NodeStatus::FAILURE) {
        resetChildren();
        current_child_idx_ = 0;
        in_catch_ = true;
        entered_catch = true;
        break;
      }
      if (child_status == NodeStatus::SKIPPED) {
        skipped_count_++;
      } else if (child_status == NodeStatus::IDLE) {
        throw LogicError("[", name(), "]: A child should not return IDLE");
      }
      current_child_idx_++;
    }
    if (!entered_catch) {
      break;
    }
  }
  const bool all_skipped = (skipped_count_ == try_count);
  resetChildren();
  current_child_idx_ = 0;
  skipped_count_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace BT
