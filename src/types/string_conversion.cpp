// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// convertFromString<T> for the built-in types, splitString, toStr.
#include <charconv>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <system_error>

#include "behaviortree_cpp/basic_types.h"
#include "types/status_text.h"
#include "util/strings.h"

namespace BT {

std::vector<StringView> splitString(const StringView& str, char delimiter) {
  std::vector<StringView> parts;
  size_t start = 0;
  while (start < str.size()) {
    const size_t pos = str.find(delimiter, start);
    if (pos == StringView::npos) {
      parts.push_back(str.substr(start));
      break;
    }
    parts.push_back(str.substr(start, pos - start));
    start = pos + 1;
  }
  return parts;
}

bool StartWith(StringView str, StringView prefix) {
  return str.size() >= prefix.size() && str.substr(0, prefix.size()) == prefix;
}

bool StartWith(StringView str, char prefix) { return !str.empty() && str.front() == prefix; }

namespace {

int64_t parseInt64(StringView str) {
  int64_t value = 0;
  const auto res = std::from_chars(str.data(), str.data() + str.size(), value);
  if (res.ec != std::errc()) {
    throw RuntimeError("Can't convert string [", detail::shownInMessage(str), "] to integer");
  }
  return value;
}

uint64_t parseUint64(StringView str) {
  uint64_t value = 0;
  const auto res = std::from_chars(str.data(), str.data() + str.size(), value);
  if (res.ec != std::errc()) {
    throw RuntimeError("Can't convert string [", detail::shownInMessage(str), "] to integer");
  }
  return value;
}

template <typename T>
T parseBoundedInt(StringView str) {
  if constexpr (std::is_unsigned_v<T> && sizeof(T) == 8) {
    return static_cast<T>(parseUint64(str));
  } else if constexpr (sizeof(T) == 8) {
    return static_cast<T>(parseInt64(str));
  } else {
    const int64_t value = parseInt64(str);
    if (value < static_cast<int64_t>(std::numeric_limits<T>::min()) ||
        value > static_cast<int64_t>(std::numeric_limits<T>::max())) {
      throw RuntimeError("Value out of bound when converting [", detail::shownInMessage(str),
                         "] to integer");
    }
    return static_cast<T>(value);
  }
}

template <typename T>
T parseFloating(StringView str, const char* type_name) {
  T value = 0;
  const auto res = std::from_chars(str.data(), str.data() + str.size(), value);
  if (res.ec != std::errc()) {
    throw RuntimeError("Can't convert string [", detail::shownInMessage(str), "] to ", type_name);
  }
  return value;
}

template <typename T>
std::vector<T> parseVector(StringView str) {
  if (str.size() >= 5 && str.substr(0, 5) == "json:") {
    return convertFromJSON(str.substr(5), typeid(std::vector<T>))
        .template cast<std::vector<T>>();
  }
  std::vector<T> out;
  for (const auto& part : splitString(str, ';')) {
    out.push_back(convertFromString<T>(part));
  }
  return out;
}

}  // namespace

template <>
std::string convertFromString<std::string>(StringView str) {
  return std::string(str);
}

template <>
const char* convertFromString<const char*>(StringView str) {
  return str.data();
}

template <>
signed char convertFromString<signed char>(StringView str) {
  return parseBoundedInt<signed char>(str);
}
template <>
unsigned char convertFromString<unsigned char>(StringView str) {
  return parseBoundedInt<unsigned char>(str);
}
template <>
short convertFromString<short>(StringView str) {
  return parseBoundedInt<short>(str);
}
template <>
unsigned short convertFromString<unsigned short>(StringView str) {
  return parseBoundedInt<unsigned short>(str);
}
template <>
int convertFromString<int>(StringView str) {
  return parseBoundedInt<int>(str);
}
template <>
unsigned convertFromString<unsigned>(StringView str) {
  return parseBoundedInt<unsigned>(str);
}
template <>
long convertFromString<long>(StringView str) {
  return parseBoundedInt<long>(str);
}
template <>
unsigned long convertFromString<unsigned long>(StringView str) {
  return parseBoundedInt<unsigned long>(str);
}
template <>
long long convertFromString<long long>(StringView str) {
  return parseBoundedInt<long long>(str);
}
template <>
unsigned long long convertFromString<unsigned long long>(StringView str) {
  return parseBoundedInt<unsigned long long>(str);
}

template <>
float convertFromString<float>(StringView str) {
  return parseFloating<float>(str, "float");
}
template <>
double convertFromString<double>(StringView str) {
  return parseFloating<double>(str, "double");
}

template <>
bool convertFromString<bool>(StringView str) {
  if (str == "1" || str == "true" || str == "TRUE" || str == "True") {
    return true;
  }
  if (str == "0" || str == "false" || str == "FALSE" || str == "False") {
    return false;
  }
  throw RuntimeError("convertFromString(): invalid bool conversion");
}

template <>
NodeStatus convertFromString<NodeStatus>(StringView str) {
  if (str == "IDLE") {
    return NodeStatus::IDLE;
  }
  if (str == "RUNNING") {
    return NodeStatus::RUNNING;
  }
  if (str == "SUCCESS") {
    return NodeStatus::SUCCESS;
  }
  if (str == "FAILURE") {
    return NodeStatus::FAILURE;
  }
  if (str == "SKIPPED") {
    return NodeStatus::SKIPPED;
  }
  throw RuntimeError("Cannot convert this to NodeStatus: ", str);
}

template <>
NodeType convertFromString<NodeType>(StringView str) {
  if (str == "Action") {
    return NodeType::ACTION;
  }
  if (str == "Condition") {
    return NodeType::CONDITION;
  }
  if (str == "Control") {
    return NodeType::CONTROL;
  }
  if (str == "Decorator") {
    return NodeType::DECORATOR;
  }
  if (str == "SubTree") {
    return NodeType::SUBTREE;
  }
  return NodeType::UNDEFINED;
}

template <>
PortDirection convertFromString<PortDirection>(StringView str) {
  if (str == "Input" || str == "INPUT") {
    return PortDirection::INPUT;
  }
  if (str == "Output" || str == "OUTPUT") {
    return PortDirection::OUTPUT;
  }
  if (str == "InOut" || str == "INOUT") {
    return PortDirection::INOUT;
  }
  throw RuntimeError("Cannot convert this to PortDirection: ", str);
}

template <>
std::vector<int> convertFromString<std::vector<int>>(StringView str) {
  return parseVector<int>(str);
}
template <>
std::vector<double> convertFromString<std::vector<double>>(StringView str) {
  return parseVector<double>(str);
}
template <>
std::vector<bool> convertFromString<std::vector<bool>>(StringView str) {
  return parseVector<bool>(str);
}
template <>
std::vector<std::string> convertFromString<std::vector<std::string>>(StringView str) {
  return parseVector<std::string>(str);
}

//---------------------------------------------------------------- toStr

std::string toStr(NodeStatus status, bool colored) {
  return colored ? detail::coloredStatusText(status) : toStr(status);
}

std::string toStr(NodeStatus status) {
  switch (status) {
    case NodeStatus::SUCCESS:
      return "SUCCESS";
    case NodeStatus::FAILURE:
      return "FAILURE";
    case NodeStatus::RUNNING:
      return "RUNNING";
    case NodeStatus::SKIPPED:
      return "SKIPPED";
    case NodeStatus::IDLE:
      return "IDLE";
  }
  return "";
}

std::string toStr(NodeType type) {
  switch (type) {
    case NodeType::ACTION:
      return "Action";
    case NodeType::CONDITION:
      return "Condition";
    case NodeType::DECORATOR:
      return "Decorator";
    case NodeType::CONTROL:
      return "Control";
    case NodeType::SUBTREE:
      return "SubTree";
    default:
      return "Undefined";
  }
}

std::string toStr(PortDirection direction) {
  switch (direction) {
    case PortDirection::INPUT:
      return "Input";
    case PortDirection::OUTPUT:
      return "Output";
    case PortDirection::INOUT:
      return "InOut";
  }
  return "InOut";
}

std::string toStr(bool value) { return value ? "true" : "false"; }

std::string toStr(const std::string& value) { return value; }

std::string toStr(double value) { return std::to_string(value); }

std::string toStr(float value) { return std::to_string(value); }

std::string detail::shortestText(double value) {
  char buffer[64];
  const auto res = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, res.ptr);
}

std::string detail::shortestText(float value) {
  char buffer[64];
  const auto res = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, res.ptr);
}

std::ostream& operator<<(std::ostream& os, const NodeStatus& status) {
  return os << toStr(status);
}
std::ostream& operator<<(std::ostream& os, const NodeType& type) { return os << toStr(type); }
std::ostream& operator<<(std::ostream& os, const PortDirection& type) {
  return os << toStr(type);
}

namespace detail {

void throwMissingConvertFromString(const std::type_info& type) {
  const std::string name = demangle(type);
  std::cerr << "You (maybe indirectly) called BT::convertFromString() for type [" << name
            << "], but I can't find the template specialization.\n";
  throw LogicError("You didn't implement the template specialization of convertFromString for "
                   "this type: ",
                   name);
}

void throwUnreadableEnumText(StringView text, const std::type_info& type) {
  // No stderr line here, unlike a missing specialisation: for an enum the
  // usual cause is a typo in the XML, not a missing piece of code.
  const std::string name = demangle(type);
  throw RuntimeError(StrCat("Can't convert string [", shownInMessage(text), "] to enum [",
                            name,
                            "]: it is not an enumerator registered with "
                            "registerScriptingEnum(s) nor an integer, and there is no "
                            "convertFromString<",
                            name, "> specialisation"));
}

}  // namespace detail

}  // namespace BT
