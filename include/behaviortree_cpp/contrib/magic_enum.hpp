// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Compile-time enumerator names, the subset of the magic_enum API that
// BehaviorTree.CPP programs use (registerScriptingEnums<E>(), enum_name,
// enum_cast, enum_entries, enum_values, enum_count). Written for Canopy:
// names are read from __PRETTY_FUNCTION__ for values in [-128, 127] (or
// [0, 255] for unsigned underlying types), like the original library.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <type_traits>
#include <utility>

namespace magic_enum {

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
    // An invalid enumerator prints as a cast, e.g. "(ns::Color)5" or "5".
    if constexpr (value.empty() || value.front() == '(' ||
                  (value.front() >= '0' && value.front() <= '9') || value.front() == '-') {
      return {};
    } else {
      constexpr auto colon = value.rfind(':');
      return colon == std::string_view::npos ? value : value.substr(colon + 1);
    }
  }
}

template <typename E>
constexpr int rangeMin() noexcept {
  return std::is_unsigned_v<std::underlying_type_t<E>> ? 0 : -128;
}

inline constexpr int kRangeSize = 256;

template <typename E, size_t... I>
constexpr auto allNames(std::index_sequence<I...>) noexcept {
  return std::array<std::string_view, sizeof...(I)>{
      prettyValueName<E, static_cast<E>(static_cast<int>(I) + rangeMin<E>())>()...};
}

template <typename E>
inline constexpr auto kNames = allNames<E>(std::make_index_sequence<kRangeSize>{});

template <typename E>
constexpr size_t countValid() noexcept {
  size_t count = 0;
  for (const auto& name : kNames<E>) {
    count += name.empty() ? 0 : 1;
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
      out[k].first = static_cast<E>(static_cast<int>(i) + rangeMin<E>());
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

}  // namespace magic_enum
