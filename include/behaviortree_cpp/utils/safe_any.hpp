// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// BT::Any: a value-semantic, type-erased holder with a small-buffer
// optimisation and *safe* numeric conversion. Integral and enum values are
// stored as int64_t (uint64_t as itself), float as double, every string
// flavour as std::string; other types as themselves, inline when they fit in
// 32 bytes. The original C++ type is kept beside the stored one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <typeinfo>
#include <utility>

#include "behaviortree_cpp/contrib/expected.hpp"

namespace BT {

template <typename T>
using Expected = nonstd::expected<T, std::string>;

class Any;

namespace detail {

/// Storage category of an Any. Numbers and strings have fixed layouts; the
/// rest goes through an AnyOps table.
enum class AnyKind : uint8_t { EMPTY, INT64, UINT64, DOUBLE, STRING, OTHER };

/// Why a conversion failed; turned into text only when a message is needed.
enum class CastError : uint8_t {
  OK,
  EMPTY,
  NO_SAFE_CONVERSION,
  STRING_TO_NUMBER,
  TO_ENUM,
  NEGATIVE_TO_UNSIGNED,
  ABOVE_MAX,
  BELOW_MIN,
  FLOAT_TO_INT,
  INT_TO_BOOL,
  LOSS_OF_PRECISION,
};

/// Copy/move/destroy table for values of kind OTHER (and STRING when it does
/// not fit inline on an exotic standard library).
struct AnyOps {
  const std::type_info* stored;
  void (*copy)(void* dst, const void* src);
  void (*move)(void* dst, void* src) noexcept;
  void (*destroy)(void* storage) noexcept;
  void* (*get)(void* storage) noexcept;
};

inline constexpr size_t kAnyInlineSize = 32;

template <typename T>
inline constexpr bool kAnyFitsInline = sizeof(T) <= kAnyInlineSize &&
                                       alignof(T) <= alignof(std::max_align_t) &&
                                       alignof(T) <= 8 &&
                                       std::is_nothrow_move_constructible_v<T>;

template <typename T>
struct AnyOpsFor {
  static void copy(void* dst, const void* src) {
    if constexpr (kAnyFitsInline<T>) {
      new (dst) T(*static_cast<const T*>(src));
    } else {
      *static_cast<T**>(dst) = new T(**static_cast<T* const*>(src));
    }
  }
  static void move(void* dst, void* src) noexcept {
    if constexpr (kAnyFitsInline<T>) {
      new (dst) T(std::move(*static_cast<T*>(src)));
      static_cast<T*>(src)->~T();
    } else {
      *static_cast<T**>(dst) = *static_cast<T**>(src);
    }
  }
  static void destroy(void* storage) noexcept {
    if constexpr (kAnyFitsInline<T>) {
      static_cast<T*>(storage)->~T();
    } else {
      delete *static_cast<T**>(storage);
    }
  }
  static void* get(void* storage) noexcept {
    if constexpr (kAnyFitsInline<T>) {
      return storage;
    } else {
      return *static_cast<T**>(storage);
    }
  }
  static inline const AnyOps table{&typeid(T), &copy, &move, &destroy, &get};
};

template <typename T>
inline constexpr bool kIsStringLike =
    std::is_same_v<T, std::string> || std::is_same_v<T, std::string_view> ||
    std::is_same_v<T, const char*> || std::is_same_v<T, char*>;

template <typename T>
inline constexpr bool kIsNumericStorage =
    (std::is_integral_v<T> || std::is_enum_v<T> || std::is_floating_point_v<T>);

/// Text of a CastError for a conversion from `from` to `to`.
std::string castErrorMessage(CastError error, const std::type_index& from,
                             const std::type_index& to, const Any& value);

/// Parses the longest numeric prefix of `text` (from_chars rules) as double.
CastError stringToDouble(std::string_view text, double& out) noexcept;
/// The same for float: a number outside float's range fails (from_chars<float>).
CastError stringToFloat(std::string_view text, float& out) noexcept;
/// Parses the longest integral prefix of `text` (from_chars rules).
CastError stringToInt64(std::string_view text, int64_t& out) noexcept;
CastError stringToUint64(std::string_view text, uint64_t& out) noexcept;

template <typename T>
CastError fromInt64(int64_t v, T& out) noexcept {
  if constexpr (std::is_same_v<T, bool>) {
    if (v != 0 && v != 1) {
      return CastError::INT_TO_BOOL;
    }
    out = (v == 1);
  } else if constexpr (std::is_floating_point_v<T>) {
    constexpr int64_t kMaxExact = (int64_t(1) << 53) - 1;
    if (v > kMaxExact || v < -kMaxExact) {
      return CastError::LOSS_OF_PRECISION;
    }
    out = static_cast<T>(v);
  } else if constexpr (std::is_unsigned_v<T>) {
    if (v < 0) {
      return CastError::NEGATIVE_TO_UNSIGNED;
    }
    if (static_cast<uint64_t>(v) > static_cast<uint64_t>(std::numeric_limits<T>::max())) {
      return CastError::ABOVE_MAX;
    }
    out = static_cast<T>(v);
  } else {
    if (v > static_cast<int64_t>(std::numeric_limits<T>::max())) {
      return CastError::ABOVE_MAX;
    }
    if (v < static_cast<int64_t>(std::numeric_limits<T>::min())) {
      return CastError::BELOW_MIN;
    }
    out = static_cast<T>(v);
  }
  return CastError::OK;
}

template <typename T>
CastError fromUint64(uint64_t v, T& out) noexcept {
  if constexpr (std::is_same_v<T, bool>) {
    if (v > 1) {
      return CastError::INT_TO_BOOL;
    }
    out = (v == 1);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (v > (uint64_t(1) << 53) - 1) {
      return CastError::LOSS_OF_PRECISION;
    }
    out = static_cast<T>(v);
  } else {
    if (v > static_cast<uint64_t>(std::numeric_limits<T>::max())) {
      return CastError::ABOVE_MAX;
    }
    out = static_cast<T>(v);
  }
  return CastError::OK;
}

/// `v` as enum E, checked against E's underlying type: a number cut to its
/// low bits would be another enumerator. A 64-bit unsigned enum takes every
/// int64 as its bits, because Any(E) stores such an enum that way (a mask's
/// ~0ull is -1); so a script's -1 and a port literal "-1" both give ~0.
template <typename E>
CastError enumFromInt64(int64_t v, E& out) noexcept {
  using Underlying = std::underlying_type_t<E>;
  Underlying number{};
  if constexpr (std::is_unsigned_v<Underlying> && sizeof(Underlying) == 8) {
    number = static_cast<Underlying>(v);
  } else if (fromInt64(v, number) != CastError::OK) {
    return CastError::TO_ENUM;
  }
  out = static_cast<E>(number);
  return CastError::OK;
}

template <typename T>
CastError fromDouble(double v, T& out) noexcept {
  if constexpr (std::is_same_v<T, bool>) {
    out = static_cast<bool>(v);
  } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, long double>) {
    out = static_cast<T>(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    const bool finite = v == v && v != std::numeric_limits<double>::infinity() &&
                        v != -std::numeric_limits<double>::infinity();
    if (finite && v > static_cast<double>(std::numeric_limits<T>::max())) {
      return CastError::ABOVE_MAX;
    }
    if (finite && v < static_cast<double>(std::numeric_limits<T>::lowest())) {
      return CastError::BELOW_MIN;
    }
    out = static_cast<T>(v);
  } else {
    // Integral target: the value must be integral and inside T's range.
    if (!(v == v)) {
      return CastError::FLOAT_TO_INT;
    }
    if (v >= -9223372036854775808.0 && v < 9223372036854775808.0) {
      const auto i = static_cast<int64_t>(v);
      if (static_cast<double>(i) != v) {
        return CastError::FLOAT_TO_INT;
      }
      return fromInt64(i, out);
    }
    if (std::is_unsigned_v<T> && v > 0 && v < 18446744073709551616.0) {
      const auto u = static_cast<uint64_t>(v);
      if (static_cast<double>(u) != v) {
        return CastError::FLOAT_TO_INT;
      }
      return fromUint64(u, out);
    }
    return v > 0 ? CastError::ABOVE_MAX : CastError::BELOW_MIN;
  }
  return CastError::OK;
}

/// The types an Any converts a value into (numbers, enums, strings, Any).
/// Every other type is only ever copied out of an Any that holds exactly it:
/// copy construction is all it needs, as in 4.x (a type without a default
/// constructor or an assignment is a valid blackboard value).
template <typename T>
inline constexpr bool kAnyConvertsTo =
    std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_same_v<T, std::string> ||
    std::is_same_v<T, Any>;

}  // namespace detail

/// Type-erased value. Copyable and movable; not thread-safe (the blackboard
/// locks entries around every access).
class Any {
 public:
  Any() noexcept : original_(typeid(void)) {}

  /// An empty value that carries a type (used to declare blackboard entries).
  explicit Any(const std::type_index& type) noexcept : original_(type) {}

  // Numbers and empty values (no ops table) are copied inline; strings and
  // other types go through their ops table.
  Any(const Any& other) : original_(other.original_), kind_(other.kind_) {
    if (other.ops_ == nullptr) {
      num_ = other.num_;
    } else {
      copyFrom(other);
    }
  }
  Any(Any&& other) noexcept : original_(other.original_), kind_(other.kind_) {
    if (other.ops_ == nullptr) {
      num_ = other.num_;
    } else {
      moveFrom(other);
    }
  }
  ~Any() {
    if (ops_ != nullptr) {
      reset();
    }
  }

  Any& operator=(const Any& other) {
    if (ops_ == nullptr && other.ops_ == nullptr) {
      num_ = other.num_;
      kind_ = other.kind_;
      original_ = other.original_;
      return *this;
    }
    return assignSlow(other);
  }
  Any& operator=(Any&& other) noexcept {
    if (this != &other) {
      if (ops_ != nullptr) {
        reset();
      }
      original_ = other.original_;
      kind_ = other.kind_;
      if (other.ops_ == nullptr) {
        num_ = other.num_;
      } else {
        moveFrom(other);
      }
    }
    return *this;
  }

  // Numbers: every integral and enum type is stored as int64_t, except the
  // unsigned 64-bit types; float is stored as double.
  template <typename T, typename std::enable_if_t<detail::kIsNumericStorage<T>, int> = 0>
  Any(const T& value) noexcept : original_(typeid(T)) {
    if constexpr (std::is_floating_point_v<T>) {
      kind_ = detail::AnyKind::DOUBLE;
      num_.f64 = static_cast<double>(value);
    } else if constexpr (std::is_enum_v<T>) {
      kind_ = detail::AnyKind::INT64;
      num_.i64 = static_cast<int64_t>(value);
    } else if constexpr (std::is_unsigned_v<T> && sizeof(T) == 8) {
      kind_ = detail::AnyKind::UINT64;
      num_.u64 = value;
    } else {
      kind_ = detail::AnyKind::INT64;
      num_.i64 = static_cast<int64_t>(value);
    }
  }

  Any(const std::string& str) : original_(typeid(std::string)) { emplaceString(str); }
  Any(std::string&& str) : original_(typeid(std::string)) { emplaceString(std::move(str)); }
  Any(const char* str) : original_(typeid(std::string)) { emplaceString(std::string(str)); }
  Any(std::string_view str) : original_(typeid(std::string)) {
    emplaceString(std::string(str));
  }

  template <typename T,
            typename std::enable_if_t<!detail::kIsNumericStorage<std::decay_t<T>> &&
                                          !detail::kIsStringLike<std::decay_t<T>> &&
                                          !std::is_same_v<std::decay_t<T>, Any> &&
                                          !std::is_same_v<std::decay_t<T>, std::type_index> &&
                                          !std::is_array_v<std::remove_reference_t<T>>,
                                      int> = 0>
  Any(T&& value) : original_(typeid(std::decay_t<T>)) {
    using D = std::decay_t<T>;
    static_assert(std::is_copy_constructible_v<D>, "BT::Any requires copyable types");
    ops_ = &detail::AnyOpsFor<D>::table;
    kind_ = detail::AnyKind::OTHER;
    if constexpr (detail::kAnyFitsInline<D>) {
      new (buf_) D(std::forward<T>(value));
    } else {
      *reinterpret_cast<D**>(buf_) = new D(std::forward<T>(value));
    }
  }

  /// Original C++ type (typeid(void) for a default-constructed Any).
  const std::type_index& type() const noexcept { return original_; }
  /// Type of the stored representation (int64_t, uint64_t, double, std::string,
  /// ...; void when empty), as 4.x's type_info (a std::type_index converts).
  const std::type_info& castedType() const noexcept;

  bool empty() const noexcept { return kind_ == detail::AnyKind::EMPTY; }
  bool isNumber() const noexcept {
    return kind_ == detail::AnyKind::INT64 || kind_ == detail::AnyKind::UINT64 ||
           kind_ == detail::AnyKind::DOUBLE;
  }
  bool isIntegral() const noexcept {
    return kind_ == detail::AnyKind::INT64 || kind_ == detail::AnyKind::UINT64;
  }
  bool isString() const noexcept { return kind_ == detail::AnyKind::STRING; }
  /// True when the original type is exactly T.
  template <typename T>
  bool isType() const noexcept {
    return original_ == typeid(T);
  }

  /// Converts to T following the safe-conversion rules. Throws
  /// std::runtime_error("Any::cast failed because it is empty") when empty;
  /// other failures are returned as the error.
  template <typename T>
  Expected<std::remove_cv_t<T>> tryCast() const {
    if (empty()) {
      throw std::runtime_error("Any::cast failed because it is empty");
    }
    using Value = std::remove_cv_t<T>;  // tryCast<const std::string>: a copy anyway
    if constexpr (!detail::kAnyConvertsTo<Value>) {
      if (const Value* stored = storedAs<Value>()) {
        return *stored;
      }
      return nonstd::make_unexpected(detail::castErrorMessage(
          detail::CastError::NO_SAFE_CONVERSION, type(), typeid(T), *this));
    } else {
      Value out{};
      const detail::CastError err = convertTo(out);
      if (err != detail::CastError::OK) {
        return nonstd::make_unexpected(
            detail::castErrorMessage(err, type(), typeid(T), *this));
      }
      return out;
    }
  }

  /// Like tryCast, but throws std::runtime_error on any failure.
  template <typename T>
  T cast() const {
    if (empty()) {
      throw std::runtime_error("Any::cast failed because it is empty");
    }
    using Value = std::remove_cv_t<T>;
    if constexpr (!detail::kAnyConvertsTo<Value>) {
      if (const Value* stored = storedAs<Value>()) {
        return *stored;
      }
      throw std::runtime_error(detail::castErrorMessage(
          detail::CastError::NO_SAFE_CONVERSION, type(), typeid(T), *this));
    } else {
      Value out{};
      const detail::CastError err = convertTo(out);
      if (err != detail::CastError::OK) {
        throw std::runtime_error(detail::castErrorMessage(err, type(), typeid(T), *this));
      }
      return out;
    }
  }

  /// Pointer to the stored object when its storage type is exactly T, else nullptr.
  template <typename T>
  T* castPtr() noexcept {
    static_assert(!std::is_same_v<T, float>, "castPtr<float> is not supported");
    return static_cast<T*>(rawPtr(typeid(T)));
  }
  template <typename T>
  const T* castPtr() const noexcept {
    static_assert(!std::is_same_v<T, float>, "castPtr<float> is not supported");
    return static_cast<const T*>(const_cast<Any*>(this)->rawPtr(typeid(T)));
  }

  /// Copies this value into `dst`: a plain copy when dst is empty; same storage
  /// (or both strings): replace the value and keep dst's original type; both
  /// numbers: convert to dst's storage with range checks. Throws
  /// std::runtime_error("Any::copyInto fails") otherwise.
  void copyInto(Any& dst) const;
  /// The same for a value the caller gives up: a value stored on the heap
  /// (a large struct, a vector) moves into dst instead of being copied.
  void moveInto(Any& dst);

  /// Conversion without exceptions or allocation; out is written only on OK.
  template <typename T>
  detail::CastError convertTo(T& out) const;

  // Canopy internals used by the blackboard and the scripting engine.
  detail::AnyKind kind() const noexcept { return kind_; }
  int64_t rawInt64() const noexcept { return num_.i64; }
  uint64_t rawUint64() const noexcept { return num_.u64; }
  double rawDouble() const noexcept { return num_.f64; }
  const std::string& rawString() const noexcept {
    return *static_cast<const std::string*>(const_cast<Any*>(this)->stringPtr());
  }
  std::string& rawString() noexcept { return *static_cast<std::string*>(stringPtr()); }
  /// Overwrite a number in place. REQUIRES: kind() is INT64 / DOUBLE.
  void setRawInt64(int64_t value) noexcept { num_.i64 = value; }
  void setRawDouble(double value) noexcept { num_.f64 = value; }
  /// Overwrites the original type tag (the stored representation is kept).
  void setOriginalType(const std::type_index& type) noexcept { original_ = type; }
  /// Assigns a number/string of the same kind in place (no allocation when the
  /// string capacity suffices). REQUIRES: kind() == other.kind().
  void assignSameKind(const Any& other);

 private:
  /// The stored object when this holds exactly a T of a type that is not
  /// converted (detail::kAnyConvertsTo).
  template <typename T>
  const T* storedAs() const noexcept {
    static_assert(!detail::kAnyConvertsTo<T>, "numbers, enums and strings are converted");
    if (kind_ == detail::AnyKind::OTHER && *ops_->stored == typeid(T)) {
      return static_cast<const T*>(ops_->get(const_cast<unsigned char*>(buf_)));
    }
    return nullptr;
  }

  void reset() noexcept;
  Any& assignSlow(const Any& other);
  void copyFrom(const Any& other);  // REQUIRES: other.ops_ != nullptr
  void moveFrom(Any& other) noexcept;  // REQUIRES: other.ops_ != nullptr
  void* rawPtr(const std::type_info& wanted) noexcept;
  void* stringPtr() noexcept {
    if constexpr (detail::kAnyFitsInline<std::string>) {
      return buf_;
    } else {
      return *reinterpret_cast<std::string**>(buf_);
    }
  }
  template <typename S>
  void emplaceString(S&& str) {
    kind_ = detail::AnyKind::STRING;
    ops_ = &detail::AnyOpsFor<std::string>::table;
    if constexpr (detail::kAnyFitsInline<std::string>) {
      new (buf_) std::string(std::forward<S>(str));
    } else {
      *reinterpret_cast<std::string**>(buf_) = new std::string(std::forward<S>(str));
    }
  }

  union Number {
    int64_t i64;
    uint64_t u64;
    double f64;
  };
  union {
    Number num_ = {0};  // empty values copy a defined number
    alignas(8) unsigned char buf_[detail::kAnyInlineSize];
  };
  const detail::AnyOps* ops_ = nullptr;
  std::type_index original_;
  detail::AnyKind kind_ = detail::AnyKind::EMPTY;
};

template <typename T>
detail::CastError Any::convertTo(T& out) const {
  using detail::AnyKind;
  using detail::CastError;
  if constexpr (std::is_same_v<T, Any>) {
    out = *this;
    return CastError::OK;
  } else if constexpr (std::is_enum_v<T>) {
    // Through the enum's underlying type, range-checked: a number it cannot
    // hold is an error, not a value cut to its low bits.
    if (kind_ == AnyKind::INT64) {
      return detail::enumFromInt64(num_.i64, out);
    }
    if (int64_t whole = 0;
        kind_ == AnyKind::DOUBLE && detail::fromDouble(num_.f64, whole) == CastError::OK) {
      return detail::enumFromInt64(whole, out);  // a script's -1 is a double
    }
    if (kind_ == AnyKind::STRING) {
      int64_t v = 0;
      return detail::stringToInt64(rawString(), v) == CastError::OK
                 ? detail::enumFromInt64(v, out)
                 : CastError::TO_ENUM;
    }
    if (kind_ == AnyKind::UINT64 || kind_ == AnyKind::DOUBLE) {
      std::underlying_type_t<T> number{};
      const CastError err = kind_ == AnyKind::UINT64 ? detail::fromUint64(num_.u64, number)
                                                     : detail::fromDouble(num_.f64, number);
      if (err != CastError::OK) {
        return CastError::TO_ENUM;
      }
      out = static_cast<T>(number);
      return CastError::OK;
    }
    if (kind_ == AnyKind::OTHER && *ops_->stored == typeid(T)) {
      out = *static_cast<const T*>(ops_->get(const_cast<unsigned char*>(buf_)));
      return CastError::OK;
    }
    return CastError::TO_ENUM;
  } else if constexpr (std::is_arithmetic_v<T>) {
    switch (kind_) {
      case AnyKind::INT64:
        return detail::fromInt64(num_.i64, out);
      case AnyKind::UINT64:
        return detail::fromUint64(num_.u64, out);
      case AnyKind::DOUBLE:
        return detail::fromDouble(num_.f64, out);
      case AnyKind::STRING:
        if constexpr (std::is_same_v<T, bool>) {
          return CastError::NO_SAFE_CONVERSION;
        } else if constexpr (std::is_same_v<T, float>) {
          return detail::stringToFloat(rawString(), out);
        } else if constexpr (std::is_floating_point_v<T>) {
          double d = 0;
          const CastError err = detail::stringToDouble(rawString(), d);
          if (err != CastError::OK) {
            return err;
          }
          out = static_cast<T>(d);
          return CastError::OK;
        } else if constexpr (std::is_unsigned_v<T>) {
          // from_chars<T> (04 §5): a number T cannot hold is a failed
          // string conversion too.
          uint64_t u = 0;
          if (detail::stringToUint64(rawString(), u) != CastError::OK ||
              detail::fromUint64(u, out) != CastError::OK) {
            return CastError::STRING_TO_NUMBER;
          }
          return CastError::OK;
        } else {
          int64_t i = 0;
          if (detail::stringToInt64(rawString(), i) != CastError::OK ||
              detail::fromInt64(i, out) != CastError::OK) {
            return CastError::STRING_TO_NUMBER;
          }
          return CastError::OK;
        }
      case AnyKind::OTHER:
        if (*ops_->stored == typeid(T)) {
          out = *static_cast<const T*>(ops_->get(const_cast<unsigned char*>(buf_)));
          return CastError::OK;
        }
        return CastError::NO_SAFE_CONVERSION;
      default:
        return CastError::EMPTY;
    }
  } else if constexpr (std::is_same_v<T, std::string>) {
    switch (kind_) {
      case AnyKind::STRING:
        out = rawString();
        return CastError::OK;
      case AnyKind::INT64:
        out = std::to_string(num_.i64);
        return CastError::OK;
      case AnyKind::UINT64:
        out = std::to_string(num_.u64);
        return CastError::OK;
      case AnyKind::DOUBLE:
        out = std::to_string(num_.f64);
        return CastError::OK;
      case AnyKind::OTHER:
        return CastError::NO_SAFE_CONVERSION;
      default:
        return CastError::EMPTY;
    }
  } else {
    if (const T* stored = storedAs<T>()) {
      out = *stored;
      return CastError::OK;
    }
    return kind_ == AnyKind::EMPTY ? CastError::EMPTY : CastError::NO_SAFE_CONVERSION;
  }
}

}  // namespace BT
