// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Time stamps for observers: every status transition of an observed tree is
// stamped, so the clock read must cost a few instructions, not a library
// call. On x86-64 with an invariant TSC the counter is read directly and
// scaled with a factor measured once against std::chrono::steady_clock.
#pragma once

#include <chrono>

namespace BT::detail {

/// steady_clock time, in nanoseconds since its epoch. Thread-safe.
std::chrono::nanoseconds fastSteadyNow() noexcept;

}  // namespace BT::detail
