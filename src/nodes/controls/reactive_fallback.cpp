// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/reactive_fallback.h"

#include <atomic>

#include "nodes/child_status.h"
#include "node/inline_tick.h"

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
  int skipped = 0;
  const int count = static_cast<int>(children_nodes_.size());
  TreeNode* const* children = children_nodes_.data();
  for (int index = 0; index < count; index++) {
    const NodeStatus child_status = detail::InlineTick::run(*children[index]);
    if (child_status == NodeStatus::FAILURE) {
      continue;  // the common case first, before the switch
    }
    switch (child_status) {
      case NodeStatus::RUNNING:
        for (int i = 0; i < count; i++) {
          if (i != index) {
            haltChild(size_t(i));
          }
        }
        if (running_child_ == -1) {
          running_child_ = index;
        } else if (g_throw_if_multiple_running && running_child_ != index) {
          throw LogicError(
              "[ReactiveFallback]: only a single child can return RUNNING.\n"
              "This throw can be disabled with ReactiveFallback::EnableException(false)");
        }
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        break;
      case NodeStatus::SUCCESS:
        resetChildren();
        return NodeStatus::SUCCESS;
      case NodeStatus::SKIPPED:
        skipped++;
        haltChild(size_t(index));
        break;
      case NodeStatus::IDLE:
        detail::throwChildReturnedIdle(*this);
    }
  }
  resetChildren();
  return skipped == count ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

}  // namespace BT
