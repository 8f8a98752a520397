// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A blackboard's JSON export that waits for entries' locks within a budget:
// for a server thread (Groot2's `B`) that must answer while the tick
// thread holds an entry (a LockedPtr kept across a child's tick, stopped at
// a breakpoint) for as long as the user takes to release it.
#pragma once

#include <chrono>

#include <nlohmann/json.hpp>

#include "behaviortree_cpp/blackboard.h"

namespace BT::detail {

/// ExportBlackboardToJSON, except that the time spent waiting for entries
/// that other threads hold locked is taken from `budget`: an entry still
/// held once it is spent is exported as null, as a value no converter takes.
/// A lock held for a write's few microseconds costs nothing from it.
nlohmann::json exportBlackboardWaitingAtMost(const Blackboard& blackboard,
                                             std::chrono::nanoseconds& budget);

}  // namespace BT::detail
