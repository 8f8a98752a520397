// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// TypeInfo and the validation of port and model names.
#include <array>
#include <cctype>

#include "behaviortree_cpp/basic_types.h"

namespace BT {

TypeInfo::TypeInfo(std::type_index type_info, StringConverter conv)
    : type_info_(type_info), converter_(std::move(conv)), type_str_(demangle(type_info)) {
  strongly_typed_ = type_info_ != typeid(AnyTypeAllowed) && type_info_ != typeid(BT::Any);
}

Any TypeInfo::parseString(const char* str) const {
  return converter_ ? converter_(str) : Any();
}

Any TypeInfo::parseString(const std::string& str) const {
  return converter_ ? converter_(str) : Any();
}

namespace {
// Control characters, DEL and the characters that would break XML, paths
// or the scripting language. A table: every node and port name of every
// tree loaded goes through it.
constexpr std::array<bool, 256> makeForbidden() {
  std::array<bool, 256> forbidden{};
  for (int c = 0; c < 32; c++) {
    forbidden[static_cast<size_t>(c)] = true;
  }
  forbidden[127] = true;
  for (const char c : StringView(" \t\n\r<>&\"'/\\:*?|.")) {
    forbidden[static_cast<unsigned char>(c)] = true;
  }
  return forbidden;
}
constexpr std::array<bool, 256> kForbidden = makeForbidden();
}  // namespace

char findForbiddenChar(StringView name) {
  for (const char c : name) {
    if (kForbidden[static_cast<unsigned char>(c)]) {
      return c;
    }
  }
  return '\0';
}

bool IsReservedAttribute(StringView name) {
  // The pre/post condition attribute names; the same list as PreCondNames and
  // PostCondNames of tree_node.h (a unit test keeps them in sync).
  static constexpr StringView kConditionNames[] = {"_failureIf", "_successIf", "_skipIf",
                                                   "_while",     "_onHalted",  "_onFailure",
                                                   "_onSuccess", "_post"};
  for (const auto& reserved : kConditionNames) {
    if (name == reserved) {
      return true;
    }
  }
  return name == "name" || name == "ID" || name == "_autoremap";
}

bool IsAllowedPortName(StringView name) {
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name.front())) == 0) {
    return false;
  }
  // Of the reserved attributes only "name" and "ID" start with a letter.
  return findForbiddenChar(name) == '\0' && name != "name" && name != "ID";
}

namespace detail {

void throwInvalidPortName(StringView name) {
  throw RuntimeError("The name of a port must not be `name` or `ID` and must start with an "
                     "alphabetic character. Underscore is reserved. (invalid name: '",
                     name, "')");
}

void throwOutputPortDefaultNotPointer() {
  throw LogicError("Output port can only refer to blackboard entries, i.e. use the syntax "
                   "'{port_name}'");
}

}  // namespace detail

}  // namespace BT
