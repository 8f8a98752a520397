// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <mutex>
#include <unordered_set>
#include <vector>

#include "behaviortree_cpp/behavior_tree.h"

namespace BT {

enum class TimestampType { absolute, relative };

/// Base of every observer of status changes. Subscribes to every node under
/// `root_node` (through subtrees). Callbacks run synchronously in the thread
/// that changed the status (the tick thread for every built-in node), or, for
/// a logger that takes batches, on the tick thread by the end of the tick
/// (docs/observability.md). A logger may be attached and detached while
/// another thread ticks; its constructor and destructor must then subscribe
/// last and unsubscribe first. Non-copyable, non-movable. The settings are
/// thread-safe.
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
  /// Canopy: hands this logger the changes its trees recorded so far when
  /// one of them is being ticked on this thread (see batchesTransitions()).
  void deliverRecordedTransitions() const;
  bool relativeTimestamps() const { return relative_.load(std::memory_order_relaxed); }
  /// Canopy: what this logger adds to the time stamps of the tree context
  /// `context` (a batch's TransitionStamps::context) because the tree's clock
  /// was replaced after it subscribed: its times go on from where the old
  /// clock was, at the new clock's pace (docs/observability.md). Zero unless
  /// Tree::setClock() ran while this logger was attached. callback() gets
  /// times with it added; a logger that reads batches adds it itself.
  Duration clockShift(const void* context) const;
  /// Canopy: now, on this logger's time line (its first tree's clock, with
  /// that tree's clockShift()): what a time stamp made now would read.
  TimePoint currentTime() const;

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
  // A tree this logger is registered with, for its batches (see
  // StatusObserver::batchesTransitions), and the clock shift of its times
  // (see clockShift()), changed by Tree::setClock().
  struct Subscription {
    std::shared_ptr<detail::TreeContext> context;
    Duration shift{};
  };
  // Usually one. Under shift_mutex_, since a tree may read the shifts on its
  // thread; they are read only when shifted_ is true.
  std::vector<Subscription> subscriptions_;
  mutable std::mutex shift_mutex_;
  std::atomic<bool> shifted_{false};  // some shift is not zero
  void contextReplaced(const std::shared_ptr<detail::TreeContext>& from,
                       const std::shared_ptr<detail::TreeContext>& to,
                       Duration shift) final;
};

}  // namespace BT
