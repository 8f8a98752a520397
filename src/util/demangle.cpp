// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/utils/demangle_util.h"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <string>

namespace BT {

namespace {
// libstdc++ spells std::string as std::__cxx11::basic_string<char, ...>; the
// messages users compare against use "std::string".
void shortenStdString(std::string& name) {
  static const std::string kLong =
      "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >";
  static const std::string kShort = "std::string";
  for (size_t pos = name.find(kLong); pos != std::string::npos; pos = name.find(kLong, pos)) {
    name.replace(pos, kLong.size(), kShort);
    pos += kShort.size();
  }
}

std::string demangleName(const char* mangled) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> demangled(
      abi::__cxa_demangle(mangled, nullptr, nullptr, &status), std::free);
  if (status == -1) {
    // Out of memory: the mangled name ("i" for int) would reach a nodes
    // model or a message as if it were the type's.
    throw std::bad_alloc();
  }
  std::string name = (status == 0 && demangled) ? std::string(demangled.get()) : mangled;
  shortenStdString(name);
  return name;
}
}  // namespace

std::string demangle(const std::type_info& info) {
  if (info == typeid(std::string)) {
    return "std::string";
  }
  return demangleName(info.name());
}

std::string demangle(const std::type_index& index) {
  if (index == typeid(std::string)) {
    return "std::string";
  }
  return demangleName(index.name());
}

}  // namespace BT
