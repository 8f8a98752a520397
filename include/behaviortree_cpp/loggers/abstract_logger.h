// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <condition_variable>
#include <mutex>
#include <vector>

#include "behaviortree_cpp/behavior_tree.h"

namespace BT {

enum class TimestampType { absolute, relative };

/// Base of every observer of status changes. Subscribes to every node under
/// `root_node` (through subtrees). Callbacks run synchronously in the thread
/// that changed the status. Non-copyable, non-movable.
class StatusChangeLogger {
 public:
  explicit StatusChangeLogger(TreeNode* root_node);
  virtual ~StatusChangeLogger();

  StatusChangeLogger(const StatusChangeLogger&) = delete;
  StatusChangeLogger& operator=(const StatusChangeLogger&) = delete;

  /// One transition. `timestamp` is absolute (since the clock's epoch) or
  /// relative to the subscription, see setTimestampType().
  virtual void callback(BT::Duration timestamp, const TreeNode& node, NodeStatus prev_status,
                        NodeStatus status) = 0;

  virtual void flush() = 0;

  void setEnabled(bool enabled);
  bool enabled() const;
  void setTimestampType(TimestampType type);
  bool showsTransitionToIdle() const;
  void enableTransitionToIdle(bool enable);

 protected:
  /// Defers the subscription (call subscribeToTreeChanges later).
  StatusChangeLogger() = default;
  void subscribeToTreeChanges(TreeNode* root_node);
  /// Stops new callbacks and waits for the running ones: call it first in
  /// the destructor of a derived logger.
  void unsubscribeFromTreeChanges();

 private:
  void onTransition(TimePoint timestamp, const TreeNode& node, NodeStatus prev,
                    NodeStatus status);

  mutable std::mutex settings_mutex_;
  bool enabled_ = true;
  bool show_transition_to_idle_ = true;
  TimestampType type_ = TimestampType::absolute;
  TimePoint first_timestamp_{};
  std::vector<TreeNode::StatusChangeSubscriber> subscribers_;

  std::mutex gate_mutex_;
  std::condition_variable gate_cv_;
  int running_callbacks_ = 0;
  bool closed_ = false;
};

}  // namespace BT
