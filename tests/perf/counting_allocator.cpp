// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Replaces the global operator new/delete of the test binary with versions
// that count the allocations made by the calling thread while counting is
// on, or fail the one chosen by failNthAllocation. Every variant is replaced, so that new
// and delete always pair up (the sanitizers check that), and everything still goes to
// malloc/free.
#include "counting_allocator.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace canopy_test {

namespace {
thread_local bool t_counting = false;
thread_local size_t t_allocations = 0;
thread_local size_t t_bytes = 0;
// Allocations left before the one that fails; 0: none fails.
thread_local size_t t_until_failure = 0;
thread_local bool t_failed = false;
// OtherThreadsOutOfMemory: on, and the thread it spares.
std::atomic<bool> g_others_fail{false};
std::atomic<size_t> g_others_failures{0};
thread_local bool t_spared = false;

void countOrFail(size_t size) {
  if (g_others_fail.load(std::memory_order_relaxed) && !t_spared) {
    g_others_failures.fetch_add(1, std::memory_order_relaxed);
    throw std::bad_alloc();
  }
  if (t_counting) {
    t_allocations++;
    t_bytes += size;
  }
  if (t_until_failure != 0 && --t_until_failure == 0) {
    t_failed = true;
    throw std::bad_alloc();
  }
}

void* allocate(size_t size) {
  countOrFail(size);
  void* memory = std::malloc(size == 0 ? 1 : size);
  if (memory == nullptr) {
    throw std::bad_alloc();
  }
  return memory;
}

void* allocateAligned(size_t size, std::align_val_t alignment) {
  countOrFail(size);
  const size_t align = static_cast<size_t>(alignment);
  const size_t rounded = (size + align - 1) / align * align;
  void* memory = std::aligned_alloc(align, rounded == 0 ? align : rounded);
  if (memory == nullptr) {
    throw std::bad_alloc();
  }
  return memory;
}
}  // namespace

AllocationCount countAllocations(const std::function<void()>& work) {
  const size_t allocations_before = t_allocations;
  const size_t bytes_before = t_bytes;
  t_counting = true;
  try {
    work();
  } catch (...) {
    t_counting = false;
    throw;
  }
  t_counting = false;
  return {t_allocations - allocations_before, t_bytes - bytes_before};
}

bool failNthAllocation(size_t n, const std::function<void()>& work) {
  t_failed = false;
  t_until_failure = n;
  try {
    work();
  } catch (...) {
    t_until_failure = 0;
    throw;
  }
  t_until_failure = 0;
  return t_failed;
}

OtherThreadsOutOfMemory::OtherThreadsOutOfMemory() {
  t_spared = true;
  g_others_failures.store(0);
  g_others_fail.store(true);
}

OtherThreadsOutOfMemory::~OtherThreadsOutOfMemory() {
  g_others_fail.store(false);
  t_spared = false;
}

size_t OtherThreadsOutOfMemory::failures() { return g_others_failures.load(); }

}  // namespace canopy_test

void* operator new(size_t size) { return canopy_test::allocate(size); }
void* operator new[](size_t size) { return canopy_test::allocate(size); }
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  try {
    return canopy_test::allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](size_t size, const std::nothrow_t&) noexcept {
  try {
    return canopy_test::allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(size_t size, std::align_val_t alignment) {
  return canopy_test::allocateAligned(size, alignment);
}
void* operator new[](size_t size, std::align_val_t alignment) {
  return canopy_test::allocateAligned(size, alignment);
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete[](void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, size_t) noexcept { std::free(memory); }
void operator delete[](void* memory, size_t) noexcept { std::free(memory); }
void operator delete(void* memory, const std::nothrow_t&) noexcept { std::free(memory); }
void operator delete[](void* memory, const std::nothrow_t&) noexcept { std::free(memory); }
void operator delete(void* memory, std::align_val_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::align_val_t) noexcept { std::free(memory); }
void operator delete(void* memory, size_t, std::align_val_t) noexcept { std::free(memory); }
void operator delete[](void* memory, size_t, std::align_val_t) noexcept { std::free(memory); }
