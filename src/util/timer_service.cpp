// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/timer_service.h"

#include <algorithm>
#include <atomic>
#include <new>
#include <utility>

#include "behaviortree_cpp/utils/timer_queue.h"
#include "util/start_thread.h"

namespace BT::detail {

namespace {
std::atomic<uint64_t> g_next_unique_id{1};
}  // namespace

TimerService::TimerService(std::shared_ptr<const TreeClock> clock,
                           bool process_unique_ids)
    : clock_(std::move(clock)), process_unique_ids_(process_unique_ids) {}

TimerService::~TimerService() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    timers_.clear();
    deadlines_.clear();
    aborted_.clear();
  }
  cv_.notify_all();
  if (thread_.joinable()) {
    thread_.join();
  }
}

void TimerService::ensureThread() {
  if (!thread_.joinable()) {
    // Delay, Sleep and Timeout arm their first timer in a tick, whose error
    // names the node; a TimerQueue in its add(). Named after the public
    // class both know.
    thread_ = startThread("TimerQueue", "timer", [this] { run(); });
  }
}

uint64_t TimerService::add(std::chrono::milliseconds delay, Handler handler) {
  constexpr std::chrono::milliseconds kLongestDelay = std::chrono::hours(24 * 365 * 10);
  const auto deadline =
      clock_->now() + std::chrono::nanoseconds(std::min(delay, kLongestDelay));
  uint64_t id = 0;
  Handler dropped;  // destroyed after the lock is released: its captures may call back
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = process_unique_ids_ ? g_next_unique_id.fetch_add(1, std::memory_order_relaxed)
                             : next_id_++;
    if (draining_ && running_aborted_ && std::this_thread::get_id() == thread_.get_id()) {
      // Armed by a handler that was itself called aborted while the queue
      // is destroyed: dropped uncalled, as in 4.x. Called aborted, a handler
      // re-arming whatever it is told would run for ever; armed as a timer,
      // a due one fired before drain() could see the queue idle, and armed
      // again, for ever too (a 0 ms period).
      dropped = std::move(handler);
      return id;
    }
    if (draining_) {
      // The queue is being destroyed, and its destructor promises every
      // handler a call: one a handler arms now is called aborted, as if it
      // were cancelled at once (armed as a timer, drain() could return with
      // it pending and the destructor dropped it uncalled).
      aborted_.push_back({id, std::move(handler), true});
      try {
        ensureThread();
      } catch (...) {
        aborted_.pop_back();
        throw;
      }
      cv_.notify_all();
      return id;
    }
    if (!spare_timers_.empty() && !spare_deadlines_.empty()) {
      TimerMap::node_type timer = std::move(spare_timers_.back());
      spare_timers_.pop_back();
      timer.key() = std::make_pair(deadline, id);
      timer.mapped() = std::move(handler);
      timers_.insert(std::move(timer));
    } else {
      timers_.emplace(std::make_pair(deadline, id), std::move(handler));
    }
    // Armed whole or not at all: out of memory for the deadline's entry (a
    // rehash) or the thread, the timer is taken back, as the caller is told
    // it was not armed (it fired later, with what it captured maybe gone).
    try {
      if (!spare_deadlines_.empty()) {
        DeadlineMap::node_type entry = std::move(spare_deadlines_.back());
        spare_deadlines_.pop_back();
        entry.key() = id;
        entry.mapped() = deadline;
        deadlines_.insert(std::move(entry));
      } else {
        deadlines_.emplace(id, deadline);
      }
      ensureThread();
    } catch (...) {
      deadlines_.erase(id);
      timers_.erase(std::make_pair(deadline, id));
      throw;
    }
  }
  cv_.notify_all();
  return id;
}

namespace {
// The spare map nodes are a cache: out of memory for the list, the node is
// freed instead (on the timer thread, a bad_alloc ended the program).
template <typename Node>
void keepSpare(std::vector<Node>& spares, Node&& node) {
  constexpr size_t kMaxSpare = 64;  // what a tree's timed nodes plausibly arm at once
  if (spares.size() < kMaxSpare) {
    try {
      spares.push_back(std::move(node));
    } catch (const std::bad_alloc&) {  // NOLINT(bugprone-empty-catch): see above
    }
  }
}
}  // namespace

void TimerService::removeTimer(TimerMap::iterator timer, DeadlineMap::iterator deadline) {
  if (timer != timers_.end()) {
    TimerMap::node_type node = timers_.extract(timer);
    node.mapped() = nullptr;  // the handler's captures go now, not at the next add()
    keepSpare(spare_timers_, std::move(node));
  }
  if (deadline != deadlines_.end()) {
    keepSpare(spare_deadlines_, deadlines_.extract(deadline));
  }
}

void TimerService::waitIdle(std::unique_lock<std::mutex>& lock, uint64_t id) {
  if (std::this_thread::get_id() == thread_.get_id()) {
    return;  // cancelling from inside a handler: do not wait for ourselves
  }
  cv_idle_.wait(lock, [&] { return running_id_ != id; });
}

size_t TimerService::cancel(uint64_t id, bool notify, bool wait_running) {
  std::unique_lock<std::mutex> lock(mutex_);
  size_t removed = 0;
  auto it = deadlines_.find(id);
  if (it != deadlines_.end()) {
    auto node = timers_.find(std::make_pair(it->second, id));
    if (node != timers_.end() && notify) {
      // The handler moves only once its place exists: out of memory, the
      // timer stays armed with it (a moved-out handler was called empty).
      aborted_.push_back({id, nullptr, true});
      aborted_.back().handler = std::move(node->second);
    }
    removeTimer(node, it);
    removed = 1;
  }
  if (removed != 0 && notify) {
    cv_.notify_all();
  }
  if (removed != 0) {
    // A clockAdvanced() may be waiting for this timer, made due by the
    // advance: with it gone, nothing is due, and the timer thread, which
    // never sees it, would not wake the waiter (a ManualClock's advance()
    // on another thread hung for good when a Timeout cancelled its timer
    // as its child completed).
    cv_idle_.notify_all();
  }
  if (wait_running && running_id_ == id) {
    waitIdle(lock, id);
  }
  return removed;
}

size_t TimerService::cancelAll(bool notify, bool wait_running) {
  std::unique_lock<std::mutex> lock(mutex_);
  const size_t removed = timers_.size();
  if (notify) {
    // One timer at a time, each removed once its handler moved: out of
    // memory part-way, the others stay armed, with their handlers.
    while (!timers_.empty()) {
      const auto first = timers_.begin();
      aborted_.push_back({first->first.second, nullptr, true});  // as in cancel()
      aborted_.back().handler = std::move(first->second);
      deadlines_.erase(first->first.second);
      timers_.erase(first);
    }
  }
  timers_.clear();
  deadlines_.clear();
  if (notify && removed != 0) {
    cv_.notify_all();
  }
  if (removed != 0) {
    cv_idle_.notify_all();  // as in cancel(): a clockAdvanced() may wait for them
  }
  if (wait_running && running_id_ != 0 && std::this_thread::get_id() != thread_.get_id()) {
    cv_idle_.wait(lock, [&] { return running_id_ == 0; });
  }
  return removed;
}

void TimerService::drain() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    draining_ = true;  // from now on add() aborts what it is given
  }
  cancelAll(true, false);
  std::unique_lock<std::mutex> lock(mutex_);
  if (std::this_thread::get_id() == thread_.get_id()) {
    return;  // the loop runs the aborted handlers after this one
  }
  cv_idle_.wait(lock, [&] { return stop_ || (running_id_ == 0 && aborted_.empty()); });
}

void TimerService::clockAdvanced(std::chrono::nanoseconds now) {
  std::unique_lock<std::mutex> lock(mutex_);
  // Only a thread with a timer now due has work: every advance woke every
  // tree's timer thread, and with a thousand trees on one clock (their
  // threads idle) each step of virtual time cost a thousand wake-ups.
  if (!timers_.empty() && timers_.begin()->first.first <= now) {
    cv_.notify_all();
  }
  if (std::this_thread::get_id() == thread_.get_id()) {
    return;  // advanced from inside a handler: the loop picks the rest up
  }
  cv_idle_.wait(lock, [&] {
    return stop_ || (running_id_ == 0 && aborted_.empty() &&
                     (timers_.empty() || timers_.begin()->first.first > now));
  });
}

void TimerService::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (!aborted_.empty()) {
      Pending item = std::move(aborted_.front());
      aborted_.pop_front();
      running_id_ = item.id;
      running_aborted_ = true;
      lock.unlock();
      if (item.handler) {  // cannot be empty; a call would end the program
        item.handler(true);
      }
      // Its captures go before the lock is taken again: one whose destructor
      // calls back into the queue (cancel, add) would lock it twice.
      item.handler = nullptr;
      lock.lock();
      running_id_ = 0;
      running_aborted_ = false;
      cv_idle_.notify_all();
      continue;
    }
    if (timers_.empty()) {
      cv_.wait(lock);
      continue;
    }
    auto first = timers_.begin();
    const auto deadline = first->first.first;
    if (clock_->now() < deadline) {
      clock_->waitUntil(cv_, lock, deadline);
      continue;  // re-examine: the set of timers or the clock may have changed
    }
    const uint64_t id = first->first.second;
    Handler handler = std::move(first->second);
    removeTimer(first, deadlines_.find(id));
    running_id_ = id;
    lock.unlock();
    if (handler) {  // cannot be empty; a call would end the program
      handler(false);
    }
    handler = nullptr;  // as above: its captures go outside the lock
    lock.lock();
    running_id_ = 0;
    cv_idle_.notify_all();
  }
}

// ---- the public TimerQueue<> template forwards here

std::shared_ptr<TimerService> makeSteadyTimerService() {
  return std::make_shared<TimerService>(SteadyClock::shared());
}

uint64_t timerServiceAdd(TimerService& service, std::chrono::milliseconds delay,
                         std::function<void(bool)> handler) {
  return service.add(delay, std::move(handler));
}

size_t timerServiceCancel(TimerService& service, uint64_t id) {
  return service.cancel(id, true, false);
}

size_t timerServiceCancelAll(TimerService& service) { return service.cancelAll(true, false); }

void timerServiceDrain(TimerService& service) { service.drain(); }

}  // namespace BT::detail
