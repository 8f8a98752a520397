// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// BT::demangle when __cxa_demangle runs out of memory: it returned the
// mangled name ("i" for int), and `canopy nodes-model` printed type="i"
// and exited 0. __cxa_demangle allocates with malloc, which the counting
// allocator does not see: it is interposed here instead, and made to
// report its failure while g_fail is set.
#include <cxxabi.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <string>
#include <typeindex>

#include "behaviortree_cpp/utils/demangle_util.h"

namespace {
std::atomic<bool> g_fail{false};
}  // namespace

// The library calls it through its PLT: this definition comes first.
extern "C" char* __cxa_demangle(const char* mangled, char* buffer, size_t* length,
                                int* status) {
  using Demangle = char* (*)(const char*, char*, size_t*, int*);
  static const auto real = reinterpret_cast<Demangle>(dlsym(RTLD_NEXT, "__cxa_demangle"));
  if (g_fail.load()) {
    if (status != nullptr) {
      *status = -1;  // "a memory allocation failure occurred"
    }
    return nullptr;
  }
  return real(mangled, buffer, length, status);
}

TEST(Demangle, OutOfMemoryIsABadAllocNotTheMangledName) {
  EXPECT_EQ(BT::demangle(typeid(int)), "int");
  g_fail = true;
  EXPECT_THROW((void)BT::demangle(typeid(int)), std::bad_alloc);
  EXPECT_THROW((void)BT::demangle(std::type_index(typeid(double))), std::bad_alloc);
  EXPECT_EQ(BT::demangle(typeid(std::string)), "std::string");  // no demangling needed
  g_fail = false;
  EXPECT_EQ(BT::demangle(std::type_index(typeid(double))), "double");
}
