// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/utils/entry_mutex.h"

#include <thread>

#include "behaviortree_cpp/exceptions.h"

#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace BT {

namespace {
#if defined(__linux__)
void futexWait(std::atomic<uint32_t>* addr, uint32_t expected) {
  syscall(SYS_futex, reinterpret_cast<uint32_t*>(addr), FUTEX_WAIT_PRIVATE, expected, nullptr,
          nullptr, 0);
}
void futexWake(std::atomic<uint32_t>* addr) {
  syscall(SYS_futex, reinterpret_cast<uint32_t*>(addr), FUTEX_WAKE_PRIVATE, 1, nullptr,
          nullptr, 0);
}
#endif
}  // namespace

namespace {
// Identifies the calling thread: the address of its own copy of a byte.
const void* thisThread() noexcept {
  static thread_local char token;
  return &token;
}
}  // namespace

void EntryMutex::lockHeld() {
  lock();
  held_by_.store(thisThread(), std::memory_order_relaxed);
}

void EntryMutex::unlockHeld() noexcept {
  held_by_.store(nullptr, std::memory_order_relaxed);
  unlock();
}

// The classic three-state futex mutex: a short spin covers the common case
// of a lock held for a value copy; then the waiter marks the state 2 and
// sleeps until unlock() sees the mark and wakes one sleeper.
bool EntryMutex::lockContended(uint32_t seen) noexcept {
  // Held by this very thread through a LockedPtr: waiting would never end.
  // (A LockedPtr moved to another thread still counts as its locker's.)
  if (held_by_.load(std::memory_order_relaxed) == thisThread()) {
    return false;
  }
  for (int spin = 0; spin < 64 && seen != 0; spin++) {
    std::this_thread::yield();
    seen = 0;
    if (state_.compare_exchange_strong(seen, 1, std::memory_order_acquire,
                                       std::memory_order_relaxed)) {
      return true;
    }
  }
  if (seen != 2) {
    seen = state_.exchange(2, std::memory_order_acquire);
  }
  while (seen != 0) {
#if defined(__linux__)
    futexWait(&state_, 2);
#else
    std::this_thread::yield();
#endif
    seen = state_.exchange(2, std::memory_order_acquire);
  }
  return true;
}

void EntryMutex::throwHeldHere() {
  throw detail::EntryHeldHereError(
      "A blackboard entry is already locked by this thread: a LockedPtr of it "
      "(getLockedPortContent, getAnyLocked) is still alive");
}

void EntryMutex::wakeOne() noexcept {
#if defined(__linux__)
  futexWake(&state_);
#endif
}

}  // namespace BT
