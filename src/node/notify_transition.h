// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The notification of one status change, for the two places that make most
// of them with a TreeObserver or a FileLogger2 attached: an observed leaf
// ticked by its parent (execute_tick.cpp) and TreeNode::notifyStatusChange.
// Recording is a few stores; the call into the notification costs as much
// again, so the record is made where the change is.
#pragma once

#include "node/inline_tick.h"
#include "node/tree_context.h"

namespace BT::detail {

inline __attribute__((always_inline)) void InlineTick::notifyTransition(
    TreeNode& node, NodeStatus prev, NodeStatus status, uint64_t* sweep_stamp) {
  // Recorded only when every observer of the node takes batches (see
  // node/transition_batch.h), and only by the tick thread of the node's own
  // tree. A batched node has a context (the mode is decided with one, and
  // decided again when the context changes), so a thread that records
  // nothing (a null recording context) never matches it. `sweep_stamp` is
  // a constant at each call once inlined: the tests on it fold away.
  if (node.notify_mode_.load(std::memory_order_relaxed) == TreeNode::kNotifyBatched) {
    TreeContext* recording = t_recording_context;
    if (recording == node.context_.get()) {
      if (sweep_stamp != nullptr) {
        recording->batch.recordInSweep(node, prev, status, *sweep_stamp);
      } else {
        recording->batch.record(node, prev, status);
      }
      return;
    }
  }
  if (sweep_stamp != nullptr) {
    *sweep_stamp = 0;  // the live notification takes a later stamp of its own
  }
  node.notifyLive(prev, status);
}

inline __attribute__((always_inline)) NodeStatus InlineTick::storeObserved(
    TreeNode& child, NodeStatus result) {
  const NodeStatus current = child.status_.load(std::memory_order_relaxed);
  if (current != result) {
    child.status_.store(result, std::memory_order_release);
    notifyTransition(child, current, result);
  }
  return result;
}

inline __attribute__((always_inline)) void InlineTick::markRunning(TreeNode& node,
                                                                 NodeStatus prev) {
  if (prev != NodeStatus::RUNNING) {
    node.status_.store(NodeStatus::RUNNING, std::memory_order_release);
    if (node.flags_.load(std::memory_order_relaxed) & TreeNode::kObserved) {
      notifyTransition(node, prev, NodeStatus::RUNNING);
    }
  }
}

inline __attribute__((always_inline)) void InlineTick::resetChildren(
    TreeNode* const* first, TreeNode* const* last) {
  uint64_t stamp = 0;  // the sweep's shared TSC stamp (TransitionBatch::recordInSweep)
  for (TreeNode* const* it = first; it != last; ++it) {
    TreeNode& child = **it;
    const NodeStatus status = child.status_.load(std::memory_order_relaxed);
    if (__builtin_expect(status == NodeStatus::RUNNING, 0)) {
      // The rest of the sweep out of line, where a halt that throws does
      // not leave the later children RUNNING.
      resetChildrenFromHalt(it, last);
      return;
    }
    // Storing IDLE over IDLE is cheaper than testing for it.
    child.status_.store(NodeStatus::IDLE, std::memory_order_release);
    // The flag first: an unobserved child then costs one test-and-branch
    // here. The status test is only needed for a notification; the empty
    // asm keeps g++ from testing it above the flag (its choice otherwise,
    // which costs every unobserved child two more instructions).
    if (__builtin_expect(child.flags_.load(std::memory_order_relaxed) & TreeNode::kObserved,
                         0)) {
      NodeStatus previous = status;
      asm volatile("" : "+r"(previous));
      if (previous != NodeStatus::IDLE) {
        notifyTransition(child, previous, NodeStatus::IDLE, &stamp);
      }
    }
  }
}

}  // namespace BT::detail
