// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Who watches a node's status: observers (the loggers), the 4.x signal
// subscribers and waitValidStatus() waiters, and the notification that
// reaches them on every transition of an observed node.
//
// Observers may be detached while another thread ticks (a Groot2 publisher
// destroyed while its breakpoint holds the tick thread). The list is
// immutable and swapped whole under a global mutex (copy on write); every
// notification counts itself in the tree context, and a detach frees the old
// list, and returns, only once no notification is running: then no one can
// still be reading it or be calling the detached observer.
#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "behaviortree_cpp/tree_node.h"
#include "node/tree_context.h"
#include "util/tick_time.h"

namespace BT {

namespace detail {
struct ObserverList {
  std::vector<StatusObserver*> observers;
};
}  // namespace detail

namespace {

// waitValidStatus() is rare: every waiter shares one condition variable, and
// a node notifies it only while it has waiters (waiters_ > 0). The bounded
// wait covers the window in which a change and a new waiter cross.
std::mutex g_wait_mutex;
std::condition_variable g_wait_cv;

std::mutex g_observer_edit_mutex;  // serialises list swaps (attach/detach are rare)

// Depth of notifications running on this thread: a detach from inside a
// callback must not wait for its own notification to end. __thread with
// initial-exec: one fs-relative access, not a __tls_get_addr call per
// transition (the library is loaded at start-up, see util/tick_time.h).
__thread int t_notification_depth __attribute__((tls_model("initial-exec"))) = 0;

class NotificationScope {
 public:
  explicit NotificationScope(detail::TreeContext& context) : context_(context) {
    context_.notifications_running.fetch_add(1, std::memory_order_seq_cst);
    t_notification_depth++;
  }
  ~NotificationScope() {
    t_notification_depth--;
    context_.notifications_running.fetch_sub(1, std::memory_order_release);
  }
  NotificationScope(const NotificationScope&) = delete;
  NotificationScope& operator=(const NotificationScope&) = delete;

 private:
  detail::TreeContext& context_;
};

// Replaces the list in `slot` by `edit(copy of the list)` and frees the old
// list once no notification can be reading it.
template <typename Edit>
void editObserverList(std::atomic<const detail::ObserverList*>& slot,
                      detail::TreeContext& context, Edit&& edit) {
  const detail::ObserverList* old = nullptr;
  {
    std::lock_guard<std::mutex> lock(g_observer_edit_mutex);
    auto replacement = std::make_unique<detail::ObserverList>();
    old = slot.load(std::memory_order_acquire);
    if (old != nullptr) {
      replacement->observers = old->observers;
    }
    edit(replacement->observers);
    if (replacement->observers.empty()) {
      replacement.reset();
    }
    slot.store(replacement.release(), std::memory_order_seq_cst);
  }
  if (old == nullptr) {
    return;
  }
  if (t_notification_depth > 0) {
    // Called from a callback: our own notification may be iterating `old`.
    // Keeping a few bytes is better than freeing memory in use.
    return;
  }
  while (context.notifications_running.load(std::memory_order_seq_cst) != 0) {
    std::this_thread::yield();
  }
  delete old;
}

}  // namespace

void TreeNode::notifyStatusChange(NodeStatus prev, NodeStatus status) {
  if (waiters_.load(std::memory_order_acquire) > 0) {
    std::lock_guard<std::mutex> lock(g_wait_mutex);
    g_wait_cv.notify_all();
  }
  const bool has_subscribers = state_change_signal_.hasSubscribers();
  {
    detail::TreeContext& context = detail::contextOf(*this);
    NotificationScope scope(context);
    const detail::ObserverList* list = observers_.load(std::memory_order_seq_cst);
    if (list != nullptr || has_subscribers) {
      // One time stamp for everybody: the tree clock's cheap observer time.
      const TimePoint now = detail::observerTimePoint(context.clock());
      if (list != nullptr) {
        for (detail::StatusObserver* observer : list->observers) {
          observer->onStatusChange(now, *this, prev, status);
        }
      }
      if (has_subscribers) {
        state_change_signal_.notify(now, *this, prev, status);
      }
    }
  }
  if (has_subscribers && !state_change_signal_.hasSubscribers()) {
    refreshObservedFlag();  // the last subscriber expired
  }
}

void TreeNode::refreshObservedFlag() {
  const bool observed = observers_.load(std::memory_order_acquire) != nullptr ||
                        state_change_signal_.hasSubscribers() ||
                        waiters_.load(std::memory_order_acquire) > 0;
  if (observed) {
    flags_.fetch_or(kObserved);
  } else {
    flags_.fetch_and(static_cast<uint8_t>(~kObserved));
  }
}

void TreeNode::addStatusObserver(detail::StatusObserver* observer) {
  // Set before the list is visible: a tick that sees the flag may still see
  // no list (harmless), but one that sees the list always notifies.
  flags_.fetch_or(kObserved);
  editObserverList(observers_, detail::contextOf(*this),
                   [observer](auto& list) { list.push_back(observer); });
}

void TreeNode::removeStatusObserver(detail::StatusObserver* observer) {
  editObserverList(observers_, detail::contextOf(*this), [observer](auto& list) {
    list.erase(std::remove(list.begin(), list.end(), observer), list.end());
  });
  refreshObservedFlag();
}

void TreeNode::forgetObservers() {
  const detail::ObserverList* list = observers_.exchange(nullptr);
  if (list != nullptr) {
    for (detail::StatusObserver* observer : list->observers) {
      observer->onNodeDestroyed(*this);
    }
    delete list;
  }
}

TreeNode::StatusChangeSubscriber TreeNode::subscribeToStatusChange(
    StatusChangeCallback callback) {
  auto subscriber = state_change_signal_.subscribe(std::move(callback));
  flags_.fetch_or(kObserved);
  return subscriber;
}

NodeStatus TreeNode::waitValidStatus() {
  waiters_.fetch_add(1);
  flags_.fetch_or(kObserved);
  std::unique_lock<std::mutex> lock(g_wait_mutex);
  while (status() == NodeStatus::IDLE) {
    g_wait_cv.wait_for(lock, std::chrono::milliseconds(5));
  }
  waiters_.fetch_sub(1);
  return status();
}

}  // namespace BT
