// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The immutable observer lists of nodes and trees, and the grace period that
// lets an observer be detached while another thread ticks.
//
// A list is not edited in place: a new one replaces it (copy on write,
// under one global mutex; the one exception is a removal out of memory, see
// ObserverList). Every notification counts itself in its tree's
// context while it runs; a detach frees the old list, and returns, only once
// no notification of that tree is running, so nobody can still be reading
// the old list or be calling the detached observer.
#pragma once

#include <array>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <vector>

#include "node/tree_context.h"

namespace BT::detail {

// An observer list as notifications read it. Its slots are atomic for one
// reason: a removal that cannot allocate the shorter list (out of memory, in
// a logger's destructor, where throwing ends the program) overwrites the
// observer's slot in place with detachedObserver() while other threads may
// be reading it. The next edit of the list leaves the placeholders out.
struct ObserverList {
  explicit ObserverList(const std::vector<StatusObserver*>& from);

  size_t size() const { return count; }
  // seq_cst: pairs with the in-place overwrite and the notification count
  // the detach then reads (a plain load on x86).
  StatusObserver* at(size_t i) const { return slots[i].load(std::memory_order_seq_cst); }
  bool contains(const StatusObserver* observer) const;
  /// The observers, placeholders left out. Allocates.
  std::vector<StatusObserver*> snapshot() const;
  /// How many slots hold something else than `observer` or a placeholder.
  size_t countOtherThan(const StatusObserver* observer) const;
  /// Overwrites the slots holding `observer` with detachedObserver(). Under
  /// g_observer_edit_mutex.
  void overwriteInPlace(const StatusObserver* observer) const;

  size_t count;
  std::unique_ptr<std::atomic<StatusObserver*>[]> slots;

  // Once replaced, a list waits to be freed in a chain of retired lists
  // (retireObserverList): linked through itself, so that retiring it
  // allocates nothing.
  mutable const ObserverList* retired_next = nullptr;
  mutable TreeContext* retired_from = nullptr;        // whose notifications may read it
  mutable std::shared_ptr<TreeContext> retired_keep;  // keeps `retired_from` alive
};

/// The placeholder a removal out of memory leaves in a list: it ignores
/// every call, and takes batches so that it keeps no node from batching.
StatusObserver* detachedObserver() noexcept;

/// Whether `observer` of the snapshot `list` is still attached: `current`
/// holds the snapshot, or a newer list that still holds it.
template <typename Holder>
bool stillObserving(const ObserverList& list, const Holder& current,
                    const StatusObserver* observer) {
  const ObserverList* now = current.load(std::memory_order_seq_cst);
  return now == &list || (now != nullptr && now->contains(observer));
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
  const size_t count = list.size();
  for (size_t i = 0; i < count; ++i) {
    StatusObserver* const observer = list.at(i);
    if (!stillObserving(list, current, observer)) {
      continue;
    }
    try {
      call(observer);
    } catch (const std::exception&) {
      for (size_t rest = i + 1; rest < count; ++rest) {
        StatusObserver* const next = list.at(rest);
        if (stillObserving(list, current, next)) {
          try {
            call(next);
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

class LinkScope;
// Non-null while this thread is inside a LinkScope.
extern __thread LinkScope* t_link_scope;

// Depth of notifications running on this thread: a detach from inside a
// callback must not wait for its own notification to end. __thread with
// initial-exec: one fs-relative access, not a __tls_get_addr call per
// transition (the library is loaded at start-up, see util/tick_time.h).
extern __thread int t_notification_depth __attribute__((tls_model("initial-exec")));

// Lists replaced from inside a callback on this thread (a logger attached
// or destroyed by another one's callback), which the notification may still
// be iterating: freed when this thread's outermost notification ends. The
// first of a chain (ObserverList::retired_next).
extern __thread const ObserverList* t_retired_in_notification
    __attribute__((tls_model("initial-exec")));
/// Frees (or hands to the LinkScope) the lists t_retired_in_notification
/// holds.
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

/// Returns once no notification of `context` runs.
void waitUntilUnread(TreeContext& context) noexcept;

/// Frees `old`, replaced in its holder, once no notification of `context`
/// can be reading it: now, at the end of this thread's notification, or when
/// the LinkScope ends (`keep` owns `context`, when it is not the standalone
/// one). The list is kept in a chain through itself: allocates nothing.
void retireObserverList(const ObserverList* old, TreeContext& context,
                        const std::shared_ptr<TreeContext>& keep) noexcept;

/// Replaces the list in `slot` by `edit(copy of the list)` and retires the
/// old one. Throws what the copy's allocation throws; the list is then
/// unchanged.
template <typename Edit>
void editObserverList(std::atomic<const ObserverList*>& slot, TreeContext& context,
                      Edit&& edit, const std::shared_ptr<TreeContext>& keep = nullptr) {
  const ObserverList* old = nullptr;
  {
    std::lock_guard<std::mutex> lock(g_observer_edit_mutex);
    old = slot.load(std::memory_order_acquire);
    std::vector<StatusObserver*> wanted;
    if (old != nullptr) {
      wanted = old->snapshot();
    }
    edit(wanted);
    auto replacement = wanted.empty() ? nullptr : std::make_unique<ObserverList>(wanted);
    slot.store(replacement.release(), std::memory_order_seq_cst);
  }
  if (old != nullptr) {
    retireObserverList(old, context, keep);
  }
}

/// Removes `observer` from the list in `slot` without ever failing: it is
/// called from destructors. When the list left is empty nothing is
/// allocated; when the shorter list cannot be allocated, the observer's slot
/// is overwritten in place (ObserverList). Either way, once this returns (or
/// the LinkScope it runs in ends) no notification of `context` on another
/// thread is still calling `observer`.
void removeFromObserverList(std::atomic<const ObserverList*>& slot, TreeContext& context,
                            const StatusObserver* observer,
                            const std::shared_ptr<TreeContext>& keep = nullptr) noexcept;

/// Holds the link lock (once per thread: nested scopes, e.g. a logger
/// detached from a nodeDestroyed() hook, share the outer one) and frees the
/// lists retired meanwhile after releasing it. The lock is not held while a
/// detach waits for a tree's running notifications, so a callback that
/// attaches or detaches a logger meanwhile, on the ticking thread, only
/// waits for a few list swaps.
class LinkScope {
 public:
  LinkScope();
  ~LinkScope();
  LinkScope(const LinkScope&) = delete;
  LinkScope& operator=(const LinkScope&) = delete;

  // Called on t_link_scope, the outermost scope of the thread (the one that
  // holds the lock).
  /// Frees `list` (its retired_from set) once the lock is released and
  /// the list is unread.
  void retire(const ObserverList* list) noexcept;
  /// Waits, once the lock is released, until no notification of `context`
  /// runs. Allocates nothing: up to kAwaitedInPlace contexts are remembered
  /// in place; past them, the wait is made now, under the lock. That only
  /// happens out of memory, for a logger detached from more trees than that
  /// at once, and may then block for good if a callback on one of those
  /// trees' tick threads attaches or detaches a logger meanwhile (it waits
  /// for this lock inside the notification this waits for).
  void awaitReaders(TreeContext& context,
                    const std::shared_ptr<TreeContext>& keep) noexcept;

 private:
  static constexpr size_t kAwaitedInPlace = 8;

  std::unique_lock<std::mutex> lock_;
  const ObserverList* retired_ = nullptr;  // a chain through retired_next
  std::array<TreeContext*, kAwaitedInPlace> awaited_{};
  std::array<std::shared_ptr<TreeContext>, kAwaitedInPlace> awaited_keep_{};
  size_t awaited_count_ = 0;
};

}  // namespace BT::detail
