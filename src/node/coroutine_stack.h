// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The stack of one CoroActionNode: mapped at its first run, reused by every
// later run, unmapped with the node. Below it, 64 KiB that no access is
// allowed to: a tick() that recurses too deep stops there (SIGSEGV) instead
// of writing over whatever memory lies under the stack (Boost's
// fixedsize_stack is a plain malloc block, fresh for every run). One page
// would do for small frames only: a frame larger than the guard steps over
// it into the mapping below (often another coroutine's stack), and the
// guard costs address space, not memory.
#pragma once

#include <sys/mman.h>

#include <boost/context/stack_context.hpp>
#include <cstddef>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define CANOPY_COROUTINE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CANOPY_COROUTINE_ASAN 1
#endif
#endif
#if defined(CANOPY_COROUTINE_ASAN)
#include <sanitizer/asan_interface.h>
#endif

namespace BT::detail {

class CoroutineStack {
 public:
  /// What tick() and the functions it calls may use (docs/async.md).
  static constexpr size_t kUsableBytes = 128 * 1024;
  static constexpr size_t kGuardBytes = 64 * 1024;

  CoroutineStack() = default;
  ~CoroutineStack() {
    if (mapping_ != nullptr) {
#if defined(CANOPY_COROUTINE_ASAN)
      // Frames that never returned (the fiber's entry, a dropped stack) leave
      // redzones marked, and ASan does not clear them on munmap: a later
      // mapping at this address would report them.
      __asan_unpoison_memory_region(usableBottom(), kUsableBytes);
#endif
      munmap(mapping_, kGuardBytes + kUsableBytes);
    }
  }
  CoroutineStack(const CoroutineStack&) = delete;
  CoroutineStack& operator=(const CoroutineStack&) = delete;

  /// The stack for a new run (no run may still be on it). Throws
  /// std::bad_alloc when it cannot be mapped; the next run tries again.
  boost::context::stack_context lend() {
    if (mapping_ == nullptr) {
      map();
    }
#if defined(CANOPY_COROUTINE_ASAN)
    // A run ended by a halt's unwinding leaves its frames' redzones marked.
    __asan_unpoison_memory_region(usableBottom(), kUsableBytes);
#endif
    boost::context::stack_context stack{};
    stack.size = kUsableBytes;
    stack.sp = usableBottom() + kUsableBytes;  // stacks grow down from here
    return stack;
  }

  /// The lowest address of the stack (for ASan's switch annotations); valid
  /// once lend() has mapped it.
  char* usableBottom() const { return static_cast<char*>(mapping_) + kGuardBytes; }

 private:
  // Both sizes are multiples of every page size Linux uses (4 KiB to 64 KiB).
  void map() {
    const size_t bytes = kGuardBytes + kUsableBytes;
    void* mapping = mmap(nullptr, bytes, PROT_READ | PROT_WRITE,
                         MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
    if (mapping == MAP_FAILED) {
      throw std::bad_alloc();
    }
    if (mprotect(mapping, kGuardBytes, PROT_NONE) != 0) {
      munmap(mapping, bytes);
      throw std::bad_alloc();
    }
    mapping_ = mapping;
  }

  void* mapping_ = nullptr;
};

/// Boost.Context stack allocator that lends a CoroutineStack: the fiber's
/// end gives nothing back, the node keeps the memory for its next run.
class LentCoroutineStack {
 public:
  explicit LentCoroutineStack(CoroutineStack& stack) : stack_(&stack) {}
  boost::context::stack_context allocate() { return stack_->lend(); }
  void deallocate(boost::context::stack_context&) noexcept {}

 private:
  CoroutineStack* stack_;
};

}  // namespace BT::detail
