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

/// The polymorphic shared_ptr conversion (no registry: empty result).
Any polymorphicCastImpl(const std::shared_ptr<PolymorphicCastRegistry>& registry,
                        const Any& value, const std::type_info& wanted);

}  // namespace BT::detail
