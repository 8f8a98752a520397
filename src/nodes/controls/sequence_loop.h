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
/// that completed before it.
template <NodeStatus kNext, bool kYield>
inline __attribute__((always_inline)) NodeStatus tickChildrenWhile(
    TreeNode& parent, TreeNode* const* children, size_t count, size_t& index,
    size_t& skipped) {
  // A counted for loop with `continue` for the common case: g++ then
  // closes the loop with one compare and branch, where a while loop that
  // increments on two paths made it jump back through a shared block.
  size_t i = index;
  // No instruction on the normal path: the handler only runs on a throw.
  try {
    for (; i < count; ++i) {
      TreeNode* child = children[i];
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
template <NodeStatus kNext>
inline __attribute__((always_inline)) NodeStatus tickSequenceOrFallback(
    ControlNode& node, size_t& current_child_idx, size_t& skipped_count, bool async) {
  constexpr NodeStatus kOther =
      kNext == NodeStatus::SUCCESS ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
  const std::vector<TreeNode*>& children = node.children();
  const size_t children_count = children.size();
  startRun(node, skipped_count);

  // The index is a local: a member cannot stay in a register across the
  // children's virtual calls. The skipped count is the member itself: it
  // changes only on a SKIPPED child, and as a local it took a register
  // (spilled to the stack) for the whole loop.
  size_t index = current_child_idx;
  NodeStatus stop;
  try {
    stop = async ? tickChildrenWhile<kNext, true>(node, children.data(), children_count,
                                                  index, skipped_count)
                 : tickChildrenWhile<kNext, false>(node, children.data(), children_count,
                                                   index, skipped_count);
  } catch (...) {
    // As 4.x's members would be: the next tick resumes at the child that threw.
    if (node.status() != NodeStatus::IDLE) {
      current_child_idx = index;
    }
    throw;
  }
  if (stop == NodeStatus::RUNNING) {
    // Unless this node was halted during the child's tick (a haltTree()
    // from the child or from a status callback): the halt left it IDLE with
    // the index 0, which 4.x's member index kept, so the next tick starts
    // from the first child.
    if (node.status() != NodeStatus::IDLE) {
      current_child_idx = index;
    }
    return NodeStatus::RUNNING;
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
