// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/tick_time.h"

#include "util/fast_clock.h"

namespace BT::detail {

__thread const Clock* tls_tick_clock __attribute__((tls_model("initial-exec"))) = nullptr;
__thread bool tls_tick_time_valid __attribute__((tls_model("initial-exec"))) = false;
__thread int64_t tls_tick_time_ns __attribute__((tls_model("initial-exec"))) = 0;

std::chrono::nanoseconds currentTickTime() noexcept {
  if (tls_tick_clock != nullptr) {
    if (!tls_tick_time_valid) {
      // observerNow(): the steady clock's time from the calibrated TSC (a
      // few instructions instead of a clock_gettime call); a ManualClock's
      // own time.
      tls_tick_time_ns = tls_tick_clock->observerNow().count();
      tls_tick_time_valid = true;
    }
    return std::chrono::nanoseconds(tls_tick_time_ns);
  }
  return fastSteadyNow();  // the same source as inside a tick
}

}  // namespace BT::detail
