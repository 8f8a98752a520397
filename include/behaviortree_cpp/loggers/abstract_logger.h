// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <unordered_set>

#include "behaviortree_cpp/behavior_tree.h"

namespace BT {

enum class TimestampType { absolute, relative };

/// Base of every observer of status changes. Subscribes to every node under
/// `root_node` (through subtrees). Callbacks run synchronously in the thread
/// that changed the status (the tick thread for every built-in node).
/// Create and destroy loggers while the tree is not being ticked by another
/// thread. Non-copyable, non-movable. The settings are thread-safe.
class StatusChangeLogger : public detail::StatusObserver {
 public:
  explicit StatusChangeLogger(TreeNode* root_node);
  virtual ~StatusChangeLogger();

  StatusChangeLogger(const StatusChangeLogger&) = delete;
  StatusChangeLogger& operator=(const StatusChangeLogger&) = delete;

  /// One transition. `timestamp` is absolute (since the clock's epoch) or
  /// relative to the subscription, see setTimestampType().
  virtual void callback(BT::Duration timestamp, const TreeNode& node,
                        NodeStatus prev_status, NodeStatus status) = 0;

  virtual void flush() = 0;

  void setEnabled(bool enabled) { enabled_.store(enabled, std::memory_order_relaxed); }
  bool enabled() const { return enabled_.load(std::memory_order_relaxed); }
  void setTimestampType(TimestampType type) {
    relative_.store(type == TimestampType::relative, std::memory_order_relaxed);
  }
  bool showsTransitionToIdle() const {
    return show_idle_.load(std::memory_order_relaxed);
  }
  void enableTransitionToIdle(bool enable) {
    show_idle_.store(enable, std::memory_order_relaxed);
  }

 protected:
  /// Defers the subscription (call subscribeToTreeChanges later).
  StatusChangeLogger() = default;
  void subscribeToTreeChanges(TreeNode* root_node);
  /// Stops the callbacks: call it first in the destructor of a derived
  /// logger, so that callback() never runs on a half-destroyed object.
  void unsubscribeFromTreeChanges();

  /// The time point of the subscription.
  TimePoint firstTimestamp() const { return first_timestamp_; }
  /// Canopy: true once unsubscribeFromTreeChanges() ran.
  bool closed() const { return closed_.load(std::memory_order_relaxed); }
  /// Canopy: the tree this logger subscribed to (null for nodes outside a tree).
  const std::shared_ptr<detail::TreeContext>& treeContext() const { return context_; }
  bool relativeTimestamps() const { return relative_.load(std::memory_order_relaxed); }

  /// Canopy: `node` is being destroyed while this logger is attached (the
  /// tree went first). Loggers that keep node pointers forget it here.
  virtual void nodeDestroyed(const TreeNode& /*node*/) {}

 private:
  void onStatusChange(TimePoint timestamp, const TreeNode& node, NodeStatus prev,
                      NodeStatus status) final;
  void onNodeDestroyed(const TreeNode& node) final;

  std::atomic<bool> enabled_{true};
  std::atomic<bool> show_idle_{true};
  std::atomic<bool> relative_{false};
  std::atomic<bool> closed_{false};
  TimePoint first_timestamp_{};
  std::unordered_set<TreeNode*> nodes_;  // the nodes this logger is attached to
  // Where the tree's batches come from (see StatusObserver::batchesTransitions).
  std::shared_ptr<detail::TreeContext> context_;
};

}  // namespace BT
