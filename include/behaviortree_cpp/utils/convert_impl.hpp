// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// BT::details::convertNumber, the checked number conversion of
// BehaviorTree.CPP 4.x, kept for user code that calls it. It applies the
// rules BT::Any uses (04 §5: no narrowing outside the target's range, no
// negative into unsigned, no fractional double into an integer, an integer
// into bool only when 0 or 1, no integer above 2^53-1 into a floating type)
// and throws std::runtime_error when the value does not fit.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <typeindex>

#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT::details {

template <typename From, typename To>
void convertNumber(const From& source, To& target) {
  static_assert(std::is_arithmetic_v<From> && std::is_arithmetic_v<To>,
                "convertNumber converts between arithmetic types");
  detail::CastError error = detail::CastError::OK;
  if constexpr (std::is_floating_point_v<From>) {
    error = detail::fromDouble(static_cast<double>(source), target);
  } else if constexpr (std::is_same_v<From, bool>) {
    target = static_cast<To>(source);
  } else if constexpr (std::is_signed_v<From>) {
    error = detail::fromInt64(static_cast<int64_t>(source), target);
  } else {
    error = detail::fromUint64(static_cast<uint64_t>(source), target);
  }
  if (error != detail::CastError::OK) {
    throw std::runtime_error(
        detail::castErrorMessage(error, typeid(From), typeid(To), Any(source)));
  }
}

}  // namespace BT::details

/// 4.x's spelling of the numeric helpers (01 §1: `SafeAny::details`).
namespace SafeAny::details {
using BT::details::convertNumber;
}  // namespace SafeAny::details
