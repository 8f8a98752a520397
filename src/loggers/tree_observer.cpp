// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/bt_observer.h"

namespace BT {

TreeObserver::TreeObserver(const BT::Tree& tree) {
  uint16_t max_uid = 0;
  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      if (!path_to_uid_.emplace(node->fullPath(), node->UID()).second) {
        throw LogicError("TreeObserver not built correctly. Report issue");
      }
      uid_to_path_[node->UID()] = node->fullPath();
      statistics_[node->UID()] = {};
      max_uid = std::max(max_uid, node->UID());
    }
  }
  by_uid_.assign(size_t(max_uid) + 1, nullptr);
  for (auto& [uid, stats] : statistics_) {
    by_uid_[uid] = &stats;
  }
  enableTransitionToIdle(true);
  subscribeToTreeChanges(tree.rootNode());
}

TreeObserver::~TreeObserver() { unsubscribeFromTreeChanges(); }

void TreeObserver::resetStatistics() {
  for (auto& [uid, stats] : statistics_) {
    stats = {};
  }
}

const TreeObserver::NodeStatistics& TreeObserver::getStatistics(
    const std::string& path) const {
  auto it = path_to_uid_.find(path);
  if (it == path_to_uid_.end()) {
    throw RuntimeError("TreeObserver::getStatistics: Invalid pattern");
  }
  return statistics_.at(it->second);
}

const TreeObserver::NodeStatistics& TreeObserver::getStatistics(uint16_t uid) const {
  auto it = statistics_.find(uid);
  if (it == statistics_.end()) {
    throw RuntimeError("TreeObserver::getStatistics: Invalid UID");
  }
  return it->second;
}

void TreeObserver::callback(Duration timestamp, const TreeNode& node, NodeStatus /*prev*/,
                            NodeStatus status) {
  const uint16_t uid = node.UID();
  if (uid >= by_uid_.size() || by_uid_[uid] == nullptr) {
    return;
  }
  NodeStatistics& stats = *by_uid_[uid];
  stats.current_status = status;
  stats.last_timestamp = timestamp;
  if (status == NodeStatus::IDLE) {
    return;
  }
  stats.transitions_count++;
  if (status == NodeStatus::SUCCESS) {
    stats.last_result = status;
    stats.success_count++;
  } else if (status == NodeStatus::FAILURE) {
    stats.last_result = status;
    stats.failure_count++;
  } else if (status == NodeStatus::SKIPPED) {
    stats.skip_count++;
  }
}

}  // namespace BT
