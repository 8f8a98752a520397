// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/abstract_logger.h"

namespace BT {

namespace detail {
class KnownNodes;
}  // namespace detail

/// Per-node statistics of a tree's transitions.
class TreeObserver : public StatusChangeLogger {
 public:
  explicit TreeObserver(const BT::Tree& tree);
  ~TreeObserver() override;

  void flush() override {}

  void resetStatistics();

  struct NodeStatistics {
    /// Last SUCCESS or FAILURE.
    NodeStatus last_result = NodeStatus::IDLE;
    /// Last status seen (IDLE included).
    NodeStatus current_status = NodeStatus::IDLE;
    /// Transitions, excluding those to IDLE.
    unsigned transitions_count = 0;
    unsigned success_count = 0;
    unsigned failure_count = 0;
    /// Transitions to SKIPPED: a skipped node does not store SKIPPED, so this
    /// stays 0 unless user code sets that status itself (as in 4.x).
    unsigned skip_count = 0;
    /// Time of the last transition (IDLE included).
    Duration last_timestamp = {};
  };

  /// RuntimeError("TreeObserver::getStatistics: Invalid pattern") for an unknown path.
  const NodeStatistics& getStatistics(const std::string& path) const;
  /// RuntimeError("TreeObserver::getStatistics: Invalid UID") for an unknown UID.
  const NodeStatistics& getStatistics(uint16_t uid) const;

  const std::unordered_map<uint16_t, NodeStatistics>& statistics() const;
  const std::unordered_map<std::string, uint16_t>& pathToUID() const {
    return path_to_uid_;
  }
  const std::map<uint16_t, std::string>& uidToPath() const { return uid_to_path_; }

 private:
  void callback(Duration timestamp, const TreeNode& node, NodeStatus prev_status,
                NodeStatus status) override;
  // Canopy: a plain TreeObserver counts a tick's changes in one loop (its
  // numbers are the same whenever they are counted; the getters deliver
  // what is pending first). Subclasses keep one callback() per change.
  bool batchesTransitions() const override;
  void onTransitions(const detail::Transition* first, size_t count,
                     const detail::TransitionStamps& stamps) override;
  void count(NodeStatistics& stats, Duration timestamp, NodeStatus status);
  void deliverPending() const;

  std::unordered_map<uint16_t, NodeStatistics> statistics_;
  // By UID, for direct access on every transition: the node indexed (to
  // tell it from another tree's node with that UID) and its statistics.
  std::vector<const TreeNode*> node_by_uid_;
  std::vector<NodeStatistics*> stats_by_uid_;
  std::unordered_map<std::string, uint16_t> path_to_uid_;
  std::map<uint16_t, std::string> uid_to_path_;
  // Whether node_by_uid_ covers every node of a batch (src/loggers/known_nodes.h).
  std::unique_ptr<detail::KnownNodes> known_nodes_;
};

}  // namespace BT
