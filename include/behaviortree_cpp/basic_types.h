// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Statuses, node types, string conversion, type descriptions and port helpers.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include "behaviortree_cpp/contrib/expected.hpp"
#include "behaviortree_cpp/exceptions.h"
#include "behaviortree_cpp/utils/demangle_util.h"
#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT {

using StringView = std::string_view;

/// Result of a tick. The numeric values are part of the serialisation
/// formats (loggers, Groot2) and must not change.
enum class NodeStatus { IDLE = 0, RUNNING = 1, SUCCESS = 2, FAILURE = 3, SKIPPED = 4 };

/// RUNNING, SUCCESS or FAILURE.
inline bool isStatusActive(const NodeStatus& status) {
  return status != NodeStatus::IDLE && status != NodeStatus::SKIPPED;
}
/// SUCCESS or FAILURE.
inline bool isStatusCompleted(const NodeStatus& status) {
  return status == NodeStatus::SUCCESS || status == NodeStatus::FAILURE;
}

enum class NodeType { UNDEFINED = 0, ACTION, CONDITION, CONTROL, DECORATOR, SUBTREE };

enum class PortDirection { INPUT, OUTPUT, INOUT };

using Result = Expected<std::monostate>;

template <typename T>
using Optional = Expected<T>;

/// Type of a port that accepts any value (no type checks, no string converter).
struct AnyTypeAllowed {};

/// Turns the text of a port into a value of the port's type.
using StringConverter = std::function<Any(StringView)>;

/// The converters of a set of types, by type (4.x API).
using StringConvertersMap = std::unordered_map<const std::type_info*, StringConverter>;

/// True when a T can be passed where a string is expected (4.x API).
template <typename T>
constexpr bool IsConvertibleToString() {
  return std::is_convertible_v<T, std::string> || std::is_convertible_v<T, StringView>;
}

using KeyValueVector = std::vector<std::pair<std::string, std::string>>;

using TimePoint = std::chrono::high_resolution_clock::time_point;
using Duration = std::chrono::high_resolution_clock::duration;

/// When a blackboard value was written: its sequence number (incremented on
/// every write) and the time of the write.
struct Timestamp {
  uint64_t seq = 0;
  std::chrono::nanoseconds time = std::chrono::nanoseconds(0);
};

template <typename T>
struct StampedValue {
  T value;
  Timestamp stamp;
};

//---------------------------------------------------------------- strings

/// Splits on `delimiter`; parts are not trimmed, empty inner parts are kept,
/// a trailing delimiter adds nothing, "" gives an empty vector.
std::vector<StringView> splitString(const StringView& str, char delimiter);

/// True when `str` begins with `prefix` (4.x helper, used in convertFromString
/// specialisations: `if (StartWith(str, "json:")) ...`).
bool StartWith(StringView str, StringView prefix);
bool StartWith(StringView str, char prefix);

/// Converts JSON text (without a "json:" prefix) into a value of `type` with
/// the JSON exporter, which must know the type (JsonExporter::addConverter).
/// Throws std::runtime_error when the type is unknown or the JSON is invalid.
[[nodiscard]] Any convertFromJSON(StringView json_text, std::type_index type);

/// Same, cast to T.
template <typename T>
[[nodiscard]] inline T convertFromJSON(StringView json_text) {
  return convertFromJSON(json_text, std::type_index(typeid(T))).template cast<T>();
}

namespace detail {
/// Prints the "missing specialisation" message to stderr and throws LogicError.
[[noreturn]] void throwMissingConvertFromString(const std::type_info& type);
/// RuntimeError: `text` is no enumerator of enum `type` that Canopy can read
/// (the enum ports read registered names and integers before calling
/// convertFromString, so reaching it means the text is neither).
[[noreturn]] void throwUnreadableEnumText(StringView text, const std::type_info& type);
}  // namespace detail

/// Converts text into T. Built-in specialisations cover numbers, bool,
/// strings, NodeStatus/NodeType/PortDirection and vectors of numbers, bools
/// and strings (';'-separated or "json:[...]"). Users specialise it for their
/// own types inside namespace BT. Throws RuntimeError on malformed text, and
/// LogicError when no specialisation exists.
template <typename T>
[[nodiscard]] inline T convertFromString(StringView str) {
  if (str.size() >= 5 && str.substr(0, 5) == "json:") {
    return convertFromJSON<T>(str.substr(5));
  }
  if constexpr (std::is_enum_v<T>) {
    detail::throwUnreadableEnumText(str, typeid(T));
  }
  detail::throwMissingConvertFromString(typeid(T));
}

template <>
[[nodiscard]] std::string convertFromString<std::string>(StringView str);
template <>
[[nodiscard]] const char* convertFromString<const char*>(StringView str);
template <>
[[nodiscard]] signed char convertFromString<signed char>(StringView str);
template <>
[[nodiscard]] unsigned char convertFromString<unsigned char>(StringView str);
template <>
[[nodiscard]] short convertFromString<short>(StringView str);
template <>
[[nodiscard]] unsigned short convertFromString<unsigned short>(StringView str);
template <>
[[nodiscard]] int convertFromString<int>(StringView str);
template <>
[[nodiscard]] unsigned convertFromString<unsigned>(StringView str);
template <>
[[nodiscard]] long convertFromString<long>(StringView str);
template <>
[[nodiscard]] unsigned long convertFromString<unsigned long>(StringView str);
template <>
[[nodiscard]] long long convertFromString<long long>(StringView str);
template <>
[[nodiscard]] unsigned long long convertFromString<unsigned long long>(StringView str);
template <>
[[nodiscard]] float convertFromString<float>(StringView str);
template <>
[[nodiscard]] double convertFromString<double>(StringView str);
template <>
[[nodiscard]] bool convertFromString<bool>(StringView str);
template <>
[[nodiscard]] NodeStatus convertFromString<NodeStatus>(StringView str);
template <>
[[nodiscard]] NodeType convertFromString<NodeType>(StringView str);
template <>
[[nodiscard]] PortDirection convertFromString<PortDirection>(StringView str);
template <>
[[nodiscard]] std::vector<int> convertFromString<std::vector<int>>(StringView str);
template <>
[[nodiscard]] std::vector<double> convertFromString<std::vector<double>>(StringView str);
template <>
[[nodiscard]] std::vector<bool> convertFromString<std::vector<bool>>(StringView str);
template <>
[[nodiscard]] std::vector<std::string> convertFromString<std::vector<std::string>>(
    StringView str);

/// A converter for T (empty for AnyTypeAllowed, enums and void: those ports
/// keep their text and are interpreted when read).
template <typename T>
inline StringConverter GetAnyFromStringFunctor() {
  if constexpr (std::is_constructible_v<StringView, T>) {
    return [](StringView str) { return Any(std::string(str)); };
  } else if constexpr (std::is_same_v<T, AnyTypeAllowed> || std::is_enum_v<T> ||
                       std::is_same_v<T, void> || std::is_same_v<T, Any>) {
    return {};
  } else {
    return [](StringView str) { return Any(convertFromString<T>(str)); };
  }
}

std::string toStr(NodeStatus status, bool colored);
std::string toStr(NodeStatus status);
std::string toStr(NodeType type);
std::string toStr(PortDirection direction);
std::string toStr(bool value);
std::string toStr(const std::string& value);
/// std::to_string's text, as in 4.x ("2.500000").
std::string toStr(double value);
std::string toStr(float value);

namespace detail {
/// The shortest text that reads back to the same value ("0.0001" is "1e-04",
/// 0.123456789 keeps its digits): what a port's default is written as (04 §1
/// Note; std::to_string's six decimals lost them).
std::string shortestText(double value);
std::string shortestText(float value);
}  // namespace detail

std::ostream& operator<<(std::ostream& os, const NodeStatus& status);
std::ostream& operator<<(std::ostream& os, const NodeType& type);
std::ostream& operator<<(std::ostream& os, const PortDirection& type);

namespace detail {
/// "json:<dump>" when the JSON exporter knows the type, else empty. Not
/// named toJsonString: an unqualified call inside BT::detail would also find
/// BT::toJsonString through the argument (ambiguous).
std::string jsonText(const Any& value);
}  // namespace detail

/// "json:<dump>" of a value whose type the JSON exporter knows (4.x API);
/// an error otherwise.
[[nodiscard]] Expected<std::string> toJsonString(const Any& value);

/// Text of a value: strings as-is, numbers in decimal, registered JSON types
/// as "json:...". Throws LogicError for types it cannot print.
template <typename T>
std::string toStr(const T& value) {
  // 4.x declared these as specialisations of this template: toStr<bool>(v)
  // and toStr<NodeStatus>(v), written with the argument, must reach them.
  if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, NodeStatus> ||
                std::is_same_v<T, NodeType> || std::is_same_v<T, PortDirection> ||
                std::is_same_v<T, float> || std::is_same_v<T, double>) {
    return toStr(static_cast<T>(value));
  } else if constexpr (std::is_constructible_v<StringView, T>) {
    return std::string(StringView(value));
  } else if constexpr (std::is_floating_point_v<T>) {
    return toStr(static_cast<double>(value));
  } else if constexpr (std::is_arithmetic_v<T>) {
    return std::to_string(value);
  } else {
    std::string json = detail::jsonText(Any(value));
    if (json.empty()) {
      throw LogicError("Function BT::toStr<T>() not specialized for type [",
                       demangle(typeid(T)), "]");
    }
    return json;
  }
}

//---------------------------------------------------------------- types and ports

/// A C++ type with its readable name and its string converter.
class TypeInfo {
 public:
  template <typename T>
  static TypeInfo Create() {
    TypeInfo info(typeid(T), GetAnyFromStringFunctor<T>());
    if constexpr (std::is_enum_v<T>) {
      info.enum_accepts_ = &acceptsAsEnum<T>;
    }
    return info;
  }

  TypeInfo() : type_info_(typeid(AnyTypeAllowed)), type_str_("AnyTypeAllowed") {}
  TypeInfo(std::type_index type_info, StringConverter conv);

  const std::type_index& type() const { return type_info_; }
  const std::string& typeName() const { return type_str_; }

  /// The converter's result, or an empty Any when there is no converter.
  /// Throws what the converter throws.
  Any parseString(const char* str) const;
  Any parseString(const std::string& str) const;
  template <typename T>
  Any parseString(const T&) const {
    return {};
  }

  /// False for AnyTypeAllowed and BT::Any, true for every other type.
  bool isStronglyTyped() const { return strongly_typed_; }

  const StringConverter& converter() const { return converter_; }

  /// Canopy: for an enum type made by Create<T>() (every typed port), whether
  /// `value` is one of its values by the rule of Any's conversion to it (the
  /// underlying type's range); true for any other type. A script's first
  /// write into an enum entry is checked with it.
  bool acceptsEnumValue(int64_t value) const {
    return enum_accepts_ == nullptr || enum_accepts_(value);
  }

 private:
  template <typename E>
  static bool acceptsAsEnum(int64_t value) noexcept {
    E out{};
    return detail::enumFromInt64(value, out) == detail::CastError::OK;
  }

  std::type_index type_info_;
  StringConverter converter_;
  std::string type_str_;
  bool (*enum_accepts_)(int64_t) noexcept = nullptr;
  bool strongly_typed_ = false;
};

/// A declared port: type, direction, description, optional default value.
class PortInfo : public TypeInfo {
 public:
  PortInfo(PortDirection direction = PortDirection::INOUT)
      : TypeInfo(), direction_(direction) {}
  PortInfo(PortDirection direction, std::type_index type_info, StringConverter conv)
      : TypeInfo(type_info, std::move(conv)), direction_(direction) {}
  PortInfo(PortDirection direction, TypeInfo type)
      : TypeInfo(std::move(type)), direction_(direction) {}

  PortDirection direction() const { return direction_; }
  const std::string& description() const { return description_; }
  void setDescription(StringView description) { description_ = std::string(description); }

  /// Stores the default both as a value and as text (text empty if the type
  /// cannot be printed).
  template <typename T>
  void setDefaultValue(const T& default_value) {
    default_value_ = Any(default_value);
    try {
      if constexpr (std::is_same_v<T, float>) {
        default_value_str_ = detail::shortestText(default_value);
      } else if constexpr (std::is_floating_point_v<T>) {  // double, long double
        default_value_str_ = detail::shortestText(static_cast<double>(default_value));
      } else {
        default_value_str_ = BT::toStr(default_value);
      }
    } catch (LogicError&) {
      default_value_str_.clear();
    }
  }

  const Any& defaultValue() const { return default_value_; }
  const std::string& defaultValueString() const { return default_value_str_; }

 private:
  PortDirection direction_;
  std::string description_;
  Any default_value_;
  std::string default_value_str_;
};

using PortsList = std::unordered_map<std::string, PortInfo>;

/// True if `name` can name a port: starts with a letter, no forbidden
/// character, not a reserved attribute.
bool IsAllowedPortName(StringView name);
/// `name`, `ID`, `_autoremap` and the pre/post condition attributes.
bool IsReservedAttribute(StringView name);
/// First character of `name` not allowed in names (see the XML format), or '\0'.
char findForbiddenChar(StringView name);

namespace detail {
[[noreturn]] void throwInvalidPortName(StringView name);
[[noreturn]] void throwOutputPortDefaultNotPointer();
}  // namespace detail

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> CreatePort(PortDirection direction, StringView name,
                                            StringView description = {}) {
  if (!IsAllowedPortName(name)) {
    detail::throwInvalidPortName(name);
  }
  std::pair<std::string, PortInfo> out;
  if constexpr (std::is_same_v<T, void>) {
    out = {std::string(name), PortInfo(direction)};
  } else {
    out = {std::string(name), PortInfo(direction, TypeInfo::Create<T>())};
  }
  if (!description.empty()) {
    out.second.setDescription(description);
  }
  return out;
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> InputPort(StringView name, StringView description = {}) {
  return CreatePort<T>(PortDirection::INPUT, name, description);
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(StringView name, StringView description = {}) {
  return CreatePort<T>(PortDirection::OUTPUT, name, description);
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> BidirectionalPort(StringView name,
                                                   StringView description = {}) {
  return CreatePort<T>(PortDirection::INOUT, name, description);
}

namespace details {
template <typename T = AnyTypeAllowed, typename DefaultT = T>
std::pair<std::string, PortInfo> PortWithDefault(PortDirection direction, StringView name,
                                                 const DefaultT& default_value,
                                                 StringView description) {
  auto out = CreatePort<T>(direction, name, description);
  // A bool is constructible from the pointer a string literal decays to:
  // InputPort<bool>("flag", "false") would be true. A text is a text.
  constexpr bool text_for_bool = std::is_same_v<T, bool> &&
                                 !std::is_same_v<DefaultT, std::nullptr_t> &&
                                 std::is_constructible_v<StringView, const DefaultT&>;
  if constexpr (text_for_bool && std::is_pointer_v<DefaultT>) {
    if (default_value == nullptr) {  // no text: false, as T(value) gives
      out.second.setDefaultValue(false);
      return out;
    }
  }
  if constexpr (std::is_constructible_v<T, const DefaultT&> &&
                !std::is_same_v<T, AnyTypeAllowed> && !text_for_bool) {
    out.second.setDefaultValue(T(default_value));
  } else if constexpr (std::is_constructible_v<StringView, const DefaultT&>) {
    out.second.setDefaultValue(std::string(StringView(default_value)));
  } else {
    out.second.setDefaultValue(default_value);
  }
  return out;
}
}  // namespace details

template <typename T = AnyTypeAllowed, typename DefaultT = T>
std::pair<std::string, PortInfo> InputPort(StringView name, const DefaultT& default_value,
                                           StringView description) {
  return details::PortWithDefault<T, DefaultT>(PortDirection::INPUT, name, default_value,
                                               description);
}

template <typename T = AnyTypeAllowed, typename DefaultT = T>
std::pair<std::string, PortInfo> BidirectionalPort(StringView name,
                                                   const DefaultT& default_value,
                                                   StringView description) {
  return details::PortWithDefault<T, DefaultT>(PortDirection::INOUT, name, default_value,
                                               description);
}

/// Output port whose default names a blackboard entry ("{key}"); any other
/// default throws LogicError.
template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(StringView name, StringView default_value,
                                            StringView description) {
  if (default_value.size() < 3 || default_value.front() != '{' ||
      default_value.back() != '}') {
    detail::throwOutputPortDefaultNotPointer();
  }
  return details::PortWithDefault<T, std::string>(PortDirection::OUTPUT, name,
                                                  std::string(default_value), description);
}

//---------------------------------------------------------------- traits

template <typename T, typename = void>
struct has_static_method_providedPorts : std::false_type {};

template <typename T>
struct has_static_method_providedPorts<
    T, typename std::enable_if_t<std::is_same_v<decltype(T::providedPorts()), PortsList>>>
    : std::true_type {};

template <typename T, typename = void>
struct has_static_method_metadata : std::false_type {};

template <typename T>
struct has_static_method_metadata<
    T, typename std::enable_if_t<std::is_same_v<decltype(T::metadata()), KeyValueVector>>>
    : std::true_type {};

template <typename Predicate>
using enable_if = typename std::enable_if<Predicate::value>::type*;

template <typename Predicate>
using enable_if_not = typename std::enable_if<!Predicate::value>::type*;

/// T::providedPorts() when T declares it, else an empty list.
template <typename T>
inline PortsList getProvidedPorts() {
  if constexpr (has_static_method_providedPorts<T>::value) {
    return T::providedPorts();
  } else {
    return {};
  }
}

}  // namespace BT
