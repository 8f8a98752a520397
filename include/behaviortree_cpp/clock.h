// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Canopy extension: the time source of a tree. Every timed behaviour of a
// tree (Sleep, Delay, Timeout, TestNode delays, the sleep of
// tickWhileRunning, blackboard time stamps, logger time stamps) reads the
// clock of its tree. SteadyClock is the default; ManualClock moves only when
// told, so a test of a tree with a 10-minute timeout runs in microseconds,
// deterministically:
//
//   auto clock = std::make_shared<BT::ManualClock>();
//   factory.setClock(clock);
//   auto tree = factory.createTreeFromText(xml);
//   tree.tickOnce();                         // Timeout starts its timer
//   clock->advance(std::chrono::minutes(10)); // the timer fires before this returns
//   tree.tickOnce();                         // FAILURE: timed out
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <vector>

#include "behaviortree_cpp/basic_types.h"

namespace BT {

namespace detail {
/// Told when a manual clock moves (the timer thread of a tree).
class ClockListener {
 public:
  /// Returns once every timer due at `now` has run.
  virtual void clockAdvanced(std::chrono::nanoseconds now) = 0;

 protected:
  ~ClockListener() = default;
};
}  // namespace detail

/// The time source of a tree (Tree::setClock). Not named `Clock`: 4.x has no
/// such name in BT, and programs written for it declare their own `Clock`
/// next to `using namespace BT;` (the name was ambiguous there).
class TreeClock {
 public:
  virtual ~TreeClock() = default;

  /// Monotonic time since an arbitrary origin. Thread-safe.
  virtual std::chrono::nanoseconds now() const = 0;

  /// now() for observer time stamps (one per status transition): may use a
  /// cheaper counter, in the same time base. Thread-safe.
  virtual std::chrono::nanoseconds observerNow() const { return now(); }

  /// `t` (a value of now()) as a wall-clock time point for observers.
  virtual TimePoint toTimePoint(std::chrono::nanoseconds t) const = 0;

  /// Blocks on `cv` (with `lock` held) until notified, or until now() reaches
  /// `deadline`. Returns false on timeout. May wake spuriously.
  virtual bool waitUntil(std::condition_variable& cv, std::unique_lock<std::mutex>& lock,
                         std::chrono::nanoseconds deadline) const = 0;

  /// Registers a timer thread to be told when the clock moves by hand.
  virtual void addListener(std::weak_ptr<detail::ClockListener> /*listener*/) const {}
};

/// std::chrono::steady_clock, shifted to the system clock for time points
/// (so that logged times are wall-clock times that never jump backwards).
class SteadyClock final : public TreeClock {
 public:
  SteadyClock();
  std::chrono::nanoseconds now() const override;
  /// A calibrated read of the CPU's time-stamp counter where it is invariant.
  std::chrono::nanoseconds observerNow() const override;
  TimePoint toTimePoint(std::chrono::nanoseconds t) const override;
  bool waitUntil(std::condition_variable& cv, std::unique_lock<std::mutex>& lock,
                 std::chrono::nanoseconds deadline) const override;

  /// One instance shared by every tree that uses the default clock.
  static const std::shared_ptr<SteadyClock>& shared();

  /// system_clock - steady_clock, as measured at construction: what
  /// toTimePoint() adds.
  std::chrono::nanoseconds wallOffset() const noexcept { return wall_offset_; }

 private:
  std::chrono::nanoseconds wall_offset_;  // system_clock - steady_clock
};

/// A clock that moves only when advance() is called. Thread-safe.
///
/// * Timers of trees using it (Sleep, Delay, Timeout, TestNode) fire when the
///   clock passes their deadline; advance() returns after they have run, so
///   the next tick sees their effect.
/// * Tree::sleep() (the pause of tickWhileRunning) advances the clock by the
///   requested time instead of waiting, unless a wake-up signal is pending.
///   While a ThreadedAction worker of the tree runs (real work, real time),
///   it waits up to that time for the worker's signal, and advances the
///   clock only if none came.
/// * Observers see `origin + now()` as time points (a logger attached before
///   Tree::setClock() keeps its own time line, docs/observability.md).
class ManualClock final : public TreeClock {
 public:
  explicit ManualClock(TimePoint origin = TimePoint{});

  std::chrono::nanoseconds now() const override;
  TimePoint toTimePoint(std::chrono::nanoseconds t) const override;
  bool waitUntil(std::condition_variable& cv, std::unique_lock<std::mutex>& lock,
                 std::chrono::nanoseconds deadline) const override;
  void addListener(std::weak_ptr<detail::ClockListener> listener) const override;

  /// Moves the clock forward by `delta` (negative values are ignored) and
  /// returns once the timers that became due have run.
  void advance(std::chrono::nanoseconds delta);

 private:
  TimePoint origin_;
  mutable std::mutex mutex_;
  std::chrono::nanoseconds now_{0};
  mutable std::vector<std::weak_ptr<detail::ClockListener>> listeners_;
};

}  // namespace BT
