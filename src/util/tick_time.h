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

struct TickTime {
  const TreeClock* clock;  // the tree's clock
  int64_t time_ns;
  bool valid;          // time_ns was read during this tick
  bool steady;         // clock is a SteadyClock: read the TSC, no virtual call
  uint32_t ticking;    // scopes of this record alive, on any level of nesting
};

// The tick in progress on this thread, or null. A pointer to the tree's own
// TickTime (in its TreeContext, where clock and steady are set once), so a
// tick sets one pointer and one flag instead of copying the struct in and
// out. __thread (not thread_local): plain data needs no per-access
// initialisation check. initial-exec: the library is linked at start-up, so
// it sits in the static TLS block and each access is one fs-relative
// instruction.
extern __thread TickTime* tls_tick_time __attribute__((tls_model("initial-exec")));

/// While alive, blackboard writes on this thread are stamped with `tick`'s
/// clock's time, read at the first write and reused for the rest of the tick
/// (a tick that writes nothing reads no clock). Nests: a node may tick
/// another tree (its own TickTime), or, re-entrantly, its own tree (the
/// inner tick starts a new time stamp, which the outer one then keeps).
class TickTimeScope {
 public:
  explicit TickTimeScope(TickTime& tick) : tick_(tick), previous_(tls_tick_time) {
    tick.valid = false;
    tick.ticking++;
    tls_tick_time = &tick;
  }
  ~TickTimeScope() {
    tick_.ticking--;
    tls_tick_time = previous_;
  }
  TickTimeScope(const TickTimeScope&) = delete;
  TickTimeScope& operator=(const TickTimeScope&) = delete;

 private:
  TickTime& tick_;
  TickTime* previous_;
};

/// `clock.toTimePoint(clock.observerNow())`, with the default clock's two
/// virtual calls replaced by the inline TSC read (observers take one per
/// status change).
inline TimePoint observerTimePoint(const TreeClock& clock) noexcept {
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
  TickTime* current = tls_tick_time;
  if (current != nullptr) {
    TickTime& tick = *current;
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
