// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The time of the tick in progress on this thread. Blackboard writes stamp
// entries with it instead of reading a clock per write (a clock read costs
// more than the rest of a port write); the tick loop sets it once per tick.
#pragma once

#include <chrono>
#include <cstdint>

#include "util/clock.h"
#include "util/fast_clock.h"

namespace BT::detail {

// __thread (not thread_local): plain data needs no per-access initialisation
// check. initial-exec: the library is linked at start-up, so these sit in the
// static TLS block and each access is one fs-relative instruction.
// One struct, not three variables: one TLS offset to load, and a scope
// saves and restores it with plain moves.
struct TickTime {
  const Clock* clock;  // null outside a tick
  int64_t time_ns;
  bool valid;          // time_ns was read during this tick
  bool steady;         // clock is a SteadyClock: read the TSC, no virtual call
};
extern __thread TickTime tls_tick_time __attribute__((tls_model("initial-exec")));

/// While alive, blackboard writes on this thread are stamped with `clock`'s
/// time, read at the first write and reused for the rest of the tick (a tick
/// that writes nothing reads no clock). Nests.
class TickTimeScope {
 public:
  /// `steady`: `clock` is exactly a SteadyClock (the tree context knows it,
  /// so that the first write of a tick does not compare type_infos).
  TickTimeScope(const Clock& clock, bool steady) : previous_(tls_tick_time) {
    TickTime& current = tls_tick_time;
    current.clock = &clock;
    current.valid = false;
    current.steady = steady;
  }
  ~TickTimeScope() { tls_tick_time = previous_; }
  TickTimeScope(const TickTimeScope&) = delete;
  TickTimeScope& operator=(const TickTimeScope&) = delete;

 private:
  TickTime previous_;
};

/// `clock.toTimePoint(clock.observerNow())`, with the default clock's two
/// virtual calls replaced by the inline TSC read (observers take one per
/// status change).
inline TimePoint observerTimePoint(const Clock& clock) noexcept {
  if (isExactlySteadyClock(clock)) {
    const auto& steady = static_cast<const SteadyClock&>(clock);
    return TimePoint(std::chrono::duration_cast<TimePoint::duration>(fastSteadyNow() +
                                                                     steady.wallOffset()));
  }
  return clock.toTimePoint(clock.observerNow());
}

/// The time of the tick in progress on this thread (see TickTimeScope), or
/// the steady clock's time outside a tick.
inline std::chrono::nanoseconds currentTickTime() noexcept {
  TickTime& tick = tls_tick_time;
  if (tick.clock != nullptr) {
    if (!tick.valid) {
      // The default clock's time without the virtual call; a ManualClock's
      // (or any other clock's) own observerNow().
      tick.time_ns =
          tick.steady ? fastSteadyNow().count() : tick.clock->observerNow().count();
      tick.valid = true;
    }
    return std::chrono::nanoseconds(tick.time_ns);
  }
  return fastSteadyNow();  // the same source as inside a tick
}

}  // namespace BT::detail
