// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

namespace BT {

/// A sticky "wake up" flag with a waiter. emitSignal() from any thread wakes
/// the waiter at once; a signal emitted before a wait makes that wait return
/// immediately. Thread-safe.
class WakeUpSignal {
 public:
  /// Waits until signalled or until `usec` elapsed. Returns true if signalled.
  /// Always clears the flag.
  bool waitFor(std::chrono::microseconds usec) {
    if (usec.count() <= 0) {
      // A poll: a timed wait of zero still costs a trip through the kernel's
      // timers (tens of microseconds with the default timer slack).
      return ready_.exchange(false);
    }
    // wait_for adds the wait to the clock's time: a wait of years (or
    // microseconds::max()) would overflow it. Ten years is "forever" here.
    constexpr std::chrono::microseconds kLongestWait = std::chrono::hours(24 * 365 * 10);
    usec = std::min(usec, kLongestWait);
    std::unique_lock<std::mutex> lock(mutex_);
    bool ready = cv_.wait_for(lock, usec, [this] { return ready_.load(); });
    ready_ = false;
    return ready;
  }

  /// Sets the flag and wakes every waiter. Never blocks for long.
  void emitSignal() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ready_ = true;
    }
    cv_.notify_all();
  }

  /// True if a signal is pending (does not clear it).
  bool pending() const { return ready_.load(); }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::atomic<bool> ready_{false};
};

}  // namespace BT
