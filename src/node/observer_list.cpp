// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The observer lists' edits, their retirement once no notification reads
// them, and the removal that cannot fail (see node/observer_list.h).
#include "node/observer_list.h"

#include <algorithm>
#include <new>
#include <thread>

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

std::mutex g_observer_edit_mutex;
std::mutex g_observer_link_mutex;
__thread LinkScope* t_link_scope = nullptr;
__thread int t_notification_depth __attribute__((tls_model("initial-exec"))) = 0;
__thread const ObserverList* t_retired_in_notification
    __attribute__((tls_model("initial-exec"))) = nullptr;

namespace {

class DetachedObserver final : public StatusObserver {
 public:
  void onStatusChange(TimePoint /*timestamp*/, const TreeNode& /*node*/,
                      NodeStatus /*prev*/, NodeStatus /*status*/) override {}
  void onNodeDestroyed(const TreeNode& /*node*/) override {}
  bool batchesTransitions() const override { return true; }
};

// A static object, not one made on first use: the removal that needs it
// may run out of memory (its destructor is trivial, so a list still holding
// it at exit is harmless).
DetachedObserver g_detached_observer;

}  // namespace

StatusObserver* detachedObserver() noexcept { return &g_detached_observer; }

ObserverList::ObserverList(const std::vector<StatusObserver*>& from)
    : count(from.size()),
      slots(std::make_unique<std::atomic<StatusObserver*>[]>(from.size())) {
  for (size_t i = 0; i < count; ++i) {
    slots[i].store(from[i],
                   std::memory_order_relaxed);  // published by the holder's store
  }
}

bool ObserverList::contains(const StatusObserver* observer) const {
  for (size_t i = 0; i < count; ++i) {
    if (at(i) == observer) {
      return true;
    }
  }
  return false;
}

std::vector<StatusObserver*> ObserverList::snapshot() const {
  std::vector<StatusObserver*> observers;
  observers.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    StatusObserver* const observer = at(i);
    if (observer != detachedObserver()) {
      observers.push_back(observer);
    }
  }
  return observers;
}

size_t ObserverList::countOtherThan(const StatusObserver* observer) const {
  size_t others = 0;
  for (size_t i = 0; i < count; ++i) {
    const StatusObserver* const held = at(i);
    others += held != observer && held != detachedObserver() ? 1 : 0;
  }
  return others;
}

void ObserverList::overwriteInPlace(const StatusObserver* observer) const {
  for (size_t i = 0; i < count; ++i) {
    if (at(i) == observer) {
      slots[i].store(detachedObserver(), std::memory_order_seq_cst);
    }
  }
}

namespace {
void deleteChain(const ObserverList* list) noexcept {
  while (list != nullptr) {
    const ObserverList* const next = list->retired_next;
    delete list;  // (and its hold on its context)
    list = next;
  }
}
}  // namespace

void waitUntilUnread(TreeContext& context) noexcept {
  while (context.notifying()) {
    std::this_thread::yield();
  }
}

void retireObserverList(const ObserverList* old, TreeContext& context,
                        const std::shared_ptr<TreeContext>& keep) noexcept {
  old->retired_from = &context;
  old->retired_keep = keep;
  if (t_notification_depth > 0) {
    // Called from a callback: our own notification may be iterating `old`,
    // which is freed once it ends.
    old->retired_next = t_retired_in_notification;
    t_retired_in_notification = old;
    return;
  }
  if (t_link_scope != nullptr) {
    t_link_scope->retire(old);
    return;
  }
  waitUntilUnread(context);
  delete old;
}

void removeFromObserverList(std::atomic<const ObserverList*>& slot, TreeContext& context,
                            const StatusObserver* observer,
                            const std::shared_ptr<TreeContext>& keep) noexcept {
  const ObserverList* old = nullptr;
  {
    const std::lock_guard<std::mutex> lock(g_observer_edit_mutex);
    old = slot.load(std::memory_order_acquire);
    if (old == nullptr || !old->contains(observer)) {
      return;
    }
    try {
      std::unique_ptr<ObserverList> replacement;
      if (old->countOtherThan(observer) > 0) {
        std::vector<StatusObserver*> rest = old->snapshot();
        rest.erase(std::remove(rest.begin(), rest.end(), observer), rest.end());
        replacement = std::make_unique<ObserverList>(rest);
      }
      slot.store(replacement.release(), std::memory_order_seq_cst);
    } catch (const std::bad_alloc&) {
      // The list stays; readers find the placeholder where the observer was.
      old->overwriteInPlace(observer);
      old = nullptr;
    }
  }
  if (old != nullptr) {
    retireObserverList(old, context, keep);
    return;
  }
  // Overwritten in place: nothing to free, but a notification on another
  // thread may have loaded the observer just before.
  if (t_notification_depth > 0) {
    return;  // as for a retired list: our own notification is the reader
  }
  if (t_link_scope != nullptr) {
    t_link_scope->awaitReaders(context, keep);
    return;
  }
  waitUntilUnread(context);
}

void freeRetiredInNotification() noexcept {
  const ObserverList* const chain = t_retired_in_notification;
  t_retired_in_notification = nullptr;
  if (t_link_scope != nullptr) {
    for (const ObserverList* list = chain; list != nullptr;) {
      const ObserverList* const next = list->retired_next;
      t_link_scope->retire(list);
      list = next;
    }
    return;
  }
  // No notification of this thread runs any more; another thread's may.
  // Every wait before the first delete, as in ~LinkScope.
  for (const ObserverList* list = chain; list != nullptr; list = list->retired_next) {
    waitUntilUnread(*list->retired_from);
  }
  deleteChain(chain);
}

LinkScope::LinkScope() {
  if (t_link_scope == nullptr) {
    lock_ = std::unique_lock<std::mutex>(g_observer_link_mutex);
    t_link_scope = this;
  }
}

LinkScope::~LinkScope() {
  if (!lock_.owns_lock()) {
    return;
  }
  t_link_scope = nullptr;
  lock_.unlock();
  // Every wait before the first delete: a list may hold the last reference
  // to the context another one waits for.
  for (const ObserverList* list = retired_; list != nullptr; list = list->retired_next) {
    waitUntilUnread(*list->retired_from);
  }
  for (size_t i = 0; i < awaited_count_; ++i) {
    waitUntilUnread(*awaited_[i]);
  }
  deleteChain(retired_);
}

void LinkScope::retire(const ObserverList* list) noexcept {
  list->retired_next = retired_;
  retired_ = list;
}

void LinkScope::awaitReaders(TreeContext& context,
                             const std::shared_ptr<TreeContext>& keep) noexcept {
  for (size_t i = 0; i < awaited_count_; ++i) {
    if (awaited_[i] == &context) {
      if (!awaited_keep_[i]) {
        awaited_keep_[i] = keep;
      }
      return;
    }
  }
  if (awaited_count_ < kAwaitedInPlace) {
    awaited_[awaited_count_] = &context;
    awaited_keep_[awaited_count_] = keep;
    awaited_count_++;
    return;
  }
  waitUntilUnread(context);
}

}  // namespace BT::detail
