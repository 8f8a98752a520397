// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "script/value_ops.h"

#include <charconv>
#include <cmath>

#include "behaviortree_cpp/utils/demangle_util.h"
#include "types/numeric_safety.h"

namespace BT::script {

namespace {

[[noreturn]] void fail(std::string message) { throw RuntimeError(message); }

double toDouble(const Any& value) {
  // The two common kinds first, without the general conversion.
  if (value.kind() == detail::AnyKind::DOUBLE) {
    return value.rawDouble();
  }
  constexpr int64_t kMaxExact = kMaxExactInteger;
  if (value.kind() == detail::AnyKind::INT64 && value.rawInt64() <= kMaxExact &&
      value.rawInt64() >= -kMaxExact) {
    return static_cast<double>(value.rawInt64());
  }
  double out = 0;
  const detail::CastError err = value.convertTo(out);
  if (err != detail::CastError::OK) {
    fail(detail::castErrorMessage(err, value.type(), typeid(double), value));
  }
  return out;
}

std::string numberText(const Any& value) {
  switch (value.kind()) {
    case detail::AnyKind::INT64:
      return std::to_string(value.rawInt64());
    case detail::AnyKind::UINT64:
      return std::to_string(value.rawUint64());
    default:
      // std::to_string's "%f": six decimals, never cut (1e300 has 301 digits
      // before the point; a 64-byte buffer kept the first 63 characters).
      return std::to_string(value.rawDouble());
  }
}

std::string text(const Any& value) {
  return value.isString() ? value.rawString() : numberText(value);
}

double parseNumberPrefix(const std::string& text) {
  double out = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  if (res.ec != std::errc()) {
    fail("Any failed string to number conversion");
  }
  return out;
}

// 'true' -> 1, 'false' -> 0, an enum name -> its value, else a numeric prefix.
double extendedStringToNumber(const std::string& text, const EnumsTable* enums) {
  if (text == "true") {
    return 1;
  }
  if (text == "false") {
    return 0;
  }
  if (enums != nullptr) {
    if (auto it = enums->find(text); it != enums->end()) {
      return it->second;
    }
  }
  return parseNumberPrefix(text);
}

int64_t toInt64Exact(const Any& value) {
  int64_t out = 0;
  if (value.convertTo(out) != detail::CastError::OK) {
    fail("Binary operators are not allowed if one of the operands is not an integer");
  }
  return out;
}

bool toBoolStrict(const Any& value) {
  if (value.kind() == detail::AnyKind::DOUBLE) {
    return value.rawDouble() != 0;
  }
  bool out = false;
  if (value.convertTo(out) != detail::CastError::OK) {
    fail("Logic operators are not allowed if one of the operands is not castable to bool");
  }
  return out;
}

void checkInitialized(Op op, const Any& left, const Any& right) {
  if (left.empty()) {
    fail(StrCat("The left operand of the operator [", opText(op), "] is not initialized"));
  }
  if (right.empty()) {
    fail(StrCat("The right operand of the operator [", opText(op), "] is not initialized"));
  }
}

std::string typeNameOf(const Any& value) { return demangle(value.type()); }

[[noreturn]] void failAssign(const std::string& key, const std::string& destination_type,
                             const std::string& detail) {
  fail(StrCat("Error assigning a value to entry [", key, "] with type [", destination_type,
              "]. \n", detail));
}

}  // namespace

void applyUnary(Op op, Any& value) {
  if (value.isNumber()) {
    const double number = toDouble(value);
    switch (op) {
      case Op::NEGATE:
        value = Any(-number);
        return;
      case Op::COMPLEMENT:
        if (!(number >= -9223372036854775808.0 && number < 9223372036854775808.0)) {
          fail("Number out of range for bitwise operation");
        }
        value = Any(static_cast<double>(~static_cast<int64_t>(number)));
        return;
      default:
        value = Any(number == 0 ? 1.0 : 0.0);
        return;
    }
  }
  if (value.isString()) {
    fail("Invalid operator for std::string");
  }
  fail("ExprUnaryArithmetic: undefined");
}

void applyBinary(Op op, Any& left, const Any& right) {
  checkInitialized(op, left, right);
  if (left.isNumber() && right.isNumber()) {
    switch (op) {
      case Op::ADD:
        left = Any(toDouble(left) + toDouble(right));
        return;
      case Op::SUB:
        left = Any(toDouble(left) - toDouble(right));
        return;
      case Op::MUL:
        left = Any(toDouble(left) * toDouble(right));
        return;
      case Op::DIV:
        left = Any(toDouble(left) / toDouble(right));
        return;
      case Op::BIT_AND:
        left = Any(static_cast<double>(toInt64Exact(left) & toInt64Exact(right)));
        return;
      case Op::BIT_OR:
        left = Any(static_cast<double>(toInt64Exact(left) | toInt64Exact(right)));
        return;
      case Op::BIT_XOR:
        left = Any(static_cast<double>(toInt64Exact(left) ^ toInt64Exact(right)));
        return;
      case Op::AND: {
        const bool a = toBoolStrict(left);
        const bool b = toBoolStrict(right);
        left = Any(a && b ? 1.0 : 0.0);
        return;
      }
      case Op::OR: {
        const bool a = toBoolStrict(left);
        const bool b = toBoolStrict(right);
        left = Any(a || b ? 1.0 : 0.0);
        return;
      }
      default:
        break;  // ".." between two numbers (4.x silently produced an empty value)
    }
    fail("Operation not permitted");
  }
  if (op == Op::ADD && left.isString() && right.isString()) {
    left.rawString() += right.rawString();
    return;
  }
  if (op == Op::CONCAT && (left.isString() || right.isString()) &&
      (left.isString() || left.isNumber()) && (right.isString() || right.isNumber())) {
    if (left.isString()) {
      // Appended in place: a stack slot keeps its string's capacity from one
      // evaluation to the next, so 'prefix ' .. name allocates nothing once
      // the slot has held a result that long.
      if (right.isString()) {
        left.rawString() += right.rawString();
      } else {
        left.rawString() += numberText(right);
      }
      return;
    }
    std::string joined = numberText(left);  // the left slot held a number: no buffer to reuse
    joined += right.rawString();
    left = Any(std::move(joined));
    return;
  }
  fail("Operation not permitted");
}

bool compare(Op op, const Any& left, const Any& right, const EnumsTable* enums) {
  checkInitialized(op, left, right);
  if (left.isString() && right.isString()) {
    return compareStrings(op, left.rawString(), right.rawString());
  }
  double a = 0;
  double b = 0;
  if (left.isNumber() && right.isNumber()) {
    a = toDouble(left);
    b = toDouble(right);
  } else if (left.isString() && right.isNumber()) {
    a = extendedStringToNumber(left.rawString(), enums);
    b = toDouble(right);
  } else if (left.isNumber() && right.isString()) {
    a = toDouble(left);
    b = extendedStringToNumber(right.rawString(), enums);
  } else {
    fail(StrCat("Can't mix different types in Comparison. Left operand [", typeNameOf(left),
                "] right operand [", typeNameOf(right), "]"));
  }
  return compareNumbers(op, a, b);
}

bool ternaryCondition(const Any& condition) {
  if (condition.empty()) {
    fail("Any::cast failed because it is empty");
  }
  if (condition.isNumber()) {
    return toDouble(condition) != 0;
  }
  if (condition.isString()) {
    return parseNumberPrefix(condition.rawString()) != 0;
  }
  fail(detail::castErrorMessage(detail::CastError::NO_SAFE_CONVERSION, condition.type(),
                                typeid(double), condition));
}

void storeAssignment(Blackboard::Entry& entry, const std::string& key, const Any& value,
                     const EnumsTable* enums) {
  Any& destination = entry.value;
  // Numbers into numbers, the common case: written in place, the entry's
  // original type kept (the same rules as the general path below).
  if (destination.kind() == value.kind() &&
      (value.kind() == detail::AnyKind::INT64 || value.kind() == detail::AnyKind::DOUBLE)) {
    destination.assignSameKind(value);
    return;
  }
  if (destination.kind() == detail::AnyKind::INT64 && value.kind() == detail::AnyKind::DOUBLE) {
    int64_t integral = 0;
    if (detail::fromDouble(value.rawDouble(), integral) == detail::CastError::OK) {
      destination.setRawInt64(integral);
      return;
    }
  }
  const TypeInfo& declared = entry.info;
  if (destination.empty()) {
    if (!declared.isStronglyTyped()) {
      destination = value;  // the first assignment fixes the type
      return;
    }
    // A typed entry never written: the value must fit the declared type
    // (4.x stored anything here; see docs/compat.md).
    if (value.isString()) {
      if (declared.converter()) {
        destination = declared.converter()(value.rawString());  // converter errors propagate
        return;
      }
      failAssign(key, declared.typeName(),
                 "The right operand is a string, can't convert to " + declared.typeName());
    }
    if (value.isNumber()) {
      if (Any stored = detail::numberForDeclaredEntry(declared, value); !stored.empty()) {
        destination = std::move(stored);
        return;
      }
      failAssign(key, declared.typeName(),
                 StrCat("The right operand has type [", typeNameOf(value),
                        "] and can't be converted to [", declared.typeName(), "]"));
    }
    if (value.type() != declared.type()) {
      failAssign(key, declared.typeName(),
                 StrCat("The right operand has type [", typeNameOf(value),
                        "] and can't be converted to [", declared.typeName(), "]"));
    }
    destination = value;
    return;
  }
  // Type names are only built for error messages (demangling allocates).
  const auto destination_type = [&destination] { return typeNameOf(destination); };
  if (value.isString() && !destination.isString()) {
    if (declared.isStronglyTyped() && declared.converter()) {
      // The converter's value has the declared type (a string entry that
      // held a number, its N5 first write, becomes a string again).
      destination = declared.converter()(value.rawString());
      return;
    }
    if (destination.isNumber()) {
      destination = Any(extendedStringToNumber(value.rawString(), enums));
      return;
    }
    failAssign(key, destination_type(),
               "The right operand is a string, can't convert to " + destination_type());
  }
  const bool same_kind = destination.kind() == value.kind() &&
                         (destination.kind() != detail::AnyKind::OTHER ||
                          destination.castedType() == value.castedType());
  if (same_kind) {
    destination.assignSameKind(value);  // keeps the entry's original type
    return;
  }
  if (destination.isNumber() && value.isNumber()) {
    Any converted = destination;
    try {
      value.copyInto(converted);
    } catch (const std::exception&) {
      failAssign(key, destination_type(),
                 StrCat("The right operand has type [", typeNameOf(value),
                        "] and can't be converted to [", destination_type(), "]"));
    }
    destination = std::move(converted);
    return;
  }
  failAssign(key, destination_type(),
             StrCat("The right operand has type [", typeNameOf(value),
                    "] and can't be converted to [", destination_type(), "]"));
}

void storeCompound(Blackboard::Entry& entry, Op op, const Any& value) {
  Any& destination = entry.value;
  if (destination.empty()) {
    fail(StrCat("The left operand of the operator [", opText(op), "] is not initialized"));
  }
  Any result = destination;
  if (value.isNumber()) {
    if (!result.isNumber()) {
      fail("This Assignment operator can't be used with a non-numeric type");
    }
    const double a = toDouble(result);
    const double b = toDouble(value);
    switch (op) {
      case Op::ASSIGN_ADD:
        result = Any(a + b);
        break;
      case Op::ASSIGN_SUB:
        result = Any(a - b);
        break;
      case Op::ASSIGN_MUL:
        result = Any(a * b);
        break;
      default:
        result = Any(a / b);
        break;
    }
  } else if (value.isString()) {
    if (op != Op::ASSIGN_ADD) {
      fail("Operator not supported for strings");
    }
    result = Any(text(result) + value.rawString());
  }
  Any updated = destination;
  result.copyInto(updated);  // throws std::runtime_error (e.g. 3 /= 2 into an integer)
  destination = std::move(updated);
}

}  // namespace BT::script
