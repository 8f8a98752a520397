// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// JSON form of blackboard values: the JsonExporter registry of user types,
// and helpers to define their conversion.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <list>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <typeindex>
#include <unordered_map>
#include <utility>
#include <vector>

#include "behaviortree_cpp/basic_types.h"
#include "behaviortree_cpp/contrib/json.hpp"
#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT {

/// Converts blackboard values to and from JSON: numbers, strings, bools and
/// their vectors natively, other types once registered (addConverter).
/// A process-wide singleton. Register at start-up: registration is not
/// thread-safe with concurrent conversions.
class JsonExporter {
 public:
  static JsonExporter& get();

  /// The JSON of `any`; false (destination untouched) when the type has no
  /// JSON form (including an empty value).
  bool toJson(const BT::Any& any, nlohmann::json& destination) const;

  using Entry = std::pair<BT::Any, BT::TypeInfo>;
  using ExpectedEntry = nonstd::expected<Entry, std::string>;

  /// A value from JSON: null, strings, integers, doubles, booleans, arrays
  /// of those, and objects (or arrays of objects) carrying a "__type" of a
  /// registered type.
  ExpectedEntry fromJson(const nlohmann::json& source) const;
  /// A value of the registered `type` (no "__type" needed).
  ExpectedEntry fromJson(const nlohmann::json& source, std::type_index type) const;

  template <typename T>
  Expected<T> fromJson(const nlohmann::json& source) const {
    auto entry = fromJson(source);
    if (!entry) {
      return nonstd::make_unexpected(entry.error());
    }
    return entry->first.tryCast<T>();
  }

  /// Registers T (and std::vector<T>) using nlohmann's to_json/from_json.
  template <typename T>
  void addConverter();

  /// Registers only the to-JSON direction; `add_type` adds "__type".
  template <typename T>
  void addConverter(std::function<void(const T&, nlohmann::json&)> to_json,
                    bool add_type = true);

  /// Registers only the from-JSON direction.
  template <typename T>
  void addConverter(std::function<void(const nlohmann::json&, T&)> from_json);

 private:
  using ToJsonConverter = std::function<void(const BT::Any&, nlohmann::json&)>;
  using FromJsonConverter = std::function<Entry(const nlohmann::json&)>;

  /// `type` is T, `vector_type` std::vector<T>: the typed lookup
  /// (fromJson(json, type)) finds both.
  void registerNames(const std::string& type_name, const std::type_index& type,
                     const std::type_index& vector_type, const BT::TypeInfo& info,
                     FromJsonConverter from, FromJsonConverter from_array);

  std::unordered_map<std::type_index, ToJsonConverter> to_json_converters_;
  std::unordered_map<std::string, FromJsonConverter> from_json_converters_;
  std::unordered_map<std::string, FromJsonConverter> from_json_array_converters_;
  std::unordered_map<std::type_index, FromJsonConverter> from_json_type_converters_;
  std::unordered_map<std::string, BT::TypeInfo> type_names_;
};

template <typename T>
void JsonExporter::addConverter() {
  // Through a temporary, not into `dst`: nlohmann 3.11.2's operator[] out of
  // memory leaves a value it cannot destroy (an assertion, or a null pointer
  // dereferenced), which only a temporary whose constructor throws is never asked
  // to (what it allocated leaks: docs/observability.md).
  addConverter<T>([](const T& value, nlohmann::json& dst) { dst = value; }, false);
  addConverter<T>([](const nlohmann::json& src, T& value) { src.get_to(value); });
  // The "__type" written by to_json (BT_JSON_CONVERTER) also names the type.
  nlohmann::json sample = T{};
  if (sample.is_object() && sample.contains("__type") && sample["__type"].is_string()) {
    const std::string name = sample["__type"].get<std::string>();
    registerNames(name, typeid(T), typeid(std::vector<T>), TypeInfo::Create<T>(),
                  from_json_type_converters_.at(typeid(T)),
                  from_json_array_converters_.at(demangle(typeid(T))));
  }
}

template <typename T>
void JsonExporter::addConverter(std::function<void(const T&, nlohmann::json&)> to_json,
                                bool add_type) {
  auto write = [to_json, add_type](const T& value, nlohmann::json& dst) {
    to_json(value, dst);
    if (add_type && dst.is_object()) {
      dst["__type"] = demangle(typeid(T));
    }
  };
  // Each converter made before it goes in: assigned through operator[], a
  // failed copy left an empty one there (std::bad_function_call later).
  ToJsonConverter single = [write](const BT::Any& any, nlohmann::json& dst) {
    if (const T* value = any.castPtr<T>()) {
      write(*value, dst);
    }
  };
  // The items are written directly: wrapped one by one in an Any, an enum
  // or a narrow integer is stored as an int64, which castPtr<T> does not
  // give back (the export dereferenced null).
  ToJsonConverter array = [write](const BT::Any& any, nlohmann::json& dst) {
    dst = nlohmann::json::array();
    if (const auto* items = any.castPtr<std::vector<T>>()) {
      for (const T& item : *items) {
        nlohmann::json element;
        write(item, element);
        dst.push_back(std::move(element));
      }
    }
  };
  // Both or neither.
  const bool fresh = to_json_converters_.try_emplace(typeid(T)).second;
  try {
    to_json_converters_.insert_or_assign(typeid(std::vector<T>), std::move(array));
  } catch (...) {
    if (fresh) {
      to_json_converters_.erase(typeid(T));
    }
    throw;
  }
  to_json_converters_.find(typeid(T))->second = std::move(single);
}

template <typename T>
void JsonExporter::addConverter(
    std::function<void(const nlohmann::json&, T&)> from_json) {
  FromJsonConverter single = [from_json](const nlohmann::json& src) -> Entry {
    T value{};
    from_json(src, value);
    return {BT::Any(value), TypeInfo::Create<T>()};
  };
  FromJsonConverter array = [from_json](const nlohmann::json& src) -> Entry {
    std::vector<T> values;
    for (const auto& element : src) {
      T value{};
      from_json(element, value);
      values.push_back(std::move(value));
    }
    return {BT::Any(values), TypeInfo::Create<std::vector<T>>()};
  };
  registerNames(demangle(typeid(T)), typeid(T), typeid(std::vector<T>), TypeInfo::Create<T>(),
                single, array);
}

/// Registers T with the JSON exporter (T needs nlohmann to_json/from_json).
template <typename T>
inline void RegisterJsonDefinition() {
  JsonExporter::get().addConverter<T>();
}

}  // namespace BT

namespace BT::detail {

/// The containers whose numbers readJsonField checks, element by element:
/// sequences (from a JSON array) and maps with string keys (from a JSON
/// object). nlohmann 3.11.2 reads no std::optional.
enum class JsonNumberShape { NONE, SEQUENCE, STRING_MAP };
template <JsonNumberShape kShape, typename E,
          size_t kMaxElements = std::numeric_limits<size_t>::max()>
struct JsonNumberShapeOf {
  static constexpr JsonNumberShape shape = kShape;
  using Element = E;
  // The elements nlohmann reads (a std::array takes the first N).
  static constexpr size_t max_elements = kMaxElements;
};
template <typename T>
struct JsonNumberContainer : JsonNumberShapeOf<JsonNumberShape::NONE, void> {};
template <typename E, typename A>
struct JsonNumberContainer<std::vector<E, A>>
    : JsonNumberShapeOf<JsonNumberShape::SEQUENCE, E> {};
template <typename E, size_t N>
struct JsonNumberContainer<std::array<E, N>>
    : JsonNumberShapeOf<JsonNumberShape::SEQUENCE, E, N> {};
template <typename E, typename A>
struct JsonNumberContainer<std::deque<E, A>>
    : JsonNumberShapeOf<JsonNumberShape::SEQUENCE, E> {};
template <typename E, typename A>
struct JsonNumberContainer<std::list<E, A>>
    : JsonNumberShapeOf<JsonNumberShape::SEQUENCE, E> {};
template <typename E, typename C, typename A>
struct JsonNumberContainer<std::map<std::string, E, C, A>>
    : JsonNumberShapeOf<JsonNumberShape::STRING_MAP, E> {};
template <typename E, typename H, typename Q, typename A>
struct JsonNumberContainer<std::unordered_map<std::string, E, H, Q, A>>
    : JsonNumberShapeOf<JsonNumberShape::STRING_MAP, E> {};

/// Where a checked value sits in its field ("list[1]", "table[\"a\"][0]"),
/// kept on the stack and spelled out only for an error.
struct JsonFieldPath {
  const JsonFieldPath* parent = nullptr;
  const char* field = nullptr;       // the outermost step: the field's name
  size_t index = 0;                  // a sequence's element
  const std::string* key = nullptr;  // a map's member

  std::string text() const {
    std::string out = parent != nullptr ? parent->text() : std::string();
    if (field != nullptr) {
      out += field;
    } else if (key != nullptr) {
      out += "[\"" + *key + "\"]";
    } else {
      out += "[" + std::to_string(index) + "]";
    }
    return out;
  }
};

/// Whether the JSON number `value` converts to T without leaving its range.
template <typename T>
bool fitsJsonNumber(const nlohmann::json& value) {
  using Limits = std::numeric_limits<T>;
  if constexpr (std::is_floating_point_v<T>) {
    if (!value.is_number_float()) {
      return true;  // every 64-bit integer is within a float's range
    }
    const double number = value.get<double>();
    return !std::isfinite(number) || (number >= -static_cast<double>(Limits::max()) &&
                                      number <= static_cast<double>(Limits::max()));
  } else {
    if (value.is_number_unsigned()) {
      return value.get<uint64_t>() <= static_cast<uint64_t>(Limits::max());
    }
    if (value.is_number_integer()) {
      const auto number = value.get<int64_t>();
      if constexpr (Limits::is_signed) {
        return number >= static_cast<int64_t>(Limits::min()) &&
               number <= static_cast<int64_t>(Limits::max());
      } else {
        return number >= 0 && static_cast<uint64_t>(number) <= Limits::max();
      }
    }
    // A double: its integer part must lie in [min, max], so min - 1 <
    // number < max + 1, with max + 1 = 2^digits exact (for an int64, -2^63
    // - 1 rounds to -2^63: that one is tested as equal). False for NaN.
    const double number = value.get<double>();
    const double high = std::ldexp(1.0, Limits::digits);
    const double low = Limits::is_signed ? -high : 0.0;
    return (number > low - 1.0 || number == low) && number < high;
  }
}

/// nlohmann's out_of_range 406 when `value` is a number that T cannot
/// hold, naming where it is.
template <typename T>
void checkJsonNumber(const nlohmann::json& value, const JsonFieldPath& path) {
  if (!value.is_number() || fitsJsonNumber<T>(value)) {
    return;
  }
  const std::string message = "field \"" + path.text() + "\": " + value.dump() +
                              " does not fit in [" + demangle(typeid(T)) + "]";
#if NLOHMANN_JSON_VERSION_MAJOR == 3 && NLOHMANN_JSON_VERSION_MINOR < 11
  throw nlohmann::json::out_of_range::create(406, message, value);
#else
  throw nlohmann::json::out_of_range::create(406, message, &value);
#endif
}

/// checkJsonNumber for T, or for every number a container T holds, at any
/// depth (a std::vector<std::array<int, 3>> too). A value of another shape
/// is left to nlohmann, whose conversion reports it.
template <typename T>
void checkJsonNumbers(const nlohmann::json& value, const JsonFieldPath& path) {
  using Container = JsonNumberContainer<T>;
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    checkJsonNumber<T>(value, path);
  } else if constexpr (Container::shape == JsonNumberShape::SEQUENCE) {
    if (value.is_array()) {
      const size_t read = std::min(value.size(), Container::max_elements);
      for (size_t i = 0; i < read; i++) {
        checkJsonNumbers<typename Container::Element>(value[i],
                                                      {&path, nullptr, i, nullptr});
      }
    }
  } else if constexpr (Container::shape == JsonNumberShape::STRING_MAP) {
    if (value.is_object()) {
      for (auto member = value.begin(); member != value.end(); ++member) {
        const std::string& key = member.key();
        checkJsonNumbers<typename Container::Element>(*member, {&path, nullptr, 0, &key});
      }
    }
  }
}

/// One field of a BT_JSON_CONVERTER struct: `js.at(name).get_to(field)`, but
/// a number the field cannot hold (an arithmetic field, or a number inside a
/// sequence or string-keyed map of them, at any depth) is
/// nlohmann's out_of_range (406) naming where it is. nlohmann casts, and a
/// double beyond an integer's or a float's range (`1.5e300` into an `int`)
/// made that cast undefined behaviour; an integer beyond a narrower one
/// wrapped. A fraction into an integer is still truncated, as in 4.x.
template <typename T>
void readJsonField(const nlohmann::json& js, const char* name, T& field) {
  const nlohmann::json& value = js.at(name);
  checkJsonNumbers<T>(value, JsonFieldPath{nullptr, name, 0, nullptr});
  value.get_to(field);
}

}  // namespace BT::detail

/// Defines to_json/from_json for a struct from a list of fields:
///   BT_JSON_CONVERTER(Point, p) { add_field("x", &p.x); add_field("y", &p.y); }
/// to_json writes every field and "__type": "Point"; from_json reads every
/// field (a missing one throws).
#define BT_JSON_CONVERTER(Type, var)                                           \
  template <class AddField>                                                    \
  void _JsonTypeDefinition(Type&, AddField&);                                  \
  inline void to_json(nlohmann::json& js, const Type& value) {                 \
    auto writer = [&js](const char* name, auto* field) { js[name] = *field; }; \
    _JsonTypeDefinition(const_cast<Type&>(value), writer);                     \
    js["__type"] = #Type;                                                      \
  }                                                                            \
  inline void from_json(const nlohmann::json& js, Type& value) {               \
    auto reader = [&js](const char* name, auto* field) {                       \
      BT::detail::readJsonField(js, name, *field);                             \
    };                                                                         \
    _JsonTypeDefinition(value, reader);                                        \
  }                                                                            \
  template <class AddField>                                                    \
  inline void _JsonTypeDefinition(Type& var, AddField& add_field)
