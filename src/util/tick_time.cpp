// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/tick_time.h"

namespace BT::detail {

namespace {
// initial-exec: the library is linked at start-up, so these sit in the
// static TLS block and are read with a single fs-relative load.
__attribute__((tls_model("initial-exec"))) thread_local const Clock* tls_clock = nullptr;
__attribute__((tls_model("initial-exec"))) thread_local bool tls_valid = false;
__attribute__((tls_model("initial-exec"))) thread_local std::chrono::nanoseconds tls_time{0};
}  // namespace

TickTimeScope::TickTimeScope(const Clock& clock)
    : previous_clock_(tls_clock), previous_valid_(tls_valid), previous_time_(tls_time) {
  tls_clock = &clock;
  tls_valid = false;
}

TickTimeScope::~TickTimeScope() {
  tls_clock = previous_clock_;
  tls_valid = previous_valid_;
  tls_time = previous_time_;
}

std::chrono::nanoseconds currentTickTime() noexcept {
  if (tls_clock != nullptr) {
    if (!tls_valid) {
      tls_time = tls_clock->now();
      tls_valid = true;
    }
    return tls_time;
  }
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::steady_clock::now().time_since_epoch());
}

}  // namespace BT::detail
