// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/abstract_logger.h"

namespace BT {

StatusChangeLogger::StatusChangeLogger(TreeNode* root_node) { subscribeToTreeChanges(root_node); }

StatusChangeLogger::~StatusChangeLogger() { unsubscribeFromTreeChanges(); }

void StatusChangeLogger::subscribeToTreeChanges(TreeNode* root_node) {
  {
    std::lock_guard<std::mutex> lock(settings_mutex_);
    first_timestamp_ = std::chrono::high_resolution_clock::now();
  }
  applyRecursiveVisitor(root_node, [this](TreeNode* node) {
    subscribers_.push_back(node->subscribeToStatusChange(
        [this](TimePoint timestamp, const TreeNode& n, NodeStatus prev, NodeStatus status) {
          onTransition(timestamp, n, prev, status);
        }));
  });
}

void StatusChangeLogger::unsubscribeFromTreeChanges() {
  {
    std::unique_lock<std::mutex> lock(gate_mutex_);
    closed_ = true;  // no new callback starts
    gate_cv_.wait(lock, [this] { return running_callbacks_ == 0; });
  }
  subscribers_.clear();
}

void StatusChangeLogger::onTransition(TimePoint timestamp, const TreeNode& node,
                                      NodeStatus prev, NodeStatus status) {
  {
    std::lock_guard<std::mutex> lock(gate_mutex_);
    if (closed_) {
      return;
    }
    running_callbacks_++;
  }
  bool deliver = false;
  Duration when{};
  {
    std::lock_guard<std::mutex> lock(settings_mutex_);
    deliver = enabled_ && (status != NodeStatus::IDLE || show_transition_to_idle_);
    when = type_ == TimestampType::absolute ? timestamp.time_since_epoch()
                                            : timestamp - first_timestamp_;
  }
  if (deliver) {
    try {
      callback(when, node, prev, status);
    } catch (...) {
      std::lock_guard<std::mutex> lock(gate_mutex_);
      running_callbacks_--;
      gate_cv_.notify_all();
      throw;
    }
  }
  std::lock_guard<std::mutex> lock(gate_mutex_);
  running_callbacks_--;
  gate_cv_.notify_all();
}

void StatusChangeLogger::setEnabled(bool enabled) {
  std::lock_guard<std::mutex> lock(settings_mutex_);
  enabled_ = enabled;
}

bool StatusChangeLogger::enabled() const {
  std::lock_guard<std::mutex> lock(settings_mutex_);
  return enabled_;
}

void StatusChangeLogger::setTimestampType(TimestampType type) {
  std::lock_guard<std::mutex> lock(settings_mutex_);
  type_ = type;
}

bool StatusChangeLogger::showsTransitionToIdle() const {
  std::lock_guard<std::mutex> lock(settings_mutex_);
  return show_transition_to_idle_;
}

void StatusChangeLogger::enableTransitionToIdle(bool enable) {
  std::lock_guard<std::mutex> lock(settings_mutex_);
  show_transition_to_idle_ = enable;
}

}  // namespace BT
