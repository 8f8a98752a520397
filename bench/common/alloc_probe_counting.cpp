// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Replaces every form of the global operator new/delete with malloc/free plus
// counters. Times measured in a binary that links this are not quoted.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#include <malloc.h>  // malloc_usable_size: live bytes without a size header

#include "common/alloc_probe.h"

namespace {
std::atomic<uint64_t> g_allocs{0};
std::atomic<uint64_t> g_bytes{0};
std::atomic<int64_t> g_live{0};
std::atomic<int64_t> g_peak{0};

void* track(void* block, std::size_t requested) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  g_bytes.fetch_add(requested, std::memory_order_relaxed);
  const auto usable = static_cast<int64_t>(malloc_usable_size(block));
  const int64_t live = g_live.fetch_add(usable, std::memory_order_relaxed) + usable;
  int64_t peak = g_peak.load(std::memory_order_relaxed);
  while (live > peak &&
         !g_peak.compare_exchange_weak(peak, live, std::memory_order_relaxed)) {
  }
  return block;
}

void* allocateOrNull(std::size_t size, std::size_t alignment) {
  void* block = nullptr;
  if (alignment <= alignof(std::max_align_t)) {
    block = std::malloc(size == 0 ? 1 : size);
  } else if (posix_memalign(&block, alignment, size == 0 ? 1 : size) != 0) {
    block = nullptr;
  }
  return block == nullptr ? nullptr : track(block, size);
}

void* allocateOrThrow(std::size_t size, std::size_t alignment) {
  void* block = allocateOrNull(size, alignment);
  if (block == nullptr) {
    throw std::bad_alloc();
  }
  return block;
}

void release(void* block) noexcept {
  if (block != nullptr) {
    g_live.fetch_sub(static_cast<int64_t>(malloc_usable_size(block)),
                     std::memory_order_relaxed);
    std::free(block);
  }
}

constexpr std::size_t kPlain = alignof(std::max_align_t);
}  // namespace

namespace canopy_bench {

bool allocCountingEnabled() { return true; }

AllocSnapshot allocSnapshot() {
  AllocSnapshot s;
  s.allocs = g_allocs.load(std::memory_order_relaxed);
  s.bytes = g_bytes.load(std::memory_order_relaxed);
  s.live = g_live.load(std::memory_order_relaxed);
  s.peak = g_peak.load(std::memory_order_relaxed);
  return s;
}

void resetAllocPeak() { g_peak.store(g_live.load(std::memory_order_relaxed)); }

}  // namespace canopy_bench

// The replaceable global allocation functions ([new.delete]); every delete
// form ends in release(), whatever size or alignment it is given.
void* operator new(std::size_t n) { return allocateOrThrow(n, kPlain); }
void* operator new[](std::size_t n) { return allocateOrThrow(n, kPlain); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return allocateOrNull(n, kPlain);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return allocateOrNull(n, kPlain);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return allocateOrThrow(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocateOrThrow(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocateOrNull(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocateOrNull(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  release(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  release(p);
}
