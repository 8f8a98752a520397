// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <typeindex>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT::detail {

/// True if the number `value` can be stored in an entry declared with the
/// numeric type `declared` without changing its value (range and exactness
/// checked in a common wide type; int -> int64_t is safe, 300 -> uint8_t is
/// not). False for non-numeric declared types.
bool isCastingSafe(const std::type_index& declared, const Any& value);

/// `value`, for which isCastingSafe(declared, value) holds, in the stored
/// kind of `declared` (double for a floating type, uint64 for a 64-bit
/// unsigned one, else int64, or uint64 above int64's range) and tagged
/// `declared`: the first value of an entry
/// declared with another number type. Kept in its own kind, a first int in
/// a double entry made every later 2.5 a failed conversion to integer, and a
/// first whole double in an int entry let a later 7.5 in.
Any inDeclaredKind(const std::type_index& declared, const Any& value);

/// The number `value` as the first value of an entry strongly typed
/// `declared` (another type than the value's), as a script's first write and
/// a JSON import store it: its text's number as it is for a std::string entry
/// (4.x stored it, a string port's reader gets its text), the declared kind
/// when it fits (inDeclaredKind), a bool or float as it reads back, an
/// integral number the enum's underlying type holds for an enum. Empty when
/// the declared type cannot take it.
Any numberForDeclaredEntry(const TypeInfo& declared, const Any& value);

/// The polymorphic shared_ptr conversion (no registry: empty result).
Any polymorphicCastImpl(const std::shared_ptr<PolymorphicCastRegistry>& registry,
                        const Any& value, const std::type_info& wanted);

}  // namespace BT::detail
