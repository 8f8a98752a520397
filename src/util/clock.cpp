// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/clock.h"

#include <algorithm>
#include <memory>

#include "util/fast_clock.h"

namespace BT {

//---------------------------------------------------------------- SteadyClock

SteadyClock::SteadyClock() {
  const auto system_now = std::chrono::system_clock::now().time_since_epoch();
  const auto steady_now = std::chrono::steady_clock::now().time_since_epoch();
  wall_offset_ = std::chrono::duration_cast<std::chrono::nanoseconds>(system_now) -
                 std::chrono::duration_cast<std::chrono::nanoseconds>(steady_now);
}

std::chrono::nanoseconds SteadyClock::now() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::steady_clock::now().time_since_epoch());
}

std::chrono::nanoseconds SteadyClock::observerNow() const {
  return detail::fastSteadyNow();
}

TimePoint SteadyClock::toTimePoint(std::chrono::nanoseconds t) const {
  return TimePoint(std::chrono::duration_cast<TimePoint::duration>(t + wall_offset_));
}

bool SteadyClock::waitUntil(std::condition_variable& cv,
                            std::unique_lock<std::mutex>& lock,
                            std::chrono::nanoseconds deadline) const {
  const std::chrono::steady_clock::time_point until(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(deadline));
  return cv.wait_until(lock, until) == std::cv_status::no_timeout;
}

const std::shared_ptr<SteadyClock>& SteadyClock::shared() {
  static const std::shared_ptr<SteadyClock> instance = std::make_shared<SteadyClock>();
  return instance;
}

//---------------------------------------------------------------- ManualClock

ManualClock::ManualClock(TimePoint origin) : origin_(origin) {}

std::chrono::nanoseconds ManualClock::now() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return now_;
}

TimePoint ManualClock::toTimePoint(std::chrono::nanoseconds t) const {
  return origin_ + std::chrono::duration_cast<TimePoint::duration>(t);
}

bool ManualClock::waitUntil(std::condition_variable& cv,
                            std::unique_lock<std::mutex>& lock,
                            std::chrono::nanoseconds deadline) const {
  if (now() >= deadline) {
    return false;
  }
  // Listeners (timer threads) are notified by advance() under their own
  // mutex; the bounded wait is the safety net of any other waiter.
  cv.wait_for(lock, std::chrono::milliseconds(10));
  return now() < deadline;
}

void ManualClock::addListener(std::weak_ptr<detail::ClockListener> listener) const {
  std::lock_guard<std::mutex> lock(mutex_);
  listeners_.push_back(std::move(listener));
}

void ManualClock::advance(std::chrono::nanoseconds delta) {
  // The listeners are called outside the lock, from a copy. The copy goes
  // into a per-thread buffer that keeps its capacity, so a test loop that
  // advances the clock every tick allocates nothing; a listener that
  // advances the clock again (re-entrant call) gets a buffer of its own.
  // initial-exec: no __tls_get_addr call per advance (see util/tick_time.h).
  thread_local std::vector<std::shared_ptr<detail::ClockListener>> reused_buffer
      __attribute__((tls_model("initial-exec")));
  thread_local bool buffer_in_use __attribute__((tls_model("initial-exec"))) = false;
  std::vector<std::shared_ptr<detail::ClockListener>> own_buffer;
  const bool reuse = !buffer_in_use;
  auto& listeners = reuse ? reused_buffer : own_buffer;
  buffer_in_use = true;
  std::chrono::nanoseconds now{0};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (delta.count() > 0) {
      now_ += delta;
    }
    now = now_;
    // Drop the listeners of destroyed trees while collecting the others.
    auto alive = listeners_.begin();
    for (auto& weak : listeners_) {
      if (auto listener = weak.lock()) {
        listeners.push_back(std::move(listener));
        *alive++ = weak;
      }
    }
    listeners_.erase(alive, listeners_.end());
  }
  struct Release {
    std::vector<std::shared_ptr<detail::ClockListener>>& listeners;
    bool reuse;
    ~Release() {
      listeners.clear();
      if (reuse) {
        buffer_in_use = false;
      }
    }
  } release{listeners, reuse};
  for (const auto& listener : listeners) {
    listener->clockAdvanced(now);
  }
}

}  // namespace BT
