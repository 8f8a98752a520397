// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "types/numeric_safety.h"

#include <cstdint>

namespace BT::detail {

namespace {
template <typename D>
bool fits(const Any& value) {
  D converted{};
  if (value.convertTo(converted) != CastError::OK) {
    return false;
  }
  if constexpr (std::is_floating_point_v<D>) {
    // Converting back must give the same number (float loses digits).
    switch (value.kind()) {
      case AnyKind::INT64:
        return static_cast<double>(converted) == static_cast<double>(value.rawInt64()) &&
               static_cast<int64_t>(converted) == value.rawInt64();
      case AnyKind::UINT64:
        return static_cast<uint64_t>(converted) == value.rawUint64();
      case AnyKind::DOUBLE:
        return !(value.rawDouble() == value.rawDouble()) ||
               static_cast<double>(converted) == value.rawDouble();
      default:
        return false;
    }
  }
  return true;
}
}  // namespace

bool isCastingSafe(const std::type_index& declared, const Any& value) {
  if (!value.isNumber()) {
    return false;
  }
  if (declared == typeid(int8_t)) return fits<int8_t>(value);
  if (declared == typeid(int16_t)) return fits<int16_t>(value);
  if (declared == typeid(int32_t)) return fits<int32_t>(value);
  if (declared == typeid(int64_t)) return fits<int64_t>(value);
  if (declared == typeid(uint8_t)) return fits<uint8_t>(value);
  if (declared == typeid(uint16_t)) return fits<uint16_t>(value);
  if (declared == typeid(uint32_t)) return fits<uint32_t>(value);
  if (declared == typeid(uint64_t)) return fits<uint64_t>(value);
  if (declared == typeid(long long)) return fits<long long>(value);
  if (declared == typeid(unsigned long long)) return fits<unsigned long long>(value);
  if (declared == typeid(float)) return fits<float>(value);
  if (declared == typeid(double)) return fits<double>(value);
  return false;
}

Any inDeclaredKind(const std::type_index& declared, const Any& value) {
  Any stored;
  double real = 0;
  int64_t whole = 0;
  uint64_t above_int64 = 0;
  if (declared == typeid(double) || declared == typeid(float)) {
    if (value.convertTo(real) == CastError::OK) {
      stored = Any(real);
    }
  } else if (declared == typeid(uint64_t) || declared == typeid(unsigned long long)) {
    // Stored as Any(uint64_t) stores it: a later UINT64_MAX is the same kind.
    if (value.convertTo(above_int64) == CastError::OK) {
      stored = Any(above_int64);
    }
  } else if (value.convertTo(whole) == CastError::OK) {
    stored = Any(whole);
  } else if (value.convertTo(above_int64) == CastError::OK) {
    stored = Any(above_int64);
  }
  if (stored.empty()) {
    return value;  // (not reached for a value isCastingSafe accepted)
  }
  stored.setOriginalType(declared);
  return stored;
}

Any numberForDeclaredEntry(const TypeInfo& declared, const Any& value) {
  const std::type_index& type = declared.type();
  if (type == typeid(std::string)) {
    return value;
  }
  if (isCastingSafe(type, value)) {
    // `n := 10 * 3` into an int entry: an integer, not a whole double.
    return inDeclaredKind(type, value);
  }
  // bool and float take what they read back as (4.x stored any number here,
  // and these are the writes that worked: `flag := true` into a bool port's
  // entry, `ratio := 0.1` into a float's, which no exact round trip allows).
  if (type == typeid(bool)) {
    bool truth = false;
    if (value.convertTo(truth) == CastError::OK) {
      return Any(truth);
    }
    return {};
  }
  if (type == typeid(float)) {
    float narrow = 0;
    double real = 0;
    if (value.convertTo(narrow) == CastError::OK &&
        value.convertTo(real) == CastError::OK) {
      Any stored(real);
      stored.setOriginalType(type);
      return stored;
    }
    return {};
  }
  int64_t integral = 0;
  if (!declared.converter() && value.convertTo(integral) == CastError::OK &&
      declared.acceptsEnumValue(integral)) {
    // Enum declarations have no converter: an integral number (such as the
    // value of a registered enum name) is stored as the enumerator, if the
    // enum's underlying type holds it.
    Any stored(integral);
    stored.setOriginalType(type);
    return stored;
  }
  return {};
}

}  // namespace BT::detail
