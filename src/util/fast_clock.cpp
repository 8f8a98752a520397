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
void measure(TscScale& scale) {
#if defined(__x86_64__)
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid(0x80000007, &eax, &ebx, &ecx, &edx) == 0 || (edx & (1u << 8)) == 0) {
    return;
  }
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
  scale.mult = static_cast<uint64_t>(ns_per_tick * 4294967296.0L);
  scale.base_tsc = tsc1;
  scale.base_ns = ns1;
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
