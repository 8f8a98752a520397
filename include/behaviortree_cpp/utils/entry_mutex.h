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

#include "behaviortree_cpp/exceptions.h"

namespace BT {

namespace detail {
/// What EntryMutex::lock() throws on the thread that holds the entry through
/// a LockedPtr: a LogicError, of its own class so that getInput, which
/// returns what reading an entry throws as its error, lets this misuse of
/// the lock through (docs/compat.md).
class EntryHeldHereError : public LogicError {
 public:
  using LogicError::LogicError;
};
}  // namespace detail

/// Satisfies Lockable (lock/try_lock/unlock): std::unique_lock,
/// std::lock_guard<EntryMutex> and std::scoped_lock work with it. Not recursive.
class EntryMutex {
 public:
  EntryMutex() = default;
  EntryMutex(const EntryMutex&) = delete;
  EntryMutex& operator=(const EntryMutex&) = delete;

  /// Throws LogicError instead of deadlocking when this thread already
  /// holds the entry through a LockedPtr (lockHeld).
  void lock() {
    if (!lockUnlessHeldHere()) {
      throwHeldHere();
    }
  }

  /// lock(), or false (and not locked) when this thread already holds the
  /// entry through a LockedPtr. Never throws: the port accessors' inline
  /// paths use it and leave the error to their out-of-line path, so that
  /// they need no unwinding code.
  bool lockUnlessHeldHere() noexcept {
    uint32_t expected = 0;
    if (!state_.compare_exchange_strong(expected, 1, std::memory_order_acquire,
                                        std::memory_order_relaxed)) {
      return lockContended(expected);
    }
    return true;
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

  /// lock()/unlock() for a lock held across calls (LockedPtr: the
  /// getLockedPortContent and getAnyLocked results): the holding thread is
  /// noted, so that its own lock() of the same entry (a setOutput or get of
  /// the entry while the LockedPtr lives) throws instead of waiting forever.
  void lockHeld();
  void unlockHeld() noexcept;

 private:
  bool lockContended(uint32_t seen) noexcept;
  [[noreturn]] static void throwHeldHere();
  void wakeOne() noexcept;

  // 0: free, 1: locked, 2: locked and somebody may be sleeping on it.
  std::atomic<uint32_t> state_{0};
  // The thread holding the lock through lockHeld() (a per-thread address),
  // or null. Read only on the contended path.
  std::atomic<const void*> held_by_{nullptr};
};

}  // namespace BT
