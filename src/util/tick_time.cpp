// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/tick_time.h"

namespace BT::detail {

__thread const Clock* tls_tick_clock __attribute__((tls_model("initial-exec"))) = nullptr;
__thread bool tls_tick_time_valid __attribute__((tls_model("initial-exec"))) = false;
__thread int64_t tls_tick_time_ns __attribute__((tls_model("initial-exec"))) = 0;

std::chrono::nanoseconds currentTickTime() noexcept {
  if (tls_tick_clock != nullptr) {
    if (!tls_tick_time_valid) {
      tls_tick_time_ns = tls_tick_clock->now().count();
      tls_tick_time_valid = true;
    }
    return std::chrono::nanoseconds(tls_tick_time_ns);
  }
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::steady_clock::now().time_since_epoch());
}

}  // namespace BT::detail
