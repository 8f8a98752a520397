// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "util/tick_time.h"

namespace BT::detail {

__thread TickTime* tls_tick_time __attribute__((tls_model("initial-exec"))) = nullptr;

}  // namespace BT::detail
