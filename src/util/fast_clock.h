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
#include <cstring>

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

/// True once the TSC is measured and usable: readTsc() / steadyFromTsc()
/// then give the steady clock's time.
inline bool tscReady() noexcept {
#if defined(__x86_64__)
  const TscScale& scale = g_tsc_scale;
  return scale.ready.load(std::memory_order_acquire) && scale.usable;
#else
  return false;
#endif
}

inline uint64_t readTsc() noexcept {
#if defined(__x86_64__)
  return __rdtsc();
#else
  return 0;
#endif
}

/// Writes readTsc() to the 8 bytes at `dest` (a little-endian int64): the
/// two halves rdtsc produces go out as two stores, which is one instruction
/// less than joining them first (the batch records a stamp per change).
inline void storeTsc(void* dest) noexcept {
#if defined(__x86_64__)
  uint32_t low = 0;
  uint32_t high = 0;
  asm volatile("rdtsc" : "=a"(low), "=d"(high));
  std::memcpy(dest, &low, sizeof low);
  std::memcpy(static_cast<char*>(dest) + sizeof low, &high, sizeof high);
#else
  const uint64_t zero = 0;
  std::memcpy(dest, &zero, sizeof zero);
#endif
}

/// The steady clock's time at TSC value `tsc` (only when tscReady()).
inline std::chrono::nanoseconds steadyFromTsc(uint64_t tsc) noexcept {
  const TscScale& scale = g_tsc_scale;
  const auto scaled = static_cast<unsigned __int128>(tsc - scale.base_tsc) * scale.mult;
  return std::chrono::nanoseconds(scale.base_ns + static_cast<int64_t>(scaled >> 32));
}

inline std::chrono::nanoseconds fastSteadyNow() noexcept {
  if (__builtin_expect(tscReady(), 1)) {
    return steadyFromTsc(readTsc());
  }
  return steadyNowSlow();
}

}  // namespace BT::detail
