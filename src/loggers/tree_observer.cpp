// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/bt_observer.h"

#include <typeinfo>

#include "loggers/known_nodes.h"
#include "node/observer_list.h"
#include "node/transition_stamps.h"
#include "node/tree_context.h"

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
  node_by_uid_.assign(size_t(max_uid) + 1, nullptr);
  stats_by_uid_.assign(size_t(max_uid) + 1, nullptr);
  known_nodes_ = std::make_unique<detail::KnownNodes>();
  // The nodes' contexts and the subscription are read as one: Tree::setClock
  // on the tick thread replaces them under this lock (loggers/known_nodes.h).
  const detail::LinkScope link;
  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      const TreeNode*& slot = node_by_uid_[node->UID()];
      if (slot == node.get()) {
        continue;  // listed twice
      }
      if (slot != nullptr) {
        known_nodes_->sharedUID();
      }
      slot = node.get();
      stats_by_uid_[node->UID()] = &statistics_[node->UID()];
      known_nodes_->indexed(tree, *node);
    }
  }
  known_nodes_->settle(tree);
  enableTransitionToIdle(true);
  try {
    subscribeToTreeChanges(tree.rootNode());
  } catch (...) {
    // Out of memory part-way: detached while the members exist (as
    // StdCoutLogger: the base's destructor comes after they are freed, and a
    // tick on another thread delivered to the freed node index meanwhile).
    unsubscribeFromTreeChanges();
    throw;
  }
}

TreeObserver::~TreeObserver() { unsubscribeFromTreeChanges(); }

void TreeObserver::resetStatistics() {
  deliverPending();  // the changes made before the reset are the ones reset
  for (auto& [uid, stats] : statistics_) {
    stats = {};
  }
}

void TreeObserver::deliverPending() const { deliverRecordedTransitions(); }

const std::unordered_map<uint16_t, TreeObserver::NodeStatistics>&
TreeObserver::statistics() const {
  deliverPending();
  return statistics_;
}

const TreeObserver::NodeStatistics& TreeObserver::getStatistics(
    const std::string& path) const {
  deliverPending();
  auto it = path_to_uid_.find(path);
  if (it == path_to_uid_.end()) {
    throw RuntimeError("TreeObserver::getStatistics: Invalid pattern");
  }
  return statistics_.at(it->second);
}

const TreeObserver::NodeStatistics& TreeObserver::getStatistics(uint16_t uid) const {
  deliverPending();
  auto it = statistics_.find(uid);
  if (it == statistics_.end()) {
    throw RuntimeError("TreeObserver::getStatistics: Invalid UID");
  }
  return it->second;
}

void TreeObserver::callback(Duration timestamp, const TreeNode& node, NodeStatus /*prev*/,
                            NodeStatus status) {
  const uint16_t uid = node.UID();
  if (uid >= stats_by_uid_.size() || stats_by_uid_[uid] == nullptr) {
    return;
  }
  count(*stats_by_uid_[uid], timestamp, status);
}

bool TreeObserver::batchesTransitions() const {
  return typeid(*this) == typeid(TreeObserver);
}

void TreeObserver::onTransitions(const detail::Transition* first, size_t count_of,
                                 const detail::TransitionStamps& stamps) {
  if (closed() || !enabled()) {
    return;
  }
  const bool idle_too = showsTransitionToIdle();
  // What time_of() subtracts: the subscription's time when relative, less
  // the clock shift of a replaced clock (abstract_logger.h).
  const Duration origin =
      (relativeTimestamps() ? firstTimestamp().time_since_epoch() : Duration{}) -
      clockShift(stamps.context);
  const TreeNode* const* nodes = node_by_uid_.data();
  NodeStatistics* const* stats = stats_by_uid_.data();
  const size_t slot_count = node_by_uid_.size();
  // The changes of this observer's nodes that it shows.
  const auto shown = [&](const detail::Transition& t) {
    const uint16_t uid = t.node->UID();
    return uid < slot_count && nodes[uid] == t.node &&
           (t.status != NodeStatus::IDLE || idle_too);
  };
  if (!batchesTransitions()) {
    // A subclass gets its callback() per change. It only receives batches
    // when a tree ticked on another thread while the subclass was being built
    // (its nodes asked TreeObserver's constructor): late, but nothing is lost.
    for (const detail::Transition* t = first; t != first + count_of; ++t) {
      if (shown(*t)) {
        callback(detail::timeOf(stamps, *t) - origin, *t->node, t->prev, t->status);
      }
    }
    return;
  }
  if (known_nodes_->coverBatch(stamps)) {
    // Every change is of one of this observer's nodes (loggers/known_nodes.h).
    detail::withTimeOf(stamps, origin, [&](auto time_of) {
      for (const detail::Transition* t = first; t != first + count_of; ++t) {
        if (t->status != NodeStatus::IDLE || idle_too) {
          count(*stats[t->node->UID()], time_of(*t), t->status);
        }
      }
    });
    return;
  }
  detail::withTimeOf(stamps, origin, [&](auto time_of) {
    for (const detail::Transition* t = first; t != first + count_of; ++t) {
      if (shown(*t)) {
        count(*stats[t->node->UID()], time_of(*t), t->status);
      }
    }
  });
}

void TreeObserver::count(NodeStatistics& stats, Duration timestamp, NodeStatus status) {
  stats.current_status = status;
  stats.last_timestamp = timestamp;
  if (status == NodeStatus::IDLE) {
    return;
  }
  stats.transitions_count++;
  // Expected: the success block then falls through to the next change
  // instead of jumping back to it (one instruction per success).
  if (__builtin_expect(status == NodeStatus::SUCCESS, 1)) {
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
