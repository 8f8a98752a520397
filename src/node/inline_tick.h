// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// How a parent ticks a child. `child->executeTick()` is a virtual call that
// then makes a second virtual call, to tick(). For the nodes whose
// executeTick() is one of ours (checked once, at creation: see classify()),
// the parent runs that algorithm itself, so a plain leaf costs one indirect
// call. Anything unusual (observers, scripts, hooks, a result other than
// SUCCESS/FAILURE) takes the ordinary out-of-line path, which behaves
// exactly as executeTick() would; an observed plain node is ticked by one
// out-of-line function that also records (or notifies) its change.
#pragma once

#include <optional>

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

struct InlineTick {
  // Any of these set: the node is not a plain one (see runOn).
  static constexpr uint8_t kPathFlags = TreeNode::kObserved | TreeNode::kHasScripts |
                                        TreeNode::kHasCallbacks | TreeNode::kVirtualTick;

  /// TreeNode::tickWithScripts(), inline in node/node_scripts.cpp.
  static inline NodeStatus scriptedTick(TreeNode& node);

  /// Equivalent to `child.executeTick()`.
  static inline __attribute__((always_inline)) NodeStatus run(TreeNode& child) {
    return runOn<false, NodeStatus::SUCCESS>(child);
  }

  /// run(), with an observed plain node's tick and recorded change inline
  /// too (for the control nodes' child loops; the record is defined in
  /// node/notify_transition.h, which they include). `kLikely` is the result
  /// the loop continues on: a plain child returning it costs one test and
  /// one store here, and the caller's own test for it folds away.
  template <NodeStatus kLikely>
  static inline __attribute__((always_inline)) NodeStatus runRecordingInline(
      TreeNode& child) {
    return runOn<true, kLikely>(child);
  }

  /// `node.resetStatus()` after an error of the node's own (its halt, its
  /// work), which is the error that goes on: an observer's std::exception on
  /// this reset is dropped, as the later errors of one change are
  /// (callEachObserver). It replaced the node's error before.
  static void resetAfterError(TreeNode& node) {
    try {
      node.resetStatus();
    } catch (const std::exception&) {
    }
  }

  /// `node.resetStatus()` after a completed tick, for the tree's root: an
  /// unobserved node (the flag is read after its tick, which may have
  /// attached an observer) needs no test of its status before the store.
  static inline __attribute__((always_inline)) void resetCompleted(TreeNode& node) {
    if (__builtin_expect(node.flags_.load(std::memory_order_relaxed) & TreeNode::kObserved,
                         0)) {
      node.resetStatus();
      return;
    }
    node.status_.store(NodeStatus::IDLE, std::memory_order_release);
  }

  /// Clears kVirtualTick when the dynamic type of `node` uses TreeNode's or
  /// SyncActionNode's executeTick(), or DecoratorNode's and resets its
  /// completed child itself.
  static void classify(TreeNode& node);

  /// Rare path (a SKIPPED result): does `node` still run a child? The
  /// node's family is learnt once and kept in its flags.
  static bool hasRunningChild(const TreeNode& node);

  /// ControlNode, DecoratorNode or neither, from the node's flags (set by
  /// those two constructors; found once with dynamic_cast otherwise).
  enum class Family : uint8_t { OTHER, CONTROL, DECORATOR };
  static Family familyOf(const TreeNode& node);

  /// A ThreadedAction whose worker has stored a result that no tick has
  /// published yet; any thread (Timeout's timer asks, as 4.x's read the
  /// status the worker had stored). Defined in node/threaded_action.cpp.
  static bool finishedOffThread(const TreeNode& node);
  /// For haltFromParent() of a ThreadedAction: publishes the result its worker
  /// has stored, as a tick would, and returns true; false, with nothing
  /// done, when there is none (or it is an error: the node is halted then).
  static bool publishFinishedWork(TreeNode& node);

  /// Wraps the exception in flight into a NodeExecutionError naming `node`.
  [[noreturn]] static void rethrowTickError(const TreeNode& node);

  /// `node.notifyStatusChange(prev, status)`, with the common case (the
  /// change is recorded for its tree's batch) inline. With `sweep_stamp`,
  /// the change is one of a reset sweep's (TransitionBatch::recordInSweep).
  /// Defined in node/notify_transition.h.
  static void notifyTransition(TreeNode& node, NodeStatus prev, NodeStatus status,
                               uint64_t* sweep_stamp = nullptr);

  /// ControlNode::resetChildren() for the built-in control nodes, with an
  /// observed child's change recorded inline (notifyTransition) instead of
  /// through the out-of-line notifyStatusChange(). Defined in
  /// node/notify_transition.h.
  static void resetChildren(TreeNode* const* first, TreeNode* const* last);
  /// resetChildren() from `first`, a RUNNING child, on: each child is reset
  /// (the RUNNING ones halted) even when a halt throws; the first exception
  /// is rethrown at the end. Defined in node/execute_tick.cpp.
  static void resetChildrenFromHalt(TreeNode* const* first, TreeNode* const* last);

  /// Tells the observers of `node` a change made since it became observed
  /// that no notification has told them yet, and forgets the status kept
  /// for that (TreeNode::status_at_attach_). Defined in
  /// node/status_observers.cpp.
  static void tellChangeSinceAttach(TreeNode& node);
  /// TreeNode::status_at_attach_, taken (left empty), if one was kept.
  static std::optional<NodeStatus> takeStatusAtAttach(TreeNode& node);

  /// `node.setStatus(RUNNING)` when the caller has just read the status
  /// (`prev`): no second load, and an observed change recorded inline.
  /// Defined in node/notify_transition.h.
  static void markRunning(TreeNode& node, NodeStatus prev);

 private:
  // The plain node is tested first, so the common path stays as short with
  // the observed case inline (kObservedInline) as without it.
  template <bool kObservedInline, NodeStatus kLikely>
  static inline __attribute__((always_inline)) NodeStatus runOn(TreeNode& child) {
    const uint8_t path = child.flags_.load(std::memory_order_relaxed) & kPathFlags;
    if (__builtin_expect(path == 0, 1)) {
      const NodeStatus result = tickCaught(child);
      if (__builtin_expect(result == kLikely, 1)) {
        child.status_.store(kLikely, std::memory_order_release);
        return kLikely;
      }
      // The other completion is stored too; the rest (RUNNING, SKIPPED,
      // IDLE) goes out of line.
      if (static_cast<unsigned>(result) - 2u >= 2u) {
        return unusualResult(child, result);
      }
      child.status_.store(result, std::memory_order_release);
      return result;
    }
    if (path == TreeNode::kObserved) {
      // An observed plain node (a logger is attached): the same algorithm,
      // with the change notified; out of line unless kObservedInline.
      if constexpr (kObservedInline) {
        const NodeStatus result = tickCaught(child);
        if (static_cast<unsigned>(result) - 2u >= 2u) {
          return unusualResult(child, result);
        }
        return storeObserved(child, result);
      } else {
        return runObserved(child);
      }
    }
    // A plain node with pre/post conditions (`_skipIf`, `_onSuccess`...) and
    // nothing else unusual: one direct call instead of the virtual
    // executeTick() and the two calls it makes.
    if (path == TreeNode::kHasScripts) {
      return runWithScripts(child);
    }
    return child.executeTick();
  }

  /// `child.tick()`, its exception wrapped into a NodeExecutionError.
  static inline __attribute__((always_inline)) NodeStatus tickCaught(TreeNode& child) {
    try {
      return child.tick();
    } catch (...) {
      rethrowTickError(child);
    }
  }

  static NodeStatus unusualResult(TreeNode& child, NodeStatus result);
  /// run() for a plain node with scripts and nothing else (no observer, no
  /// hooks): the executeTick() algorithm with tickWithScripts() inline.
  /// Defined in node/node_scripts.cpp.
  static NodeStatus runWithScripts(TreeNode& child);

  /// run() for a node that is observed and has no hooks.
  static NodeStatus runObserved(TreeNode& child);
  /// Stores `result` and notifies the observers if it is a change. Defined
  /// in node/notify_transition.h.
  static NodeStatus storeObserved(TreeNode& child, NodeStatus result);

};

}  // namespace BT::detail
