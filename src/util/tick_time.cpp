// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/tick_time.h"

namespace BT::detail {

__thread const Clock* tls_tick_clock __attribute__((tls_model("initial-exec"))) = nullptr;
__thread bool tls_tick_time_valid __attribute__((tls_model("initial-exec"))) = false;
__thread int64_t tls_tick_time_ns __attribute__((tls_model("initial-exec"))) = 0;

}  // namespace BT::detail
