// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The time source of a tree (public: behaviortree_cpp/clock.h). Every timed
// behaviour reads the clock of the tree it belongs to, never std::chrono
// directly, so that a ManualClock can replace the steady one in tests.
#pragma once

#include "behaviortree_cpp/clock.h"

namespace BT::detail {
using Clock = ::BT::Clock;
using SteadyClock = ::BT::SteadyClock;
}  // namespace BT::detail
