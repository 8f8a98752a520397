// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// One background thread running timed callbacks for a whole tree (Sleep,
// Delay, Timeout and TestNode share it), instead of a thread per node.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

#include "util/clock.h"

namespace BT::detail {

class TimerService final : public ClockListener {
 public:
  using Handler = std::function<void(bool aborted)>;

  /// With `process_unique_ids`, ids come from one counter shared by every
  /// such service of the process (a tree's: a node may hold the id of a
  /// timer of its tree's previous service, after setClock or a kept node's
  /// new service, and cancels it before arming the next; a per-service
  /// count would give that id to another node's pending timer). Without
  /// it, ids count from 1 per service (the public TimerQueue, as in 4.x).
  explicit TimerService(std::shared_ptr<const TreeClock> clock,
                        bool process_unique_ids = false);
  /// Drops pending timers without calling them and joins the thread.
  ~TimerService();

  TimerService(const TimerService&) = delete;
  TimerService& operator=(const TimerService&) = delete;

  /// Calls `handler(false)` on the timer thread once `delay` of the clock has
  /// passed; a delay above ten years is ten years. Returns the timer's id
  /// (never 0). Thread-safe. Milliseconds, as every caller counts them: the
  /// conversion to the clock's nanoseconds happens here, after the clamp
  /// (near their maximum, milliseconds overflow nanoseconds).
  uint64_t add(std::chrono::milliseconds delay, Handler handler);

  /// Removes a pending timer; with `notify` its handler is called with
  /// aborted=true on the timer thread. With `wait_running`, when this
  /// returns the handler of `id` is not running (unless called from the
  /// handler itself), so the owner may be destroyed; without it (the public
  /// TimerQueue, asynchronous as in 4.x) a handler already running may
  /// still be. Returns 1 if the timer was pending. Thread-safe.
  size_t cancel(uint64_t id, bool notify, bool wait_running = true);
  size_t cancelAll(bool notify, bool wait_running = true);

  /// Cancels every timer, then returns once each handler has been called
  /// (the cancelled ones, and those armed from now on, with aborted=true,
  /// but for one armed by a handler called aborted, which is dropped)
  /// and none is running: what
  /// destroying the public TimerQueue does (4.x joins its thread after
  /// running them). From a handler it cannot wait for itself, and returns
  /// once the others are done.
  void drain();

  /// A manual clock moved to `now`: runs the timers that became due and
  /// returns when they have run (immediately when called from a handler).
  void clockAdvanced(std::chrono::nanoseconds now) override;

  const TreeClock& clock() const { return *clock_; }

 private:
  struct Pending {
    uint64_t id;
    Handler handler;
    bool aborted;
  };
  using TimerMap = std::map<std::pair<std::chrono::nanoseconds, uint64_t>, Handler>;
  using DeadlineMap = std::unordered_map<uint64_t, std::chrono::nanoseconds>;

  void run();
  void ensureThread();  // REQUIRES: mutex_ held
  void waitIdle(std::unique_lock<std::mutex>& lock, uint64_t id);
  // Removing a timer keeps its two container nodes for the next add(): a
  // node that arms a timer on every run (Timeout, Delay) then allocates
  // only for its first ones. REQUIRES: mutex_ held.
  void removeTimer(TimerMap::iterator timer, DeadlineMap::iterator deadline);

  std::shared_ptr<const TreeClock> clock_;
  std::mutex mutex_;
  std::condition_variable cv_;       // work arrived / clock changed / stop
  std::condition_variable cv_idle_;  // a handler finished
  // Ordered by (deadline, id) so equal deadlines fire in creation order.
  TimerMap timers_;
  DeadlineMap deadlines_;
  std::vector<TimerMap::node_type> spare_timers_;
  std::vector<DeadlineMap::node_type> spare_deadlines_;
  // Cancelled with notify, to call on the thread, first in first out (a
  // deque: popped one by one, a vector's erase at the front made the drain
  // of n cancelled timers quadratic).
  std::deque<Pending> aborted_;
  uint64_t next_id_ = 1;
  bool process_unique_ids_;
  uint64_t running_id_ = 0;
  bool stop_ = false;
  bool draining_ = false;  // drain() began: add() queues its handler as aborted
  bool running_aborted_ = false;  // the running handler was called with aborted=true
  std::thread thread_;
};

}  // namespace BT::detail
