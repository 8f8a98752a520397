// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The meaning of every operator of the scripting language on BT::Any values
// (spec 10 §6). Failures throw RuntimeError with the spec's text; the
// evaluator adds the "Error in script [...]" prefix.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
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

//------------------------------------------------------------------ fast paths
// Inline shortcuts for the common case, numbers held as double or int64:
// each gives exactly the result of the general function it stands for, and
// returns false (doing nothing) whenever that is not obviously so.

/// The largest integer magnitude every double holds exactly (2^53 - 1).
constexpr int64_t kMaxExactInteger = (int64_t(1) << 53) - 1;

/// The value of a number that converts to double exactly.
inline bool exactDouble(const Any& value, double& out) {
  constexpr int64_t kMaxExact = kMaxExactInteger;
  if (value.kind() == detail::AnyKind::DOUBLE) {
    out = value.rawDouble();
    return true;
  }
  if (value.kind() == detail::AnyKind::INT64 && value.rawInt64() <= kMaxExact &&
      value.rawInt64() >= -kMaxExact) {
    out = static_cast<double>(value.rawInt64());
    return true;
  }
  return false;
}

/// `slot = Any(number)`, in place when the slot already holds a double.
inline void setDouble(Any& slot, double number) {
  if (slot.kind() == detail::AnyKind::DOUBLE && slot.type() == typeid(double)) {
    slot.setRawDouble(number);
  } else {
    slot = Any(number);
  }
}

/// a op b for + - * / (`op` is one of them).
inline double arithmeticOf(Op op, double a, double b) {
  switch (op) {
    case Op::ADD:
      return a + b;
    case Op::SUB:
      return a - b;
    case Op::MUL:
      return a * b;
    default:
      return a / b;
  }
}

/// applyBinary() for + - * / on two numbers.
inline bool applyArithmeticFast(Op op, Any& left, const Any& right) {
  double a = 0;
  double b = 0;
  if (op < Op::ADD || op > Op::DIV || !exactDouble(left, a) || !exactDouble(right, b)) {
    return false;
  }
  setDouble(left, arithmeticOf(op, a, b));
  return true;
}

/// a == b. The sizes and then the first bytes decide most comparisons with a
/// literal (`state == 'idle'`, all of the one-character ones) without the
/// call to memcmp that std::string's operator makes.
inline bool sameText(const std::string& a, const std::string& b) {
  const size_t size = a.size();
  if (size != b.size()) {
    return false;
  }
  if (size == 0) {
    return true;
  }
  if (a[0] != b[0]) {
    return false;
  }
  return size == 1 || std::memcmp(a.data() + 1, b.data() + 1, size - 1) == 0;
}

/// A comparison of two strings (byte order, as std::string compares).
inline bool compareStrings(Op op, const std::string& a, const std::string& b) {
  switch (op) {
    case Op::EQUAL:
      return sameText(a, b);
    case Op::NOT_EQUAL:
      return !sameText(a, b);
    case Op::LESS:
      return a < b;
    case Op::GREATER:
      return a > b;
    case Op::LESS_EQUAL:
      return !(a > b);
    default:
      return !(a < b);
  }
}

/// A comparison of two numbers: equality within FLT_EPSILON, absolute (4.x).
inline bool compareNumbers(Op op, double a, double b) {
  constexpr double kEqualityEpsilon = 1.1920929e-07;
  switch (op) {
    case Op::EQUAL:
      return std::abs(a - b) <= kEqualityEpsilon;
    case Op::NOT_EQUAL:
      return !(std::abs(a - b) <= kEqualityEpsilon);
    case Op::LESS:
      return a < b;
    case Op::GREATER:
      return a > b;
    case Op::LESS_EQUAL:
      return !(a > b);  // "not greater" (10 §6.4): true with a NaN
    default:
      return a >= b;  // exact: false with a NaN ("not less" was true)
  }
}

/// compare(), with the numeric case inline.
inline bool compareFast(Op op, const Any& left, const Any& right, const EnumsTable* enums) {
  double a = 0;
  double b = 0;
  if (!exactDouble(left, a) || !exactDouble(right, b)) {
    return compare(op, left, right, enums);
  }
  return compareNumbers(op, a, b);
}

/// storeNumberInPlace(destination, Any(value)), without building the Any.
inline bool storeDoubleInPlace(Any& destination, const double value) {
  if (destination.kind() == detail::AnyKind::INT64) {
    int64_t integral = 0;
    if (detail::fromDouble(value, integral) == detail::CastError::OK) {
      destination.setRawInt64(integral);
      return true;
    }
    return false;
  }
  if (destination.kind() == detail::AnyKind::DOUBLE) {
    destination.setRawDouble(value);
    return true;
  }
  return false;
}

/// storeAssignment() of a number into an entry holding a number of the
/// same kind, or a whole double into an int64 entry.
inline bool storeNumberInPlace(Any& destination, const Any& value) {
  if (destination.kind() == detail::AnyKind::INT64) {
    if (value.kind() == detail::AnyKind::INT64) {
      destination.setRawInt64(value.rawInt64());
      return true;
    }
    int64_t integral = 0;
    if (value.kind() == detail::AnyKind::DOUBLE &&
        detail::fromDouble(value.rawDouble(), integral) == detail::CastError::OK) {
      destination.setRawInt64(integral);
      return true;
    }
    return false;
  }
  if (destination.kind() == detail::AnyKind::DOUBLE && value.kind() == detail::AnyKind::DOUBLE) {
    destination.setRawDouble(value.rawDouble());
    return true;
  }
  return false;
}

}  // namespace BT::script
