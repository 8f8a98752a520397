// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The time of the tick in progress on this thread. Blackboard writes stamp
// entries with it instead of reading a clock per write (a clock read costs
// more than the rest of a port write); the tick loop sets it once per tick.
#pragma once

#include <chrono>
#include <cstdint>

#include <typeinfo>

#include "util/clock.h"
#include "util/fast_clock.h"

namespace BT::detail {

// __thread (not thread_local): plain data needs no per-access initialisation
// check. initial-exec: the library is linked at start-up, so these sit in the
// static TLS block and each access is one fs-relative instruction.
extern __thread const Clock* tls_tick_clock __attribute__((tls_model("initial-exec")));
extern __thread bool tls_tick_time_valid __attribute__((tls_model("initial-exec")));
extern __thread int64_t tls_tick_time_ns __attribute__((tls_model("initial-exec")));

/// While alive, blackboard writes on this thread are stamped with `clock`'s
/// time, read at the first write and reused for the rest of the tick (a tick
/// that writes nothing reads no clock). Nests.
class TickTimeScope {
 public:
  explicit TickTimeScope(const Clock& clock)
      : previous_clock_(tls_tick_clock), previous_valid_(tls_tick_time_valid),
        previous_time_(tls_tick_time_ns) {
    tls_tick_clock = &clock;
    tls_tick_time_valid = false;
  }
  ~TickTimeScope() {
    tls_tick_clock = previous_clock_;
    tls_tick_time_valid = previous_valid_;
    tls_tick_time_ns = previous_time_;
  }
  TickTimeScope(const TickTimeScope&) = delete;
  TickTimeScope& operator=(const TickTimeScope&) = delete;

 private:
  const Clock* previous_clock_;
  bool previous_valid_;
  int64_t previous_time_;
};

/// `clock.toTimePoint(clock.observerNow())`, with the default clock's two
/// virtual calls replaced by the inline TSC read (observers take one per
/// status change).
inline TimePoint observerTimePoint(const Clock& clock) noexcept {
  if (typeid(clock) == typeid(SteadyClock)) {
    const auto& steady = static_cast<const SteadyClock&>(clock);
    return TimePoint(std::chrono::duration_cast<TimePoint::duration>(fastSteadyNow() +
                                                                     steady.wallOffset()));
  }
  return clock.toTimePoint(clock.observerNow());
}

/// The time of the tick in progress on this thread (see TickTimeScope), or
/// the steady clock's time outside a tick.
inline std::chrono::nanoseconds currentTickTime() noexcept {
  if (tls_tick_clock != nullptr) {
    if (!tls_tick_time_valid) {
      // The default clock's time without the virtual call; a ManualClock's
      // (or any other clock's) own observerNow().
      tls_tick_time_ns = typeid(*tls_tick_clock) == typeid(SteadyClock)
                             ? fastSteadyNow().count()
                             : tls_tick_clock->observerNow().count();
      tls_tick_time_valid = true;
    }
    return std::chrono::nanoseconds(tls_tick_time_ns);
  }
  return fastSteadyNow();  // the same source as inside a tick
}

}  // namespace BT::detail
