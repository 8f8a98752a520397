// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The steady clock's time from the TSC: a few instructions instead of a
// clock_gettime call, for the time stamps of observers and blackboard
// writes. Inline, because it is read once per tick that writes.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

#if defined(__x86_64__)
#include <x86intrin.h>
#endif

namespace BT::detail {

/// TSC -> steady_clock nanoseconds: ns = base_ns + ((tsc - base_tsc) * mult) >> 32.
/// Measured once, at the first read (fast_clock.cpp).
struct TscScale {
  std::atomic<bool> ready{false};
  bool usable = false;
  uint64_t base_tsc = 0;
  int64_t base_ns = 0;
  uint64_t mult = 0;
};
extern TscScale g_tsc_scale;

/// The first read (measures the TSC rate), or the steady clock itself when
/// the TSC cannot be used.
std::chrono::nanoseconds steadyNowSlow() noexcept;

inline std::chrono::nanoseconds fastSteadyNow() noexcept {
#if defined(__x86_64__)
  const TscScale& scale = g_tsc_scale;
  if (__builtin_expect(scale.ready.load(std::memory_order_acquire) && scale.usable, 1)) {
    const uint64_t ticks = __rdtsc() - scale.base_tsc;
    const auto scaled = static_cast<unsigned __int128>(ticks) * scale.mult;
    return std::chrono::nanoseconds(scale.base_ns + static_cast<int64_t>(scaled >> 32));
  }
#endif
  return steadyNowSlow();
}

}  // namespace BT::detail
