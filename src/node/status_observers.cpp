// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Who watches a node's status: observers (the loggers), the 4.x signal
// subscribers and waitValidStatus() waiters, and the notification that
// reaches them on every transition of an observed node: live, or recorded
// for the tree's batch when every observer of the node takes batches (see
// node/transition_batch.h). Detaching while another thread ticks is safe:
// see node/observer_list.h.
#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "behaviortree_cpp/tree_node.h"
#include "node/node_extras.h"
#include "node/notify_transition.h"
#include "node/observer_list.h"
#include "node/tree_context.h"
#include "util/tick_time.h"

namespace BT {

namespace {

// waitValidStatus() is rare: every waiter shares one condition variable, and
// a node notifies it only while it has waiters (waiters_ > 0). The bounded
// wait covers the window in which a change and a new waiter cross.
std::mutex g_wait_mutex;
std::condition_variable g_wait_cv;

// Inside a handler: keeps the exception being handled unless one was kept.
void keepFirstError(std::exception_ptr& first) {
  if (!first) {
    first = std::current_exception();
  }
}

}  // namespace

void TreeNode::notifyStatusChange(NodeStatus prev, NodeStatus status) {
  detail::InlineTick::notifyTransition(*this, prev, status);
}

// noinline: notifyStatusChange() (above) must stay a few instructions for
// the recorded case; this function inlined into it would make it save
// registers on every transition.
__attribute__((noinline)) void TreeNode::notifyLive(NodeStatus prev, NodeStatus status) {
  // The common case with a live observer (Groot2Publisher, a logger
  // subclass): no waiter, no 4.x subscriber, the notification mode decided.
  // Kept small, so that it saves few registers; the rest is out of line.
  if (waiters_.load(std::memory_order_acquire) > 0 || hasSubscribers() ||
      notify_mode_.load(std::memory_order_relaxed) == kNotifyUndecided ||
      status_at_attach_.load(std::memory_order_relaxed) != kNoStatusAtAttach) {
    notifyLiveGeneral(prev, status);
    return;
  }
  detail::TreeContext& context = detail::contextOf(*this);
  detail::deliverRecordedTransitions(&context);
  detail::NotificationScope scope(context);
  if (const detail::ObserverList* list = observers_.load(std::memory_order_seq_cst)) {
    const TimePoint now = detail::observerTimePoint(context.clock());
    detail::callEachObserver(*list, observers_, [&](detail::StatusObserver* observer) {
      observer->onStatusChange(now, *this, prev, status);
    });
  }
}

void TreeNode::notifyLiveGeneral(NodeStatus prev, NodeStatus status) {
  std::exception_ptr first_error;
  if (waiters_.load(std::memory_order_acquire) > 0) {
    std::lock_guard<std::mutex> lock(g_wait_mutex);
    g_wait_cv.notify_all();
  }
  const bool has_subscribers = hasSubscribers();
  {
    detail::TreeContext& context = detail::contextOf(*this);
    // Everything recorded before this change reaches the observers first.
    detail::deliverRecordedTransitions(&context);
    detail::NotificationScope scope(context);
    const detail::ObserverList* list = observers_.load(std::memory_order_seq_cst);
    if (list != nullptr || has_subscribers) {
      // One time stamp for everybody: the tree clock's cheap observer time.
      const TimePoint now = detail::observerTimePoint(context.clock());
      // An observer or subscriber that throws keeps the change from nobody
      // else (callEachObserver): the first error is thrown once all were told.
      const auto tell = [&](NodeStatus from, NodeStatus to) {
        if (list != nullptr) {
          try {
            detail::callEachObserver(*list, observers_,
                                     [&](detail::StatusObserver* observer) {
                                       observer->onStatusChange(now, *this, from, to);
                                     });
          } catch (const std::exception&) {
            keepFirstError(first_error);
          }
        }
        if (has_subscribers) {
          try {
            hooks_.load(std::memory_order_acquire)->signal.notify(now, *this, from, to);
          } catch (const std::exception&) {
            keepFirstError(first_error);
          }
        }
      };
      // The first notification since the node became observed: a change
      // its parent stored unnotified since then (the observer was attached
      // during this node's tick) is told first, as 4.x's setStatus() told
      // it, so that `prev` is always the status the node had before.
      if (const auto at_attach = detail::InlineTick::takeStatusAtAttach(*this);
          at_attach && *at_attach != prev) {
        tell(*at_attach, prev);
      }
      tell(prev, status);
    }
    if (notify_mode_.load(std::memory_order_relaxed) == kNotifyUndecided) {
      // The observers are fully constructed by now (they are being called):
      // the right time to ask them. An attach or detach on another thread
      // stores its list, then kNotifyUndecided: if it lands while we decide,
      // either its mode store comes after our answer and replaces it, or the
      // list we decided on is no longer the node's and we undo the answer.
      const detail::ObserverList* decided_on = observers_.load(std::memory_order_seq_cst);
      uint8_t undecided = kNotifyUndecided;
      notify_mode_.compare_exchange_strong(undecided, decideNotifyMode(decided_on),
                                           std::memory_order_seq_cst);
      if (observers_.load(std::memory_order_seq_cst) != decided_on) {
        notify_mode_.store(kNotifyUndecided, std::memory_order_seq_cst);
      }
    }
  }
  if (has_subscribers && !hasSubscribers()) {
    refreshObservedFlag();  // the last subscriber expired
  }
  if (first_error) {
    std::rethrow_exception(first_error);
  }
}

uint8_t TreeNode::decideNotifyMode(const detail::ObserverList* list) const {
  // Called inside a NotificationScope: the list cannot be freed meanwhile.
  if (list == nullptr || hasSubscribers() ||
      waiters_.load(std::memory_order_acquire) > 0) {
    return kNotifyLive;
  }
  // Every observer must take batches and receive this tree's: after a
  // Tree::setClock() the nodes live in a new context that the loggers
  // attached before do not know.
  for (size_t i = 0; i < list->size(); ++i) {
    const detail::StatusObserver* observer = list->at(i);
    if (observer == detail::detachedObserver()) {
      continue;  // a removal out of memory left it: it takes nothing
    }
    if (!observer->batchesTransitions() || !context_ || !context_->batch.contains(observer)) {
      return kNotifyLive;
    }
  }
  return kNotifyBatched;
}

void TreeNode::refreshObservedFlag() {
  // Whatever changed, the next live notification decides again.
  notify_mode_.store(kNotifyUndecided, std::memory_order_seq_cst);
  const bool observed = observers_.load(std::memory_order_acquire) != nullptr ||
                        hasSubscribers() ||
                        waiters_.load(std::memory_order_acquire) > 0;
  if (observed) {
    flags_.fetch_or(kObserved);
  } else {
    flags_.fetch_and(static_cast<uint8_t>(~kObserved));
  }
}

void TreeNode::markObserved() {
  const bool had_listeners =
      observers_.load(std::memory_order_acquire) != nullptr || hasSubscribers();
  const uint8_t before = flags_.fetch_or(kObserved);
  // Also when only waitValidStatus() waiters had set the flag: nobody was
  // told of the changes since, and a status kept then would be stale.
  if ((before & kObserved) == 0 || !had_listeners) {
    // Kept before the tick loop is told, which then tells what changed.
    status_at_attach_.store(static_cast<uint8_t>(status_.load(std::memory_order_acquire)),
                            std::memory_order_relaxed);
    if (context_) {
      context_->tick_attention.fetch_or(detail::TreeContext::kObserversAttached,
                                        std::memory_order_release);
    }
  }
}

std::optional<NodeStatus> detail::InlineTick::takeStatusAtAttach(TreeNode& node) {
  if (node.status_at_attach_.load(std::memory_order_relaxed) ==
      TreeNode::kNoStatusAtAttach) {
    return std::nullopt;  // the common case: no exchange
  }
  const uint8_t kept = node.status_at_attach_.exchange(TreeNode::kNoStatusAtAttach,
                                                       std::memory_order_relaxed);
  if (kept == TreeNode::kNoStatusAtAttach) {
    return std::nullopt;
  }
  return static_cast<NodeStatus>(kept);
}

void detail::InlineTick::tellChangeSinceAttach(TreeNode& node) {
  const NodeStatus now = node.status_.load(std::memory_order_acquire);
  if (const auto at_attach = takeStatusAtAttach(node);
      at_attach && *at_attach != now &&
      (node.flags_.load(std::memory_order_relaxed) & TreeNode::kObserved)) {
    node.notifyLiveGeneral(*at_attach, now);
  }
}

void TreeNode::addStatusObserver(detail::StatusObserver* observer) {
  // Set before the list is visible: a tick that sees the flag may still see
  // no list (harmless), but one that sees the list always notifies.
  markObserved();
  detail::editObserverList(observers_, detail::contextOf(*this),
                           [observer](auto& list) { list.push_back(observer); }, context_);
  notify_mode_.store(kNotifyUndecided, std::memory_order_seq_cst);
}

void TreeNode::removeStatusObserver(detail::StatusObserver* observer) {
  // Never throws: loggers detach in their destructors.
  detail::removeFromObserverList(observers_, detail::contextOf(*this), observer,
                                 context_);
  refreshObservedFlag();
}

void TreeNode::forgetObservers() {
  // Also when the list is empty: a logger detaching on another thread may
  // have swapped it out and still be working on this node.
  detail::LinkScope link;
  const detail::ObserverList* list = observers_.exchange(nullptr);
  if (list != nullptr) {
    for (size_t i = 0; i < list->size(); ++i) {
      list->at(i)->onNodeDestroyed(*this);
    }
    delete list;
  }
}

bool TreeNode::hasSubscribers() const noexcept {
  const detail::NodeHooks* hooks = hooks_.load(std::memory_order_acquire);
  return hooks != nullptr && hooks->signal.hasSubscribers();
}

TreeNode::StatusChangeSubscriber TreeNode::subscribeToStatusChange(
    StatusChangeCallback callback) {
  // Before the subscription, as addStatusObserver does: markObserved asks
  // whether anybody listened until now.
  markObserved();
  detail::NodeHooks& hooks = detail::ensureHooks(hooks_, detail::hooksCreationMutex());
  auto subscriber = hooks.signal.subscribe(std::move(callback));
  notify_mode_.store(kNotifyLive, std::memory_order_relaxed);
  return subscriber;
}

NodeStatus TreeNode::waitValidStatus() {
  waiters_.fetch_add(1);
  notify_mode_.store(kNotifyLive, std::memory_order_relaxed);
  // Not markObserved(): a waiter takes no `prev`, and this may run on any
  // thread (the tree's context is not read here).
  flags_.fetch_or(kObserved);
  std::unique_lock<std::mutex> lock(g_wait_mutex);
  // The status seen, not read again: a parent may reset it to IDLE between
  // two reads (a leaf that completed), and IDLE is what this never returns.
  NodeStatus seen = status();
  while (seen == NodeStatus::IDLE) {
    g_wait_cv.wait_for(lock, std::chrono::milliseconds(5));
    seen = status();
  }
  waiters_.fetch_sub(1);
  notify_mode_.store(kNotifyUndecided, std::memory_order_relaxed);
  return seen;
}

}  // namespace BT
