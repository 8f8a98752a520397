// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The lock of a blackboard entry. One compare-exchange to lock and one
// exchange to unlock when uncontended (a std::mutex costs a library call and
// about five times the instructions); a contended lock sleeps in the kernel
// (futex) instead of spinning, so a worker thread holding an AnyPtrLocked for
// a long time does not burn the tick thread's core.
#pragma once

#include <atomic>
#include <cstdint>

namespace BT {

/// Satisfies Lockable (lock/try_lock/unlock): std::unique_lock,
/// std::lock_guard<EntryMutex> and std::scoped_lock work with it. Not recursive.
class EntryMutex {
 public:
  EntryMutex() = default;
  EntryMutex(const EntryMutex&) = delete;
  EntryMutex& operator=(const EntryMutex&) = delete;

  void lock() noexcept {
    uint32_t expected = 0;
    if (!state_.compare_exchange_strong(expected, 1, std::memory_order_acquire,
                                        std::memory_order_relaxed)) {
      lockContended(expected);
    }
  }

  bool try_lock() noexcept {
    uint32_t expected = 0;
    return state_.compare_exchange_strong(expected, 1, std::memory_order_acquire,
                                          std::memory_order_relaxed);
  }

  void unlock() noexcept {
    if (state_.exchange(0, std::memory_order_release) == 2) {
      wakeOne();
    }
  }

 private:
  void lockContended(uint32_t seen) noexcept;
  void wakeOne() noexcept;

  // 0: free, 1: locked, 2: locked and somebody may be sleeping on it.
  std::atomic<uint32_t> state_{0};
};

}  // namespace BT
