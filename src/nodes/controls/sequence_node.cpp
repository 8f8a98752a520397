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
  const size_t children_count = children_nodes_.size();
  detail::startRun(*this, skipped_count_);

  // The index is a local: a member cannot stay in a register across the
  // children's virtual calls. The skipped count is the member itself: it
  // changes only on a SKIPPED child, and as a local it took a register
  // (spilled to the stack) for the whole loop.
  size_t index = current_child_idx_;
  NodeStatus stop;
  try {
    stop = asynch_ ? detail::tickChildrenWhile<NodeStatus::SUCCESS, true>(
                         *this, children_nodes_.data(), children_count, index, skipped_count_)
                   : detail::tickChildrenWhile<NodeStatus::SUCCESS, false>(
                         *this, children_nodes_.data(), children_count, index, skipped_count_);
  } catch (...) {
    // As 4.x's members would be: the next tick resumes at the child that threw.
    current_child_idx_ = index;
    throw;
  }
  if (stop == NodeStatus::RUNNING) {
    current_child_idx_ = index;
    return NodeStatus::RUNNING;
  }
  if (stop == NodeStatus::FAILURE) {
    detail::resetAllChildren(*this);
    current_child_idx_ = 0;
    return NodeStatus::FAILURE;
  }
  const bool all_skipped = (skipped_count_ == children_count);
  detail::resetAllChildren(*this);
  current_child_idx_ = 0;
  skipped_count_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace BT
