// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The tick of ReactiveSequence and ReactiveFallback (mirror images of each
// other, like Sequence and Fallback, whose child loop they use).
#pragma once

#include "nodes/controls/sequence_loop.h"

namespace BT::detail {

/// The LogicError for a second child returning RUNNING. Out of line: the
/// message's temporaries made tickReactively() keep a frame pointer and
/// spill its loop index to memory.
[[noreturn]] __attribute__((noinline, cold)) inline void throwMultipleRunning(
    const char* node_name) {
  throw LogicError("[", node_name, "]: only a single child can return RUNNING.\n",
                   "This throw can be disabled with ", node_name,
                   "::EnableException(false)");
}

/// Ticks every child from the first while they return `kNext`. On RUNNING,
/// halts the other children (a later one that was running, and the
/// completed ones, so that they are evaluated again) and records the running
/// child in `running_child`; with `throw_if_multiple`, a different child
/// than the one recorded is a LogicError naming `node_name`. Otherwise
/// resets every child and returns the stopping status, SKIPPED when every
/// child was skipped, or `kNext`.
template <NodeStatus kNext>
NodeStatus tickReactively(
    ControlNode& node, int& running_child, bool throw_if_multiple, const char* node_name) {
  // A SKIPPED child is left IDLE by its own tick, so it needs no reset here.
  const size_t count = node.childrenCount();
  size_t index = 0;
  size_t skipped = 0;
  const NodeStatus stop = tickChildrenWhile<kNext, false>(
      node, node.children().data(), count, index, skipped);
  if (stop == NodeStatus::RUNNING) {
    // haltChild(i) for every other child, in order (the inline reset loop
    // does what it does, and records an observed child's change inline).
    TreeNode* const* children = node.children().data();
    InlineTick::resetChildren(children, children + index);
    InlineTick::resetChildren(children + index + 1, children + count);
    const int running = static_cast<int>(index);
    if (running_child == -1) {
      running_child = running;
    } else if (throw_if_multiple && running_child != running) {
      throwMultipleRunning(node_name);
    }
    return NodeStatus::RUNNING;
  }
  resetAllChildren(node);
  if (stop != NodeStatus::IDLE) {
    return stop;  // the other completion
  }
  return skipped == count ? NodeStatus::SKIPPED : kNext;
}

}  // namespace BT::detail
