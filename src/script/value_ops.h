// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The meaning of every operator of the scripting language on BT::Any values
// (spec 10 §6). Failures throw RuntimeError with the spec's text; the
// evaluator adds the "Error in script [...]" prefix.
#pragma once

#include <string>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"
#include "script/syntax.h"

namespace BT::script {

/// -x, ~x, !x applied in place.
void applyUnary(Op op, Any& value);

/// l op r for arithmetic, bitwise, logic and concatenation; the result
/// replaces `left`.
void applyBinary(Op op, Any& left, const Any& right);

/// One step of a comparison chain.
bool compare(Op op, const Any& left, const Any& right, const EnumsTable* enums);

/// Truth of a ternary condition.
bool ternaryCondition(const Any& condition);

/// `entry = value` / `entry := value` on an existing entry. REQUIRES: the
/// entry's mutex is held. Nothing is written when it throws.
void storeAssignment(Blackboard::Entry& entry, const std::string& key, const Any& value,
                     const EnumsTable* enums);

/// `entry op= value`. REQUIRES: the entry's mutex is held. Nothing is
/// written when it throws.
void storeCompound(Blackboard::Entry& entry, Op op, const Any& value);

}  // namespace BT::script
