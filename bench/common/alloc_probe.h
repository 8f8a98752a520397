// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Heap allocation counters. Two implementations, one per binary:
//   alloc_probe_off.cpp       counting disabled (timing binaries)
//   alloc_probe_counting.cpp  replaces the global operator new/delete
#pragma once

#include <cstdint>

namespace canopy_bench {

/// Totals since program start. Thread-safe (relaxed atomics).
struct AllocSnapshot {
  uint64_t allocs = 0;  // successful operator new calls, every form
  uint64_t bytes = 0;   // bytes requested by them
  int64_t live = 0;     // bytes currently allocated (malloc_usable_size)
  int64_t peak = 0;     // largest `live` since the last resetAllocPeak()
};

/// True in the binary that links alloc_probe_counting.cpp.
bool allocCountingEnabled();

/// Current totals (all zero when counting is disabled).
AllocSnapshot allocSnapshot();

/// Restarts peak tracking from the current live size.
void resetAllocPeak();

}  // namespace canopy_bench
