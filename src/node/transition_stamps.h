// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Reading the stamps of a batch of transitions (detail::TransitionStamps):
// raw TSC counts become the clock's time here, where an observer uses them,
// with the same arithmetic as the fast clock (util/fast_clock.h), so a
// batched stamp is the time point the change would have had if converted
// when it was recorded.
#pragma once

#include <chrono>
#include <cstdint>

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

/// Nanoseconds since the clock's epoch of TSC count `count`.
inline int64_t nanosecondsOfCount(const TransitionStamps& stamps,
                                  uint64_t count) noexcept {
  const auto scaled =
      static_cast<unsigned __int128>(count - stamps.base_tsc) * stamps.mult;
  return stamps.base_ns + static_cast<int64_t>(scaled >> 32);
}

/// The time since the clock's epoch of TSC count `count`.
inline Duration timeOfCount(const TransitionStamps& stamps, uint64_t count) noexcept {
  return std::chrono::duration_cast<Duration>(
      std::chrono::nanoseconds(nanosecondsOfCount(stamps, count)));
}

/// The time since the clock's epoch of `transition`, whose stamp is a count
/// (stamps.tsc_counts).
inline Duration timeOfCount(const TransitionStamps& stamps,
                            const Transition& transition) noexcept {
  return timeOfCount(stamps,
                     static_cast<uint64_t>(transition.timestamp.time_since_epoch().count()));
}

/// Runs `loop(time_of)`, where `time_of(transition)` is the time of
/// `transition` since `origin` (a time since the clock's epoch): an
/// observer's loop is instantiated once per kind of stamp, so the loop over
/// counts tests nothing per change, and it reads the scale from a local copy
/// with the origin folded in (the loop writes through pointers, so a
/// reference would be reloaded on every change).
template <typename Loop>
void withTimeOf(const TransitionStamps& stamps, Duration origin, Loop&& loop) {
  if (stamps.tsc_counts) {
    TransitionStamps scale = stamps;
    scale.base_ns -= std::chrono::duration_cast<std::chrono::nanoseconds>(origin).count();
    loop([scale](const Transition& t) { return timeOfCount(scale, t); });
  } else {
    loop([origin](const Transition& t) { return t.timestamp.time_since_epoch() - origin; });
  }
}

/// The time since the clock's epoch of `transition`, whatever its stamp.
inline Duration timeOf(const TransitionStamps& stamps,
                       const Transition& transition) noexcept {
  return stamps.tsc_counts ? timeOfCount(stamps, transition)
                           : transition.timestamp.time_since_epoch();
}

}  // namespace BT::detail
