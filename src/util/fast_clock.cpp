// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/fast_clock.h"

#include <cstdint>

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

// TSC -> steady_clock nanoseconds: ns = base_ns + ((tsc - base_tsc) * mult) >> 32.
struct TscScale {
  bool usable = false;
  uint64_t base_tsc = 0;
  int64_t base_ns = 0;
  uint64_t mult = 0;

  TscScale() {
#if defined(__x86_64__)
    unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
    if (__get_cpuid(0x80000007, &eax, &ebx, &ecx, &edx) == 0 || (edx & (1u << 8)) == 0) {
      return;  // no invariant TSC: its rate may change with the CPU frequency
    }
    // Measure the rate over about 2 ms (done once, when a tree is first observed).
    const int64_t ns0 = steadyNs();
    const uint64_t tsc0 = __rdtsc();
    int64_t ns1 = ns0;
    while (ns1 - ns0 < 2'000'000) {
      ns1 = steadyNs();
    }
    const uint64_t tsc1 = __rdtsc();
    if (tsc1 <= tsc0) {
      return;
    }
    const long double ns_per_tick =
        static_cast<long double>(ns1 - ns0) / static_cast<long double>(tsc1 - tsc0);
    mult = static_cast<uint64_t>(ns_per_tick * 4294967296.0L);
    base_tsc = tsc1;
    base_ns = ns1;
    usable = mult != 0;
#endif
  }
};

}  // namespace

std::chrono::nanoseconds fastSteadyNow() noexcept {
  static const TscScale scale;
#if defined(__x86_64__)
  if (scale.usable) {
    const uint64_t ticks = __rdtsc() - scale.base_tsc;
    const auto scaled = static_cast<unsigned __int128>(ticks) * scale.mult;
    return std::chrono::nanoseconds(scale.base_ns + static_cast<int64_t>(scaled >> 32));
  }
#endif
  return std::chrono::nanoseconds(steadyNs());
}

}  // namespace BT::detail
