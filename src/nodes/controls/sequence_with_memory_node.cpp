// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/sequence_with_memory_node.h"

#include "nodes/child_status.h"
#include "node/inline_tick.h"

namespace BT {

SequenceWithMemory::SequenceWithMemory(const std::string& name) : ControlNode(name, {}) {
  setRegistrationID("SequenceWithMemory");
}

SequenceWithMemory::SequenceWithMemory(const std::string& name, const NodeConfig& config,
                   detail::FactoryBuilt)
    : ControlNode(name, config) {
  setRegistrationID("SequenceWithMemory");
}

void SequenceWithMemory::halt() {
  // The index is the memory: a halt keeps it.
  ControlNode::halt();
}

NodeStatus SequenceWithMemory::tick() {
  const size_t children_count = children_nodes_.size();
  if (!isStatusActive(status())) {
    skipped_count_ = 0;
  }
  setStatus(NodeStatus::RUNNING);

  while (current_child_idx_ < children_count) {
    TreeNode* current_child_node = children_nodes_[current_child_idx_];
    const NodeStatus prev_status = current_child_node->status();
    const NodeStatus child_status = detail::InlineTick::run(*current_child_node);
    switch (child_status) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        // Reset only the failed child and those after it; keep the index.
        for (size_t i = current_child_idx_; i < children_count; i++) {
          haltChild(i);
        }
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
        current_child_idx_++;
        if (requiresWakeUp() && prev_status == NodeStatus::IDLE &&
            current_child_idx_ < children_count) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::SKIPPED:
        current_child_idx_++;
        skipped_count_++;
        break;
      case NodeStatus::IDLE:
        detail::throwChildReturnedIdle(*this);
    }
  }
  const bool all_skipped = (skipped_count_ == children_count);
  resetChildren();
  current_child_idx_ = 0;
  skipped_count_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace BT
