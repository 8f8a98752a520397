// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A library preloaded (LD_PRELOAD) into a command-line tool by oom_sweep: it
// makes one allocation of the whole process fail, or every allocation from
// one on, so that the tool's behaviour out of memory can be tested as a user
// meets it. The in-process counting allocator (tests/perf) replaces only
// operator new of a test binary; this sees malloc, calloc, realloc and the
// aligned allocations too, which SQLite, libzmq and the demangler use.
//
// Environment, read once when the library starts:
//   CANOPY_FAIL_ALLOC_AT=<n>      the n-th allocation (from 1) fails
//   CANOPY_FAIL_ALLOC_MODE=once   only that one (default: that one and every later one)
//   CANOPY_FAIL_ALLOC_COUNT=<file>  at exit, the number of allocations counted is
//                                   written there (how far a sweep has to go)
//
// It works under AddressSanitizer (with verify_asan_link_order=0, which
// oom_sweep sets): each function forwards to the next definition, which is
// then the sanitizer's, so memory is still allocated and freed by one
// allocator. Every thread's allocations count, in the order they come: with
// writer threads the n-th may differ from run to run, which a sweep does not
// need to be reproducible (each run is judged on its own). Without a
// sanitizer, operator new forwards to the C++ runtime's, which calls malloc:
// each `new` counts twice there (the counts in docs/tools.md are the
// AddressSanitizer build's).
//
// Counting starts when this library's constructor runs. The libraries the
// program links (libbehaviortree_cpp, SQLite, libzmq) are initialized
// before it, so their static initialization is neither counted nor failed.
//
// What the C library and the dynamic loader allocate for themselves (malloc
// called from inside libc or ld.so: a new thread's attributes and TLS, stdio
// buffers, strdup, dlopen's link maps) never fails here. Under
// AddressSanitizer a failure in a new thread's start-up is the sanitizer's
// own fatal CHECK, before any code of the program runs, so it would test the
// sanitizer; and out of memory inside dlopen, glibc says a plugin that exists
// is "No such file or directory", a text the tools can only pass on. The
// library's and the C++ runtime's allocations all still fail.
#include <dlfcn.h>
#include <fcntl.h>
#include <link.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

namespace {

std::atomic<long> g_count{0};
long g_fail_at = -1;  // -1: count only
bool g_fail_once = false;
bool g_started = false;  // the environment is read: counting begins
const char* g_count_file = nullptr;
// The code of the C library and of the dynamic loader: [begin, end).
struct CodeRange {
  uintptr_t begin = 0;
  uintptr_t end = 0;
  bool holds(uintptr_t address) const { return address >= begin && address < end; }
};
CodeRange g_libc;
CodeRange g_loader;

// True when this allocation is to fail. Allocations made before the
// constructor below ran (the dynamic loader's, the sanitizer's start-up, the
// linked libraries' static initialization) are neither counted nor failed:
// the environment is not read yet.
bool failHere(const void* caller) noexcept {
  if (!g_started) {
    return false;
  }
  const auto address = reinterpret_cast<uintptr_t>(caller);
  if (g_libc.holds(address) || g_loader.holds(address)) {
    return false;
  }
  const long n = g_count.fetch_add(1, std::memory_order_relaxed) + 1;
  if (g_fail_at < 0) {
    return false;
  }
  return g_fail_once ? n == g_fail_at : n >= g_fail_at;
}

template <typename Function>
Function nextDefinition(const char* name) noexcept {
  void* symbol = dlsym(RTLD_NEXT, name);
  if (symbol == nullptr) {
    static const char message[] = "fail_alloc_shim: no next definition of an allocator\n";
    (void)!write(2, message, sizeof message - 1);
    _exit(127);
  }
  Function function;
  std::memcpy(&function, &symbol, sizeof function);
  return function;
}

// Finds the executable segments of the loaded libc.so.6 and ld-linux.
int findSystemCode(struct dl_phdr_info* info, size_t, void*) {
  CodeRange* range = nullptr;
  if (info->dlpi_name != nullptr && std::strstr(info->dlpi_name, "/libc.so") != nullptr) {
    range = &g_libc;
  } else if (info->dlpi_name != nullptr &&
             std::strstr(info->dlpi_name, "/ld-linux") != nullptr) {
    range = &g_loader;
  }
  for (int i = 0; range != nullptr && i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& segment = info->dlpi_phdr[i];
    if (segment.p_type == PT_LOAD && (segment.p_flags & PF_X) != 0) {
      range->begin = info->dlpi_addr + segment.p_vaddr;
      range->end = range->begin + segment.p_memsz;
    }
  }
  return 0;  // every object
}

__attribute__((constructor(101))) void startCounting() {
  dl_iterate_phdr(findSystemCode, nullptr);
  if (const char* at = std::getenv("CANOPY_FAIL_ALLOC_AT")) {
    g_fail_at = std::strtol(at, nullptr, 10);
  }
  if (const char* mode = std::getenv("CANOPY_FAIL_ALLOC_MODE")) {
    g_fail_once = std::strcmp(mode, "once") == 0;
  }
  g_count_file = std::getenv("CANOPY_FAIL_ALLOC_COUNT");
  g_started = true;
}

// Written with write(2) alone: stdio may be unusable this late, and this must
// not allocate.
__attribute__((destructor)) void reportCount() {
  if (g_count_file == nullptr) {
    return;
  }
  const int fd = open(g_count_file, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    return;
  }
  char text[32];
  const int size = std::snprintf(text, sizeof text, "%ld\n", g_count.load());
  (void)!write(fd, text, static_cast<size_t>(size));
  close(fd);
}

using MallocFn = void* (*)(size_t);
using CallocFn = void* (*)(size_t, size_t);
using ReallocFn = void* (*)(void*, size_t);
using NewFn = void* (*)(size_t);
using AlignedNewFn = void* (*)(size_t, std::align_val_t);
using MemalignFn = void* (*)(size_t, size_t);
using PosixMemalignFn = int (*)(void**, size_t, size_t);

}  // namespace

extern "C" void* malloc(size_t size) {
  static const MallocFn next = nextDefinition<MallocFn>("malloc");
  if (failHere(__builtin_return_address(0))) {
    errno = ENOMEM;
    return nullptr;
  }
  return next(size);
}

// dlsym itself may call calloc (for its error state) before `next` is set;
// such a call gets zeroed memory from a small static pool, which free() must
// never see: glibc's dlsym frees it only on an error, which ends the shim.
extern "C" void* calloc(size_t count, size_t size) {
  static thread_local bool resolving = false;
  if (resolving) {
    alignas(16) static char pool[1024];
    static size_t used = 0;
    const size_t bytes = (count * size + 15) & ~size_t{15};
    if (used + bytes > sizeof pool) {
      return nullptr;
    }
    used += bytes;
    return pool + used - bytes;
  }
  resolving = true;
  static const CallocFn next = nextDefinition<CallocFn>("calloc");
  resolving = false;
  if (failHere(__builtin_return_address(0))) {
    errno = ENOMEM;
    return nullptr;
  }
  return next(count, size);
}

extern "C" void* realloc(void* pointer, size_t size) {
  static const ReallocFn next = nextDefinition<ReallocFn>("realloc");
  // realloc(p, 0) frees: not an allocation that can fail.
  if (size != 0 && failHere(__builtin_return_address(0))) {
    errno = ENOMEM;
    return nullptr;
  }
  return next(pointer, size);
}

extern "C" void* memalign(size_t alignment, size_t size) {
  static const MemalignFn next = nextDefinition<MemalignFn>("memalign");
  if (failHere(__builtin_return_address(0))) {
    errno = ENOMEM;
    return nullptr;
  }
  return next(alignment, size);
}

extern "C" void* aligned_alloc(size_t alignment, size_t size) {
  static const MemalignFn next = nextDefinition<MemalignFn>("aligned_alloc");
  if (failHere(__builtin_return_address(0))) {
    errno = ENOMEM;
    return nullptr;
  }
  return next(alignment, size);
}

extern "C" int posix_memalign(void** result, size_t alignment, size_t size) {
  static const PosixMemalignFn next = nextDefinition<PosixMemalignFn>("posix_memalign");
  if (failHere(__builtin_return_address(0))) {
    return ENOMEM;
  }
  return next(result, alignment, size);
}

// operator new is defined by the sanitizer's runtime too (not through
// malloc), so it is interposed on its own; the next definition allocates, so
// that operator delete of the same runtime frees what it made. A failure
// throws at once: a new_handler the program set is not called (none of the
// tested programs sets one).
void* operator new(size_t size) {
  static const NewFn next = nextDefinition<NewFn>("_Znwm");
  if (failHere(__builtin_return_address(0))) {
    throw std::bad_alloc();
  }
  return next(size);
}

void* operator new[](size_t size) {
  static const NewFn next = nextDefinition<NewFn>("_Znam");
  if (failHere(__builtin_return_address(0))) {
    throw std::bad_alloc();
  }
  return next(size);
}

void* operator new(size_t size, std::align_val_t alignment) {
  static const AlignedNewFn next = nextDefinition<AlignedNewFn>("_ZnwmSt11align_val_t");
  if (failHere(__builtin_return_address(0))) {
    throw std::bad_alloc();
  }
  return next(size, alignment);
}

void* operator new[](size_t size, std::align_val_t alignment) {
  static const AlignedNewFn next = nextDefinition<AlignedNewFn>("_ZnamSt11align_val_t");
  if (failHere(__builtin_return_address(0))) {
    throw std::bad_alloc();
  }
  return next(size, alignment);
}

// The nothrow forms go through the throwing ones: libstdc++ and the
// sanitizers define them that way too, so a failure here is a null result.
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (...) {
    return nullptr;
  }
}

void* operator new[](size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new[](size);
  } catch (...) {
    return nullptr;
  }
}

void* operator new(size_t size, std::align_val_t alignment,
                   const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size, alignment);
  } catch (...) {
    return nullptr;
  }
}

void* operator new[](size_t size, std::align_val_t alignment,
                     const std::nothrow_t&) noexcept {
  try {
    return ::operator new[](size, alignment);
  } catch (...) {
    return nullptr;
  }
}
