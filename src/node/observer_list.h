// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The immutable observer lists of nodes and trees, and the grace period that
// lets an observer be detached while another thread ticks.
//
// A list is never edited in place: a new one replaces it (copy on write,
// under one global mutex). Every notification counts itself in its tree's
// context while it runs; a detach frees the old list, and returns, only once
// no notification of that tree is running, so nobody can still be reading
// the old list or be calling the detached observer.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "node/tree_context.h"

namespace BT::detail {

struct ObserverList {
  std::vector<StatusObserver*> observers;
};

/// Whether `observer` of the snapshot `list` is still attached: `current`
/// holds the snapshot, or a newer list that still holds it.
template <typename Holder>
bool stillObserving(const ObserverList& list, const Holder& current,
                    const StatusObserver* observer) {
  const ObserverList* now = current.load(std::memory_order_seq_cst);
  return now == &list ||
         (now != nullptr && std::find(now->observers.begin(), now->observers.end(),
                                      observer) != now->observers.end());
}

/// Calls `call(observer)` for each observer of `list`, a snapshot of what
/// `current` holds (loaded again before each call). An observer's call
/// may detach another one (a logger destroyed by another logger's callback):
/// the holder then has a new list, and the rest of the snapshot is called
/// only where the new list still holds them, since a detached observer may
/// be freed already (4.x's weak subscriptions skipped it too). One load per
/// observer when nothing changes.
///
/// An observer that throws does not keep the transition from the others
/// (4.x stopped at it: a user's logger attached first that threw left a
/// hole in every file logger after it, and their replays showed a node go
/// from IDLE to IDLE). They are called, their own errors dropped, and the
/// first error goes on to the tick's caller. Only std::exception: a
/// coroutine's forced unwinding must pass untouched.
template <typename Holder, typename Call>
void callEachObserver(const ObserverList& list, const Holder& current, Call&& call) {
  const std::vector<StatusObserver*>& observers = list.observers;
  for (size_t i = 0; i < observers.size(); ++i) {
    if (!stillObserving(list, current, observers[i])) {
      continue;
    }
    try {
      call(observers[i]);
    } catch (const std::exception&) {
      for (size_t rest = i + 1; rest < observers.size(); ++rest) {
        if (stillObserving(list, current, observers[rest])) {
          try {
            call(observers[rest]);
          } catch (const std::exception&) {
            // The first error is the one reported.
          }
        }
      }
      throw;
    }
  }
}

extern std::mutex g_observer_edit_mutex;  // serialises list swaps (attach/detach are rare)

// Serialises the two ends of a node-observer link: a node's destruction
// (TreeNode::forgetObservers) and a logger attaching to or detaching from its
// nodes. A tree and its logger may be destroyed at once on two threads; each
// side calls the other, so neither may be freed while the other is at work.
// Taken through LinkScope only, before g_observer_edit_mutex.
extern std::mutex g_observer_link_mutex;

// A list replaced while this thread holds the link lock, freed once the lock
// is released (LinkScope): the lock is never held while a detach waits for a
// tree's running notifications, so a callback that attaches or detaches a
// logger meanwhile, on the ticking thread, only waits for a few list swaps.
struct RetiredList {
  const ObserverList* list;
  TreeContext* context;                  // whose notifications may read it
  std::shared_ptr<TreeContext> keep;     // keeps `context` alive until then
};
// Non-null while this thread is inside a LinkScope.
extern __thread std::vector<RetiredList>* t_retired_under_link;

// Depth of notifications running on this thread: a detach from inside a
// callback must not wait for its own notification to end. __thread with
// initial-exec: one fs-relative access, not a __tls_get_addr call per
// transition (the library is loaded at start-up, see util/tick_time.h).
extern __thread int t_notification_depth __attribute__((tls_model("initial-exec")));

// Lists replaced from inside a callback on this thread (a logger attached
// or destroyed by another one's callback), which the notification may still
// be iterating: freed when this thread's outermost notification ends.
extern __thread std::vector<RetiredList>* t_retired_in_notification
    __attribute__((tls_model("initial-exec")));
/// Frees (or hands to the LinkScope) the lists t_retired_in_notification
/// holds. Defined in node/status_observers.cpp.
void freeRetiredInNotification() noexcept;

class NotificationScope {
 public:
  explicit NotificationScope(TreeContext& context) : context_(context) {
    context_.notifications_running.fetch_add(1, std::memory_order_seq_cst);
    t_notification_depth++;
  }
  ~NotificationScope() {
    const int depth = --t_notification_depth;
    context_.notifications_running.fetch_sub(1, std::memory_order_release);
    if (__builtin_expect(depth == 0 && t_retired_in_notification != nullptr, 0)) {
      freeRetiredInNotification();
    }
  }
  NotificationScope(const NotificationScope&) = delete;
  NotificationScope& operator=(const NotificationScope&) = delete;

 private:
  TreeContext& context_;
};

/// Frees `old` once no notification of `context` can be reading it.
inline void freeWhenUnread(const ObserverList* old, TreeContext& context) {
  while (context.notifying()) {
    std::this_thread::yield();
  }
  delete old;
}

/// Replaces the list in `slot` by `edit(copy of the list)` and frees the old
/// list once no notification of `context` can be reading it (`keep` owns
/// `context`, when it is not the standalone one).
template <typename Edit>
void editObserverList(std::atomic<const ObserverList*>& slot, TreeContext& context,
                      Edit&& edit, const std::shared_ptr<TreeContext>& keep = nullptr) {
  const ObserverList* old = nullptr;
  {
    std::lock_guard<std::mutex> lock(g_observer_edit_mutex);
    auto replacement = std::make_unique<ObserverList>();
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
    // Called from a callback: our own notification may be iterating `old`,
    // which is freed once it ends. (Out of memory for that record, the few
    // bytes are kept: better than freeing memory in use.)
    try {
      if (t_retired_in_notification == nullptr) {
        t_retired_in_notification = new std::vector<RetiredList>();
      }
      t_retired_in_notification->push_back({old, &context, keep});
    } catch (...) {  // NOLINT(bugprone-empty-catch): see above
    }
    return;
  }
  if (t_retired_under_link != nullptr) {
    // Out of memory for the record, the few bytes are kept, as above: the
    // edit is made, and throwing now would tell the caller it was not (a
    // logger whose constructor failed so stayed in the list, then freed).
    try {
      t_retired_under_link->push_back({old, &context, keep});  // freed by the LinkScope
    } catch (...) {  // NOLINT(bugprone-empty-catch): see above
    }
    return;
  }
  freeWhenUnread(old, context);
}

/// Holds the link lock (once per thread: nested scopes, e.g. a logger
/// detached from a nodeDestroyed() hook, share the outer one) and frees the
/// lists retired meanwhile after releasing it.
class LinkScope {
 public:
  LinkScope() {
    if (t_retired_under_link == nullptr) {
      lock_ = std::unique_lock<std::mutex>(g_observer_link_mutex);
      t_retired_under_link = &retired_;
    }
  }
  ~LinkScope() {
    if (!lock_.owns_lock()) {
      return;
    }
    t_retired_under_link = nullptr;
    lock_.unlock();
    for (const RetiredList& retired : retired_) {
      freeWhenUnread(retired.list, *retired.context);
    }
  }
  LinkScope(const LinkScope&) = delete;
  LinkScope& operator=(const LinkScope&) = delete;

 private:
  std::unique_lock<std::mutex> lock_;
  std::vector<RetiredList> retired_;
};

}  // namespace BT::detail
