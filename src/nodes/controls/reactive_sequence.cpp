// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/reactive_sequence.h"

#include <atomic>

#include "nodes/controls/reactive_loop.h"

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
  // Every tick starts again from the first child.
  return detail::tickReactively<NodeStatus::SUCCESS>(
      *this, running_child_, g_throw_if_multiple_running, "ReactiveSequence");
}

}  // namespace BT
