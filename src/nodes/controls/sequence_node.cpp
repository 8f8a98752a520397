// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/sequence_node.h"

#include "nodes/controls/sequence_loop.h"

namespace BT {

SequenceNode::SequenceNode(const std::string& name, bool make_async)
    : ControlNode(name, {}), asynch_(make_async) {
  setRegistrationID(make_async ? "AsyncSequence" : "Sequence");
}

SequenceNode::SequenceNode(const std::string& name, const NodeConfig& config,
                           detail::FactoryBuilt, bool make_async)
    : ControlNode(name, config), asynch_(make_async) {
  setRegistrationID(make_async ? "AsyncSequence" : "Sequence");
}

void SequenceNode::halt() {
  current_child_idx_ = 0;
  skipped_count_ = 0;
  ControlNode::halt();
}

NodeStatus SequenceNode::tick() {
  return detail::tickSequenceOrFallback<NodeStatus::SUCCESS>(*this, current_child_idx_,
                                                             skipped_count_, asynch_);
}

}  // namespace BT
