// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The child loop shared by Sequence and Fallback (mirror images of each
// other). Instantiated twice per node type, with and without the "yield
// after a synchronously completed child" rule of the Async variants, so the
// plain loop carries no test for it.
#pragma once

#include "behaviortree_cpp/control_node.h"
#include "node/notify_transition.h"
#include "nodes/child_status.h"

namespace BT::detail {

/// The start of a Sequence or Fallback tick: a new run (the node was IDLE
/// or SKIPPED) forgets the skipped children, and the node is RUNNING.
inline __attribute__((always_inline)) void startRun(TreeNode& node,
                                                    size_t& skipped_count) {
  const NodeStatus prev = node.status();
  if (!isStatusActive(prev)) {
    skipped_count = 0;
  }
  InlineTick::markRunning(node, prev);
}

/// Ticks children from `index` while they return `kNext` (or SKIPPED).
/// Returns the status that stopped the loop (RUNNING, or the other
/// completion), RUNNING after a yield, or IDLE when every child was ticked.
/// `index` and `skipped` are updated, also when a child throws: `index` is
/// then the child that threw, where 4.x's member index stops, so a tick
/// after the exception resumes there instead of ticking again the children
/// that completed before it. `published`, when given, is the parent's
/// member index: each child's index is stored there before its tick (one
/// store), so that a halt of the parent during that tick, which sets it
/// to 0, is not undone (see tickSequenceOrFallback).
template <NodeStatus kNext, bool kYield>
inline __attribute__((always_inline)) NodeStatus tickChildrenWhile(
    TreeNode& parent, TreeNode* const* children, size_t count, size_t& index,
    size_t& skipped, size_t* published = nullptr) {
  // A counted for loop with `continue` for the common case: g++ then
  // closes the loop with one compare and branch, where a while loop that
  // increments on two paths made it jump back through a shared block.
  size_t i = index;
  // No instruction on the normal path: the handler only runs on a throw.
  try {
    for (; i < count; ++i) {
      TreeNode* child = children[i];
      if (published != nullptr) {
        *published = i;
      }
      NodeStatus prev_status = NodeStatus::IDLE;
      if constexpr (kYield) {
        prev_status = child->status();
      }
      const NodeStatus child_status =
          detail::InlineTick::runRecordingInline<kNext>(*child);
      if (__builtin_expect(child_status == kNext, 1)) {
        if constexpr (kYield) {
          if (prev_status == NodeStatus::IDLE && i + 1 < count &&
              parent.requiresWakeUp()) {
            // Advanced first: if the signal throws, the handler below keeps
            // the completed child behind the index.
            ++i;
            index = i;
            if (published != nullptr) {
              // Also after a halt during the completed child's tick, as for
              // the next child of a plain Sequence (tickSequenceOrFallback).
              *published = i;
            }
            parent.emitWakeUpSignal();
            return NodeStatus::RUNNING;
          }
        }
        continue;
      }
      if (child_status == NodeStatus::SKIPPED) {
        skipped++;
        continue;
      }
      if (child_status == NodeStatus::IDLE) {
        throwChildReturnedIdle(parent);
      }
      index = i;
      return child_status;
    }
  } catch (...) {
    index = i;
    throw;
  }
  index = i;
  return NodeStatus::IDLE;
}

/// `node.resetChildren()`, with an observed child's change recorded inline.
inline __attribute__((always_inline)) void resetAllChildren(const ControlNode& node) {
  const std::vector<TreeNode*>& children = node.children();
  InlineTick::resetChildren(children.data(), children.data() + children.size());
}

/// The tick of a Sequence (`kNext` SUCCESS) or a Fallback (`kNext` FAILURE):
/// the children from `current_child_idx` on while they return `kNext`.
/// `current_child_idx` and `skipped_count` are the node's members.
///
/// The index is a local in the loop (a member cannot stay in a register
/// across the children's virtual calls), published to the member before
/// each child's tick. A halt of this node during a child's tick (haltTree()
/// from the child or from a status callback) sets the member to 0; since
/// nothing writes the local back, the next tick starts from the first
/// child, as with 4.x's member index. A halt during an earlier child is
/// overwritten by the next child's index: the tick goes on to the child
/// that stops it, where the next tick resumes (4.x too, for a halt in the
/// first child; its member counted on from 0 after a later one).
template <NodeStatus kNext>
inline __attribute__((always_inline)) NodeStatus tickSequenceOrFallback(
    ControlNode& node, size_t& current_child_idx, size_t& skipped_count, bool async) {
  constexpr NodeStatus kOther =
      kNext == NodeStatus::SUCCESS ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
  const std::vector<TreeNode*>& children = node.children();
  const size_t children_count = children.size();
  startRun(node, skipped_count);

  // The skipped count is the member itself: it changes only on a SKIPPED
  // child, and as a local it took a register (spilled to the stack) for the
  // whole loop. A child that throws leaves the member index at itself (the
  // next tick resumes there, as 4.x's), or at 0 after a halt.
  size_t index = current_child_idx;
  const NodeStatus stop =
      async ? tickChildrenWhile<kNext, true>(node, children.data(), children_count, index,
                                             skipped_count, &current_child_idx)
            : tickChildrenWhile<kNext, false>(node, children.data(), children_count,
                                              index, skipped_count, &current_child_idx);
  if (stop == NodeStatus::RUNNING) {
    return NodeStatus::RUNNING;  // the member: the running child, or 0 after a halt
  }
  if (stop == kOther) {
    resetAllChildren(node);
    current_child_idx = 0;
    return kOther;
  }
  const bool all_skipped = (skipped_count == children_count);
  resetAllChildren(node);
  current_child_idx = 0;
  skipped_count = 0;
  return all_skipped ? NodeStatus::SKIPPED : kNext;
}

}  // namespace BT::detail
