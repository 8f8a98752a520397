// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/utils/demangle_util.h"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>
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
}  // namespace

std::string demangle(const std::type_info& info) {
  if (info == typeid(std::string)) {
    return "std::string";
  }
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> demangled(
      abi::__cxa_demangle(info.name(), nullptr, nullptr, &status), std::free);
  std::string name = (status == 0 && demangled) ? std::string(demangled.get()) : info.name();
  shortenStdString(name);
  return name;
}

std::string demangle(const std::type_index& index) {
  if (index == typeid(std::string)) {
    return "std::string";
  }
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> demangled(
      abi::__cxa_demangle(index.name(), nullptr, nullptr, &status), std::free);
  std::string name = (status == 0 && demangled) ? std::string(demangled.get()) : index.name();
  shortenStdString(name);
  return name;
}

}  // namespace BT
