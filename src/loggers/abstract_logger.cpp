// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/abstract_logger.h"

#include <algorithm>

#include "node/observer_list.h"
#include "node/tree_context.h"

namespace BT {

StatusChangeLogger::StatusChangeLogger(TreeNode* root_node) {
  subscribeToTreeChanges(root_node);
}

StatusChangeLogger::~StatusChangeLogger() { unsubscribeFromTreeChanges(); }

void StatusChangeLogger::subscribeToTreeChanges(TreeNode* root_node) {
  // The time base of the nodes' time stamps: their tree's clock.
  const Clock& clock =
      root_node != nullptr ? detail::contextOf(*root_node).clock() : *SteadyClock::shared();
  first_timestamp_ = clock.toTimePoint(clock.observerNow());
  closed_ = false;
  // Registered with the tree before the nodes: a node records only once its
  // own list shows this logger, and the tree then knows where to deliver.
  // Once per tree, however often a subclass subscribes.
  const std::shared_ptr<detail::TreeContext> context =
      root_node != nullptr ? root_node->treeContext() : nullptr;
  if (context && std::find(contexts_.begin(), contexts_.end(), context) == contexts_.end()) {
    context->batch.addObserver(this);
    contexts_.push_back(context);
  }
  detail::LinkScope link;
  applyRecursiveVisitor(root_node, [this](TreeNode* node) {
    if (nodes_.insert(node).second) {
      node->addStatusObserver(this);
    }
  });
}

void StatusChangeLogger::unsubscribeFromTreeChanges() {
  // Unsubscribing inside a tick: the changes so far still reach us.
  deliverRecordedTransitions();
  for (const auto& context : contexts_) {
    context->batch.removeObserver(this);
  }
  contexts_.clear();
  closed_ = true;
  // Under the link lock: a node destroyed meanwhile on another thread waits
  // in forgetObservers() instead of being freed under our feet, and erases
  // itself from nodes_ (onNodeDestroyed) only before or after this loop.
  detail::LinkScope link;
  for (TreeNode* node : nodes_) {
    node->removeStatusObserver(this);
  }
  nodes_.clear();
}

void StatusChangeLogger::deliverRecordedTransitions() const {
  for (const auto& context : contexts_) {
    detail::deliverRecordedTransitions(context.get());
  }
}

void StatusChangeLogger::onNodeDestroyed(const TreeNode& node) {
  // Called by the node's forgetObservers(), under the link lock.
  nodes_.erase(const_cast<TreeNode*>(&node));  // the tree went first
  nodeDestroyed(node);
}

void StatusChangeLogger::onStatusChange(TimePoint timestamp, const TreeNode& node,
                                        NodeStatus prev, NodeStatus status) {
  if (closed_.load(std::memory_order_relaxed) ||
      !enabled_.load(std::memory_order_relaxed) ||
      (status == NodeStatus::IDLE && !show_idle_.load(std::memory_order_relaxed))) {
    return;
  }
  const Duration when = relative_.load(std::memory_order_relaxed)
                            ? timestamp - first_timestamp_
                            : timestamp.time_since_epoch();
  callback(when, node, prev, status);
}

}  // namespace BT
