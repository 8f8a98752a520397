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

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "node/tree_context.h"

namespace BT::detail {

struct ObserverList {
  std::vector<StatusObserver*> observers;
};

extern std::mutex g_observer_edit_mutex;  // serialises list swaps (attach/detach are rare)

// Serialises the two ends of a node-observer link: a node's destruction
// (TreeNode::forgetObservers) and a logger attaching to or detaching from its
// nodes. A tree and its logger may be destroyed at once on two threads; each
// side calls the other, so neither may be freed while the other is at work.
// Taken before g_observer_edit_mutex. A detach holds it while it waits for
// the running notifications of the node's tree to end: a callback that
// attaches or detaches a logger while another thread detaches one would wait
// for it in turn (rare; not seen in any probe).
extern std::mutex g_observer_link_mutex;

// Depth of notifications running on this thread: a detach from inside a
// callback must not wait for its own notification to end. __thread with
// initial-exec: one fs-relative access, not a __tls_get_addr call per
// transition (the library is loaded at start-up, see util/tick_time.h).
extern __thread int t_notification_depth __attribute__((tls_model("initial-exec")));

class NotificationScope {
 public:
  explicit NotificationScope(TreeContext& context) : context_(context) {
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
  TreeContext& context_;
};

/// Replaces the list in `slot` by `edit(copy of the list)` and frees the old
/// list once no notification of `context` can be reading it.
template <typename Edit>
void editObserverList(std::atomic<const ObserverList*>& slot, TreeContext& context,
                      Edit&& edit) {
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
    // Called from a callback: our own notification may be iterating `old`.
    // Keeping a few bytes is better than freeing memory in use.
    return;
  }
  while (context.notifications_running.load(std::memory_order_seq_cst) != 0) {
    std::this_thread::yield();
  }
  delete old;
}

}  // namespace BT::detail
