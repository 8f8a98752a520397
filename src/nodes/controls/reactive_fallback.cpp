// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/reactive_fallback.h"

#include <atomic>

#include "nodes/controls/reactive_loop.h"

namespace BT {

namespace {
std::atomic<bool> g_throw_if_multiple_running{false};
}  // namespace

void ReactiveFallback::EnableException(bool enable) { g_throw_if_multiple_running = enable; }

void ReactiveFallback::halt() {
  running_child_ = -1;
  ControlNode::halt();
}

NodeStatus ReactiveFallback::tick() {
  if (status() == NodeStatus::IDLE) {
    running_child_ = -1;
  }
  setStatus(NodeStatus::RUNNING);
  // Every tick starts again from the first child.
  return detail::tickReactively<NodeStatus::FAILURE>(
      *this, running_child_, g_throw_if_multiple_running, "ReactiveFallback");
}

}  // namespace BT
