// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/fast_clock.h"

#include <cstdint>
#include <mutex>

#if defined(__x86_64__)
#include <cpuid.h>
#include <x86intrin.h>
#endif

namespace BT::detail {

namespace {

int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Measures the TSC rate (about 2 ms). Leaves `scale` unusable when there
// is no invariant TSC: its rate may change with the CPU frequency.
#if defined(__x86_64__)
// A steady-clock reading and the TSC at that moment. A thread preempted
// between the two reads would pair them wrongly, and over the 2 ms window
// below 50 µs of preemption is a 2.5% rate error (1 ms after 40 ms): the
// clock read is bracketed by two TSC reads, and of a few tries the one with
// the narrowest bracket is kept, its midpoint as the TSC.
struct ClockPair {
  uint64_t tsc = 0;
  int64_t ns = 0;
  bool valid = false;  // false: the TSC went backwards in every try
};

ClockPair readClockPair() {
  ClockPair best;
  uint64_t best_width = UINT64_MAX;
  for (int attempt = 0; attempt < 16; attempt++) {
    const uint64_t before = __rdtsc();
    const int64_t ns = steadyNs();
    const uint64_t after = __rdtsc();
    if (after >= before && after - before < best_width) {
      best_width = after - before;
      best = {before + best_width / 2, ns, true};
    }
  }
  return best;
}
#endif

void measure(TscScale& scale) {
#if defined(__x86_64__)
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid(0x80000007, &eax, &ebx, &ecx, &edx) == 0 || (edx & (1u << 8)) == 0) {
    return;
  }
  const ClockPair start = readClockPair();
  if (!start.valid) {
    return;
  }
  while (steadyNs() - start.ns < 2'000'000) {
  }
  const ClockPair end = readClockPair();
  if (!end.valid || end.tsc <= start.tsc || end.ns <= start.ns) {
    return;
  }
  const long double ns_per_tick = static_cast<long double>(end.ns - start.ns) /
                                  static_cast<long double>(end.tsc - start.tsc);
  scale.mult = static_cast<uint64_t>(ns_per_tick * 4294967296.0L);
  scale.base_tsc = end.tsc;
  scale.base_ns = end.ns;
  scale.usable = scale.mult != 0;
#else
  (void)scale;
#endif
}

}  // namespace

TscScale g_tsc_scale;

std::chrono::nanoseconds steadyNowSlow() noexcept {
  static std::once_flag once;
  std::call_once(once, [] {
    measure(g_tsc_scale);
    g_tsc_scale.ready.store(true, std::memory_order_release);
  });
  if (g_tsc_scale.usable) {
    return fastSteadyNow();
  }
  return std::chrono::nanoseconds(steadyNs());
}

}  // namespace BT::detail
