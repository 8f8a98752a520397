// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The time source of a tree. Every timed behaviour (Delay, Timeout, Sleep,
// the sleep between ticks, blackboard and logger timestamps) reads the clock
// of the tree it belongs to, never std::chrono directly, so that a manual
// clock can replace the steady one in tests.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>

#include "behaviortree_cpp/basic_types.h"

namespace BT::detail {

class Clock {
 public:
  virtual ~Clock() = default;

  /// Monotonic time since an arbitrary origin. Thread-safe.
  virtual std::chrono::nanoseconds now() const = 0;

  /// now() for observer time stamps (one per status transition): may use a
  /// cheaper counter, in the same time base. Thread-safe.
  virtual std::chrono::nanoseconds observerNow() const { return now(); }

  /// `t` (a value of now()) as a wall-clock time point for observers.
  virtual TimePoint toTimePoint(std::chrono::nanoseconds t) const = 0;

  /// Blocks on `cv` (with `lock` held) until notified, or until now() reaches
  /// `deadline`. Returns false on timeout.
  virtual bool waitUntil(std::condition_variable& cv, std::unique_lock<std::mutex>& lock,
                         std::chrono::nanoseconds deadline) const = 0;
};

/// std::chrono::steady_clock, anchored to the system clock for time points.
class SteadyClock final : public Clock {
 public:
  SteadyClock();
  std::chrono::nanoseconds now() const override;
  std::chrono::nanoseconds observerNow() const override;
  TimePoint toTimePoint(std::chrono::nanoseconds t) const override;
  bool waitUntil(std::condition_variable& cv, std::unique_lock<std::mutex>& lock,
                 std::chrono::nanoseconds deadline) const override;

  /// One instance shared by every tree that uses the default clock.
  static const std::shared_ptr<SteadyClock>& shared();

 private:
  // system_clock minus steady_clock, measured once, so that time points are
  // wall-clock times that never jump backwards.
  std::chrono::nanoseconds wall_offset_;
};

}  // namespace BT::detail
