// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/clock.h"

#include "util/fast_clock.h"

#include <memory>

namespace BT::detail {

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

std::chrono::nanoseconds SteadyClock::observerNow() const { return fastSteadyNow(); }

TimePoint SteadyClock::toTimePoint(std::chrono::nanoseconds t) const {
  return TimePoint(std::chrono::duration_cast<TimePoint::duration>(t + wall_offset_));
}

bool SteadyClock::waitUntil(std::condition_variable& cv, std::unique_lock<std::mutex>& lock,
                            std::chrono::nanoseconds deadline) const {
  const std::chrono::steady_clock::time_point until(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(deadline));
  return cv.wait_until(lock, until) == std::cv_status::no_timeout;
}

const std::shared_ptr<SteadyClock>& SteadyClock::shared() {
  static const std::shared_ptr<SteadyClock> instance = std::make_shared<SteadyClock>();
  return instance;
}

}  // namespace BT::detail
