// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/abstract_logger.h"

#include <algorithm>

#include "node/observer_list.h"
#include "node/tree_context.h"

namespace BT {

StatusChangeLogger::StatusChangeLogger(TreeNode* root_node) {
  // A constructor that throws runs no destructor: what the subscription
  // linked so far is unlinked here (a derived constructor's subscription is
  // unlinked by this class's destructor).
  try {
    subscribeToTreeChanges(root_node);
  } catch (...) {
    unsubscribeFromTreeChanges();
    throw;
  }
}

StatusChangeLogger::~StatusChangeLogger() { unsubscribeFromTreeChanges(); }

void StatusChangeLogger::subscribeToTreeChanges(TreeNode* root_node) {
  // Attached during a tick of a tree that batches for another observer: what
  // the batch holds was recorded before this logger existed, and a delivery
  // gives a batch to every observer attached then. Delivered first, outside
  // this function's link lock (observers run there; TreeObserver and
  // FileLogger2 hold one of their own around this call, and deliver under
  // it). Only the tick's own thread delivers anything, and setClock is
  // refused during a tick: the context stays.
  if (root_node != nullptr) {
    std::shared_ptr<detail::TreeContext> ticking;
    {
      detail::LinkScope link;
      ticking = root_node->treeContext();
    }
    detail::deliverRecordedTransitions(ticking.get());
  }
  // Under the link lock from the start: Tree::setClock() replaces the
  // nodes' context and moves the loggers under it, so the context read here
  // is the one this logger registers with (src/tree/tree.cpp).
  detail::LinkScope link;
  const std::shared_ptr<detail::TreeContext> context =
      root_node != nullptr ? root_node->treeContext() : nullptr;
  // The time base of the nodes' time stamps: their tree's clock.
  const TreeClock& clock = root_node != nullptr ? detail::contextOf(*root_node).clock()
                                                : *SteadyClock::shared();
  // On this logger's time line: with the shift of a clock replaced since
  // it first subscribed to this tree.
  first_timestamp_ = clock.toTimePoint(clock.observerNow()) + clockShift(context.get());
  closed_ = false;
  // Registered with the tree before the nodes: a node records only once its
  // own list shows this logger, and the tree then knows where to deliver.
  // Once per tree, however often a subclass subscribes.
  if (context) {
    std::lock_guard<std::mutex> lock(shift_mutex_);
    auto same = [&](const Subscription& s) { return s.context == context; };
    if (std::none_of(subscriptions_.begin(), subscriptions_.end(), same)) {
      // Room first: registered with the batch but not listed here (out of
      // memory for the list), the logger was never unregistered, and the
      // tree delivered to it once it was freed.
      subscriptions_.reserve(subscriptions_.size() + 1);
      context->batch.addObserver(this);
      subscriptions_.push_back({context, Duration{}});
    }
  }
  applyRecursiveVisitor(root_node, [this](TreeNode* node) {
    if (nodes_.insert(node).second) {
      node->addStatusObserver(this);
    }
  });
}

void StatusChangeLogger::unsubscribeFromTreeChanges() {
  // Unsubscribing inside a tick: the changes so far still reach us.
  deliverRecordedTransitions();
  closed_ = true;
  // Under the link lock: a node destroyed meanwhile on another thread waits
  // in forgetObservers() instead of being freed under our feet, and erases
  // itself from nodes_ (onNodeDestroyed) only before or after this loop; a
  // Tree::setClock() on another thread moves this logger before or after.
  {
    detail::LinkScope link;
    {
      std::lock_guard<std::mutex> lock(shift_mutex_);
      for (const auto& subscription : subscriptions_) {
        subscription.context->batch.removeObserver(this);
      }
    }
    for (TreeNode* node : nodes_) {
      node->removeStatusObserver(this);
    }
    nodes_.clear();
  }
  // Once no notification can reach this logger (the lists it was in are
  // freed when unread): a tick thread may read the shifts until then.
  std::lock_guard<std::mutex> lock(shift_mutex_);
  subscriptions_.clear();
  shifted_.store(false, std::memory_order_relaxed);
}

void StatusChangeLogger::deliverRecordedTransitions() const {
  // One context at a time, outside the lock: delivering calls this logger's
  // onTransitions(), which may ask for its clock shift. No copy of the list:
  // this runs in the destructor, where a failed allocation ended the program.
  for (size_t i = 0;; i++) {
    std::shared_ptr<detail::TreeContext> context;
    {
      std::lock_guard<std::mutex> lock(shift_mutex_);
      if (i >= subscriptions_.size()) {
        return;
      }
      context = subscriptions_[i].context;
    }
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
  Duration when = relative_.load(std::memory_order_relaxed)
                      ? timestamp - first_timestamp_
                      : timestamp.time_since_epoch();
  if (shifted_.load(std::memory_order_relaxed)) {
    when += clockShift(node.treeContext().get());
  }
  callback(when, node, prev, status);
}

Duration StatusChangeLogger::clockShift(const void* context) const {
  if (!shifted_.load(std::memory_order_relaxed)) {
    return Duration{};
  }
  std::lock_guard<std::mutex> lock(shift_mutex_);
  for (const auto& subscription : subscriptions_) {
    if (subscription.context.get() == context) {
      return subscription.shift;
    }
  }
  return Duration{};
}

TimePoint StatusChangeLogger::currentTime() const {
  std::shared_ptr<detail::TreeContext> context;
  Duration shift{};
  {
    std::lock_guard<std::mutex> lock(shift_mutex_);
    if (!subscriptions_.empty()) {
      context = subscriptions_.front().context;
      shift = subscriptions_.front().shift;
    }
  }
  const TreeClock& clock = context ? context->clock() : *SteadyClock::shared();
  return clock.toTimePoint(clock.observerNow()) + shift;
}

// Tree::setClock() gives the tree a new context, whose clock may read
// anything (a ManualClock starts at its origin, the epoch by default). A
// logger attached before keeps its time line: T0 of a .btlog, the trace's
// time 0, the order of the SQLite keys were taken from the old clock, and
// new times read against them came out negative (clamped to 0) or decades
// off. From the switch on, the logger adds what the old clock was ahead of
// the new one, and takes the new context's batches.
void StatusChangeLogger::contextReplaced(const std::shared_ptr<detail::TreeContext>& from,
                                         const std::shared_ptr<detail::TreeContext>& to,
                                         Duration shift) {
  // Called under the link lock (Tree::setClock), like subscribing and
  // unsubscribing: never while this logger is half attached or detached.
  std::lock_guard<std::mutex> lock(shift_mutex_);
  for (auto& subscription : subscriptions_) {
    if (subscription.context != from) {
      continue;
    }
    to->batch.addObserver(this);
    from->batch.removeObserver(this);
    subscription.context = to;
    subscription.shift += shift;
    if (subscription.shift != Duration{}) {
      shifted_.store(true, std::memory_order_relaxed);
    }
    return;
  }
}

}  // namespace BT
