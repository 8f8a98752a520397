// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The time source of a tree (public: behaviortree_cpp/clock.h). Every timed
// behaviour reads the clock of the tree it belongs to, never std::chrono
// directly, so that a ManualClock can replace the steady one in tests.
#pragma once

#include <typeinfo>

#include "behaviortree_cpp/clock.h"

namespace BT::detail {
using SteadyClock = ::BT::SteadyClock;

/// `clock` is a SteadyClock itself, not a subclass that may override its
/// time: the fast paths (the TSC, no virtual call) apply to it.
inline bool isExactlySteadyClock(const TreeClock& clock) noexcept {
  return typeid(clock) == typeid(SteadyClock);
}
}  // namespace BT::detail
