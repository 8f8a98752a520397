// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Compile-time enumerator names, the part of the magic_enum API that
// BehaviorTree.CPP programs use (registerScriptingEnums<E>() and the
// functions at the end of this file; docs/scripting.md lists them). Written
// for Canopy:
// names are read from __PRETTY_FUNCTION__ for values in a reflection range,
// [-128, 127] unless MAGIC_ENUM_RANGE_MIN/MAX or a specialisation of
// magic_enum::customize::enum_range<E> says otherwise, and clipped to what the
// underlying type holds ([0, 127] for an unsigned one), like the original
// library.
#pragma once
// The original library's guard: a program that also includes it gets one
// definition (whichever header comes first).
#ifndef NEARGYE_MAGIC_ENUM_HPP
#define NEARGYE_MAGIC_ENUM_HPP

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string_view>
#include <type_traits>
#include <utility>

#ifndef MAGIC_ENUM_RANGE_MIN
#define MAGIC_ENUM_RANGE_MIN -128
#endif
#ifndef MAGIC_ENUM_RANGE_MAX
#define MAGIC_ENUM_RANGE_MAX 127
#endif

namespace magic_enum {

namespace customize {

/// Specialise for an enum whose values lie outside the default range:
/// `template <> struct magic_enum::customize::enum_range<Big> {
///    static constexpr int min = 0; static constexpr int max = 1000; };`
template <typename E>
struct enum_range {
  static constexpr int min = MAGIC_ENUM_RANGE_MIN;
  static constexpr int max = MAGIC_ENUM_RANGE_MAX;
};

}  // namespace customize

namespace detail {

template <typename E, E V>
constexpr std::string_view prettyValueName() noexcept {
#if defined(__clang__) || defined(__GNUC__)
  constexpr std::string_view full = __PRETTY_FUNCTION__;
#else
#error "magic_enum.hpp needs GCC or Clang"
#endif
  // GCC: "... [with E = ns::Color; E V = ns::Color::Red; ...]"
  // Clang: "... [E = ns::Color, V = ns::Color::Red]"
  constexpr auto key = full.find("V = ");
  if constexpr (key == std::string_view::npos) {
    return {};
  } else {
    constexpr std::string_view rest = full.substr(key + 4);
    constexpr auto stop = rest.find_first_of(";]");
    constexpr std::string_view value = rest.substr(0, stop);
    // A named value ends in its identifier ("ns::Color::Red", and with Clang
    // "(anonymous namespace)::Color::Red"); an invalid one prints as a number
    // or a cast ("5", "-5", "(ns::Color)5").
    constexpr auto cut = value.find_last_of(":)");
    constexpr std::string_view tail =
        cut == std::string_view::npos ? value : value.substr(cut + 1);
    // (A byte above 0x7F starts a UTF-8 letter: `Ärger` is a name.)
    if constexpr (tail.empty() ||
                  !(tail.front() == '_' || (tail.front() >= 'a' && tail.front() <= 'z') ||
                    (tail.front() >= 'A' && tail.front() <= 'Z') ||
                    static_cast<unsigned char>(tail.front()) >= 0x80)) {
      return {};
    } else {
      return tail;
    }
  }
}

// One constant evaluation per value: computed in one expression, the names
// of a wide range exhaust Clang's constexpr step budget.
template <typename E, E V>
inline constexpr std::string_view kValueName = prettyValueName<E, V>();

// A specialisation of customize::enum_range may give min, max, both (or
// neither, e.g. only is_flags): what it lacks is the default.
template <typename R, typename = void>
struct RangeMinOf {
  static constexpr long long value = MAGIC_ENUM_RANGE_MIN;
};
template <typename R>
struct RangeMinOf<R, std::void_t<decltype(R::min)>> {
  static constexpr long long value = R::min;
};
template <typename R, typename = void>
struct RangeMaxOf {
  static constexpr long long value = MAGIC_ENUM_RANGE_MAX;
};
template <typename R>
struct RangeMaxOf<R, std::void_t<decltype(R::max)>> {
  static constexpr long long value = R::max;
};

// The reflection range of E: customize::enum_range<E>, clipped to the values
// its underlying type holds.
template <typename E>
constexpr long long rangeMin() noexcept {
  using U = std::underlying_type_t<E>;
  constexpr long long wanted = RangeMinOf<customize::enum_range<E>>::value;
  constexpr long long lowest = static_cast<long long>(std::numeric_limits<U>::min());
  return wanted < lowest ? lowest : wanted;
}

template <typename E>
constexpr long long rangeMax() noexcept {
  using U = std::underlying_type_t<E>;
  constexpr long long wanted = RangeMaxOf<customize::enum_range<E>>::value;
  // Compared unsigned: the highest value of an unsigned long long does not
  // fit in a long long, and a wanted maximum at or below 0 is never clipped.
  constexpr auto highest = static_cast<unsigned long long>(std::numeric_limits<U>::max());
  if constexpr (wanted > 0 && static_cast<unsigned long long>(wanted) > highest) {
    return static_cast<long long>(highest);
  } else {
    return wanted;
  }
}

template <typename E>
constexpr size_t rangeSize() noexcept {
  constexpr long long wanted_min = RangeMinOf<customize::enum_range<E>>::value;
  constexpr long long wanted_max = RangeMaxOf<customize::enum_range<E>>::value;
  static_assert(wanted_max > wanted_min, "magic_enum::customize::enum_range requires max > min");
  static_assert(wanted_max - wanted_min < 65535,
                "magic_enum::customize::enum_range: the range must hold fewer than 65535 "
                "values");
  return rangeMax<E>() < rangeMin<E>() ? 0
                                       : static_cast<size_t>(rangeMax<E>() - rangeMin<E>() + 1);
}

template <typename E, long long Low, size_t... I>
constexpr auto allNames(std::index_sequence<I...>) noexcept {
  return std::array<std::string_view, sizeof...(I)>{
      kValueName<E, static_cast<E>(static_cast<long long>(I) + Low)>...};
}

template <typename E>
inline constexpr auto kNames =
    allNames<E, rangeMin<E>()>(std::make_index_sequence<rangeSize<E>()>{});

template <typename E>
constexpr size_t countValid() noexcept {
  size_t count = 0;
  for (const auto& name : kNames<E>) {
    count += name.empty() ? 0U : 1U;
  }
  return count;
}

template <typename E>
constexpr auto buildEntries() noexcept {
  std::array<std::pair<E, std::string_view>, countValid<E>()> out{};
  size_t k = 0;
  for (size_t i = 0; i < kNames<E>.size(); i++) {
    if (!kNames<E>[i].empty()) {
      // std::pair's assignment is not constexpr in C++17: set the members.
      out[k].first = static_cast<E>(static_cast<long long>(i) + rangeMin<E>());
      out[k].second = kNames<E>[i];
      k++;
    }
  }
  return out;
}

template <typename E>
inline constexpr auto kEntries = buildEntries<E>();

}  // namespace detail

/// (value, name) of every enumerator in the reflection range, by value.
template <typename E>
constexpr const auto& enum_entries() noexcept {
  static_assert(std::is_enum_v<E>, "magic_enum requires an enum type");
  return detail::kEntries<E>;
}

template <typename E>
constexpr size_t enum_count() noexcept {
  return detail::kEntries<E>.size();
}

template <typename E>
constexpr auto enum_values() noexcept {
  std::array<E, enum_count<E>()> out{};
  for (size_t i = 0; i < out.size(); i++) {
    out[i] = detail::kEntries<E>[i].first;
  }
  return out;
}

/// Name of `value`, or an empty view when it is not a named enumerator.
template <typename E>
constexpr std::string_view enum_name(E value) noexcept {
  for (const auto& entry : detail::kEntries<E>) {
    if (entry.first == value) {
      return entry.second;
    }
  }
  return {};
}

/// The enumerator called `name`, if any.
template <typename E>
constexpr std::optional<E> enum_cast(std::string_view name) noexcept {
  for (const auto& entry : detail::kEntries<E>) {
    if (entry.second == name) {
      return entry.first;
    }
  }
  return std::nullopt;
}

/// The named enumerator whose value is `value`, if any.
template <typename E>
constexpr std::optional<E> enum_cast(std::underlying_type_t<E> value) noexcept {
  for (const auto& entry : detail::kEntries<E>) {
    if (static_cast<std::underlying_type_t<E>>(entry.first) == value) {
      return entry.first;
    }
  }
  return std::nullopt;
}

/// The value of `value` as its underlying type.
template <typename E>
constexpr std::underlying_type_t<E> enum_integer(E value) noexcept {
  return static_cast<std::underlying_type_t<E>>(value);
}

/// The names of the enumerators, by value.
template <typename E>
constexpr auto enum_names() noexcept {
  std::array<std::string_view, enum_count<E>()> out{};
  for (size_t i = 0; i < out.size(); i++) {
    out[i] = detail::kEntries<E>[i].second;
  }
  return out;
}

/// The position of `value` among enum_values<E>(), if it is named.
template <typename E>
constexpr std::optional<size_t> enum_index(E value) noexcept {
  for (size_t i = 0; i < detail::kEntries<E>.size(); i++) {
    if (detail::kEntries<E>[i].first == value) {
      return i;
    }
  }
  return std::nullopt;
}

/// The enumerator at `index` of enum_values<E>().
template <typename E>
constexpr E enum_value(size_t index) noexcept {
  return detail::kEntries<E>[index].first;
}

template <typename E>
constexpr bool enum_contains(E value) noexcept {
  return enum_index(value).has_value();
}
template <typename E>
constexpr bool enum_contains(std::underlying_type_t<E> value) noexcept {
  return enum_cast<E>(value).has_value();
}
template <typename E>
constexpr bool enum_contains(std::string_view name) noexcept {
  return enum_cast<E>(name).has_value();
}

namespace detail {
template <typename E>
constexpr std::string_view prettyTypeName() noexcept {
  // GCC: "... [with E = ns::Color; ...]"; Clang: "... [E = ns::Color]"
  constexpr std::string_view full = __PRETTY_FUNCTION__;
  constexpr auto key = full.find("E = ");
  constexpr std::string_view rest = full.substr(key + 4);
  constexpr std::string_view type = rest.substr(0, rest.find_first_of(";]"));
  constexpr auto colon = type.rfind(':');
  return colon == std::string_view::npos ? type : type.substr(colon + 1);
}
}  // namespace detail

/// The enum's name without its scope ("Color" for ns::Color).
template <typename E>
constexpr std::string_view enum_type_name() noexcept {
  static_assert(std::is_enum_v<E>, "magic_enum requires an enum type");
  return detail::prettyTypeName<E>();
}

}  // namespace magic_enum

#endif  // NEARGYE_MAGIC_ENUM_HPP
