// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/utils/entry_mutex.h"

#include <thread>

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

// The classic three-state futex mutex: a short spin covers the common case
// of a lock held for a value copy; then the waiter marks the state 2 and
// sleeps until unlock() sees the mark and wakes one sleeper.
void EntryMutex::lockContended(uint32_t seen) noexcept {
  for (int spin = 0; spin < 64 && seen != 0; spin++) {
    std::this_thread::yield();
    seen = 0;
    if (state_.compare_exchange_strong(seen, 1, std::memory_order_acquire,
                                       std::memory_order_relaxed)) {
      return;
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
}

void EntryMutex::wakeOne() noexcept {
#if defined(__linux__)
  futexWake(&state_);
#endif
}

}  // namespace BT
