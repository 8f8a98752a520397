// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>

namespace BT {

namespace detail {
class TimerService;
std::shared_ptr<TimerService> makeSteadyTimerService();
uint64_t timerServiceAdd(TimerService& service, std::chrono::milliseconds delay,
                         std::function<void(bool)> handler);
size_t timerServiceCancel(TimerService& service, uint64_t id);
size_t timerServiceCancelAll(TimerService& service);
void timerServiceDrain(TimerService& service);
}  // namespace detail

/// Runs handlers after a delay on one background thread. A cancelled
/// handler is still called, with aborted=true. Thread-safe. The template
/// parameters are kept for source compatibility; deadlines use the steady clock.
template <typename Clock = std::chrono::steady_clock,
          typename Duration = std::chrono::steady_clock::duration>
class TimerQueue {
 public:
  TimerQueue() : service_(detail::makeSteadyTimerService()) {}
  /// Cancels every pending timer and returns once every handler has been
  /// called (the cancelled ones with aborted=true, as are those a running
  /// handler arms meanwhile; one armed from an aborted call is dropped).
  ~TimerQueue() { detail::timerServiceDrain(*service_); }
  TimerQueue(const TimerQueue&) = delete;
  TimerQueue& operator=(const TimerQueue&) = delete;

  /// Calls `handler(false)` after `delay`; returns an id for cancel().
  uint64_t add(std::chrono::milliseconds delay, std::function<void(bool)> handler) {
    return detail::timerServiceAdd(*service_, delay, std::move(handler));
  }

  /// Cancels a pending timer (its handler gets aborted=true, on the queue's
  /// thread). Returns 1 if it was pending, 0 if it had already fired.
  /// Asynchronous, as in 4.x: it does not wait for a handler that is running.
  size_t cancel(uint64_t id) { return detail::timerServiceCancel(*service_, id); }

  /// Cancels every pending timer, without waiting for one that is running.
  /// Returns how many were pending.
  size_t cancelAll() { return detail::timerServiceCancelAll(*service_); }

 private:
  std::shared_ptr<detail::TimerService> service_;
};

}  // namespace BT
