// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/reactive_sequence.h"

#include <atomic>

#include "nodes/controls/sequence_loop.h"

namespace BT {

namespace {
std::atomic<bool> g_throw_if_multiple_running{false};
}  // namespace

void ReactiveSequence::EnableException(bool enable) { g_throw_if_multiple_running = enable; }

void ReactiveSequence::halt() {
  running_child_ = -1;
  ControlNode::halt();
}

NodeStatus ReactiveSequence::tick() {
  if (status() == NodeStatus::IDLE) {
    running_child_ = -1;
  }
  setStatus(NodeStatus::RUNNING);
  // Every tick starts again from the first child. The loop is Sequence's:
  // a SKIPPED child is left IDLE by its own tick, so it needs no reset here.
  const size_t count = children_nodes_.size();
  size_t index = 0;
  size_t skipped = 0;
  const NodeStatus stop = detail::tickChildrenWhile<NodeStatus::SUCCESS, false>(
      *this, children_nodes_.data(), count, index, skipped);
  if (stop == NodeStatus::RUNNING) {
    // Halt a later child that was running (an earlier one runs again) and
    // reset the completed ones so that they are evaluated again.
    for (size_t i = 0; i < index; i++) {
      haltChild(i);
    }
    for (size_t i = index + 1; i < count; i++) {
      haltChild(i);
    }
    const int running = static_cast<int>(index);
    if (running_child_ == -1) {
      running_child_ = running;
    } else if (g_throw_if_multiple_running && running_child_ != running) {
      throw LogicError(
          "[ReactiveSequence]: only a single child can return RUNNING.\n"
          "This throw can be disabled with ReactiveSequence::EnableException(false)");
    }
    return NodeStatus::RUNNING;
  }
  resetChildren();
  if (stop == NodeStatus::FAILURE) {
    return NodeStatus::FAILURE;
  }
  return skipped == count ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace BT
