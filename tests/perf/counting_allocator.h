// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Allocation counting for the steady-state tick tests, and allocation
// failures injected for the out-of-memory tests: the test binary's global
// operator new is replaced (counting_allocator.cpp).
#pragma once

#include <cstddef>
#include <functional>

namespace canopy_test {

struct AllocationCount {
  size_t allocations = 0;
  size_t bytes = 0;
};

/// Runs `work` and returns the allocations it made on the calling thread
/// (other threads, e.g. a logger's writer, are not counted).
AllocationCount countAllocations(const std::function<void()>& work);

/// Runs `work` with the `n`-th allocation (from 1) it makes on the calling
/// thread throwing std::bad_alloc, as when memory runs out there. Returns
/// whether that allocation came (false: `work` made fewer, and none failed);
/// what `work` throws goes on to the caller.
bool failNthAllocation(size_t n, const std::function<void()>& work);

/// While it lives, every allocation of every other thread (a logger's
/// writer, the timer thread, a publisher's server) throws std::bad_alloc;
/// the thread that made it goes on as usual. One at a time.
class OtherThreadsOutOfMemory {
 public:
  OtherThreadsOutOfMemory();
  ~OtherThreadsOutOfMemory();
  OtherThreadsOutOfMemory(const OtherThreadsOutOfMemory&) = delete;
  OtherThreadsOutOfMemory& operator=(const OtherThreadsOutOfMemory&) = delete;
  /// How many allocations failed so far.
  static size_t failures();
};

}  // namespace canopy_test
