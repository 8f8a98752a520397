// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A one-byte spin lock for a shared_ptr that one thread replaces while
// others copy it (a node's or a tree's context). Uncontended it is a few
// instructions, and the byte fits in padding; std::atomic_load/store on a
// shared_ptr go through a lock pool that cost ≈160 instructions per node at
// tree creation. Hold it only to copy or swap the pointer: what the copy
// names is used, and the swapped-out value destroyed, outside it.
#pragma once

#include <atomic>
#include <thread>

namespace BT::detail {

class SpinGuard {
 public:
  explicit SpinGuard(std::atomic<bool>& flag) noexcept : flag_(flag) {
    while (flag_.exchange(true, std::memory_order_acquire)) {
      while (flag_.load(std::memory_order_relaxed)) {
        std::this_thread::yield();
      }
    }
  }
  ~SpinGuard() { flag_.store(false, std::memory_order_release); }
  SpinGuard(const SpinGuard&) = delete;
  SpinGuard& operator=(const SpinGuard&) = delete;

 private:
  std::atomic<bool>& flag_;
};

}  // namespace BT::detail
