// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Starting the library's own threads (loggers' writers, the timer thread,
// ThreadedAction's worker, the Groot2 server). When the system cannot start
// one, std::thread throws std::system_error whose text is the errno's alone,
// "Resource temporarily unavailable" (EAGAIN: memory for the thread ran out,
// or the limit of threads was reached), which names neither the thread nor
// the cause; an application saw exactly that line and nothing else.
#pragma once

#include <string>
#include <system_error>
#include <thread>
#include <utility>

namespace BT::detail {

/// A std::thread running `function`. When the system cannot start one, the
/// std::system_error std::thread throws (its type and code kept: 4.x callers
/// may catch it) with a text that says whose thread it was:
/// "<owner>: cannot start the <thread> thread (out of memory, or the limit
/// of threads reached): Resource temporarily unavailable".
template <typename Function>
std::thread startThread(const char* owner, const char* thread, Function&& function) {
  try {
    return std::thread(std::forward<Function>(function));
  } catch (const std::system_error& error) {
    std::string what = std::string(owner) + ": cannot start the " + thread + " thread";
    if (error.code() == std::errc::resource_unavailable_try_again) {
      what += " (out of memory, or the limit of threads reached)";
    }
    throw std::system_error(error.code(), what);
  }
}

}  // namespace BT::detail
