// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The time of the tick in progress on this thread. Blackboard writes stamp
// entries with it instead of reading a clock per write (a clock read costs
// more than the rest of a port write); the tick loop sets it once per tick.
#pragma once

#include <chrono>

#include "util/clock.h"

namespace BT::detail {

/// While alive, blackboard writes on this thread are stamped with `clock`'s
/// time, read at the first write and reused for the rest of the tick (a tick
/// that writes nothing reads no clock). Nests.
class TickTimeScope {
 public:
  explicit TickTimeScope(const Clock& clock);
  ~TickTimeScope();
  TickTimeScope(const TickTimeScope&) = delete;
  TickTimeScope& operator=(const TickTimeScope&) = delete;

 private:
  const Clock* previous_clock_;
  bool previous_valid_;
  std::chrono::nanoseconds previous_time_;
};

/// The time of the tick in progress on this thread (see TickTimeScope), or
/// the steady clock's time outside a tick.
std::chrono::nanoseconds currentTickTime() noexcept;

}  // namespace BT::detail
