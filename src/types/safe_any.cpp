// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The non-template parts of BT::Any: storage management, copyInto and the
// text of conversion errors.
#include "behaviortree_cpp/utils/safe_any.hpp"

#include <charconv>
#include <system_error>

#include "behaviortree_cpp/basic_types.h"
#include "behaviortree_cpp/exceptions.h"
#include "behaviortree_cpp/utils/demangle_util.h"

namespace BT {

void Any::reset() noexcept {
  if (ops_ != nullptr) {
    ops_->destroy(buf_);
    ops_ = nullptr;
  }
  kind_ = detail::AnyKind::EMPTY;
}

void Any::copyFrom(const Any& other) {
  other.ops_->copy(buf_, other.buf_);
  ops_ = other.ops_;
}

void Any::moveFrom(Any& other) noexcept {
  other.ops_->move(buf_, other.buf_);
  ops_ = other.ops_;
  other.ops_ = nullptr;
  other.kind_ = detail::AnyKind::EMPTY;
}

Any& Any::assignSlow(const Any& other) {
  if (this == &other) {
    return *this;
  }
  if (kind_ == detail::AnyKind::STRING && other.kind_ == detail::AnyKind::STRING) {
    rawString() = other.rawString();  // keeps our capacity: no allocation when it fits
    original_ = other.original_;
    return *this;
  }
  Any copy(other);
  *this = std::move(copy);
  return *this;
}

void Any::assignSameKind(const Any& other) {
  if (ops_ == nullptr) {
    num_ = other.num_;
  } else if (kind_ == detail::AnyKind::STRING) {
    rawString() = other.rawString();
  } else {
    Any copy(other);
    reset();
    kind_ = copy.kind_;
    moveFrom(copy);
  }
}

const std::type_info& Any::castedType() const noexcept {
  switch (kind_) {
    case detail::AnyKind::INT64:
      return typeid(int64_t);
    case detail::AnyKind::UINT64:
      return typeid(uint64_t);
    case detail::AnyKind::DOUBLE:
      return typeid(double);
    case detail::AnyKind::STRING:
      return typeid(std::string);
    case detail::AnyKind::OTHER:
      return *ops_->stored;
    default:
      return typeid(void);  // empty, as 4.x's empty linb::any
  }
}

void* Any::rawPtr(const std::type_info& wanted) noexcept {
  switch (kind_) {
    case detail::AnyKind::INT64:
      return wanted == typeid(int64_t) ? &num_.i64 : nullptr;
    case detail::AnyKind::UINT64:
      return wanted == typeid(uint64_t) ? &num_.u64 : nullptr;
    case detail::AnyKind::DOUBLE:
      return wanted == typeid(double) ? &num_.f64 : nullptr;
    case detail::AnyKind::STRING:
    case detail::AnyKind::OTHER:
      return *ops_->stored == wanted ? ops_->get(buf_) : nullptr;
    default:
      return nullptr;
  }
}

void Any::moveInto(Any& dst) {
  using detail::AnyKind;
  const bool same_object =
      kind_ == AnyKind::OTHER && dst.kind_ == AnyKind::OTHER && *ops_->stored == *dst.ops_->stored;
  if (dst.empty() || same_object) {
    const std::type_index original = dst.empty() ? original_ : dst.original_;
    dst = std::move(*this);
    dst.original_ = original;  // as copyInto: dst keeps its original type
    return;
  }
  copyInto(dst);
}

void Any::copyInto(Any& dst) const {
  using detail::AnyKind;
  if (dst.empty()) {
    dst = *this;
    return;
  }
  const bool same_storage =
      kind_ == dst.kind_ && (kind_ != AnyKind::OTHER || *ops_->stored == *dst.ops_->stored);
  if (same_storage) {
    dst.assignSameKind(*this);
    return;
  }
  if (isNumber() && dst.isNumber()) {
    detail::CastError err = detail::CastError::OK;
    switch (dst.kind_) {
      case AnyKind::INT64: {
        int64_t v = 0;
        err = convertTo(v);
        if (err == detail::CastError::OK) {
          dst.num_.i64 = v;
        }
        break;
      }
      case AnyKind::UINT64: {
        uint64_t v = 0;
        err = convertTo(v);
        if (err == detail::CastError::OK) {
          dst.num_.u64 = v;
        }
        break;
      }
      default: {
        double v = 0;
        err = convertTo(v);
        if (err == detail::CastError::OK) {
          dst.num_.f64 = v;
        }
        break;
      }
    }
    if (err != detail::CastError::OK) {
      throw std::runtime_error(detail::castErrorMessage(err, type(), dst.type(), *this));
    }
    return;
  }
  throw std::runtime_error("Any::copyInto fails");
}

namespace detail {

CastError stringToDouble(std::string_view text, double& out) noexcept {
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() ? CastError::OK : CastError::STRING_TO_NUMBER;
}

CastError stringToFloat(std::string_view text, float& out) noexcept {
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() ? CastError::OK : CastError::STRING_TO_NUMBER;
}

CastError stringToInt64(std::string_view text, int64_t& out) noexcept {
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() ? CastError::OK : CastError::STRING_TO_NUMBER;
}

CastError stringToUint64(std::string_view text, uint64_t& out) noexcept {
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() ? CastError::OK : CastError::STRING_TO_NUMBER;
}

namespace {
std::string valueText(const Any& value) {
  switch (value.kind()) {
    case AnyKind::INT64:
      return std::to_string(value.rawInt64());
    case AnyKind::UINT64:
      return std::to_string(value.rawUint64());
    case AnyKind::DOUBLE:
      // Shortest exact text: std::to_string's "%f" wrote 1e300 with 300
      // digits into the message and 1e-9 as 0.000000.
      return shortestText(value.rawDouble());
    case AnyKind::STRING:
      return "'" + value.rawString() + "'";
    default:
      return "value";
  }
}
}  // namespace

std::string castErrorMessage(CastError error, const std::type_index& from,
                             const std::type_index& to, const Any& value) {
  switch (error) {
    case CastError::OK:
      return {};
    case CastError::EMPTY:
      return "Any::cast failed because it is empty";
    case CastError::STRING_TO_NUMBER:
      return "Any failed string to number conversion";
    case CastError::TO_ENUM:
      return "Any::cast failed to cast to enum type";
    case CastError::NEGATIVE_TO_UNSIGNED:
      return StrCat("Value is negative and can't be converted to unsigned: ", valueText(value),
                    " to [", demangle(to), "]");
    case CastError::ABOVE_MAX:
      return StrCat("Value outside the max numerical limit: ", valueText(value),
                    " does not fit in [", demangle(to), "]");
    case CastError::BELOW_MIN:
      return StrCat("Value outside the lowest numerical limit: ", valueText(value),
                    " does not fit in [", demangle(to), "]");
    case CastError::FLOAT_TO_INT:
      return "Invalid floating point to integer conversion";
    case CastError::INT_TO_BOOL:
      return "Implicit casting to bool is not allowed";
    case CastError::LOSS_OF_PRECISION:
      return StrCat(
          "Loss of precision when converting a large integer number to floating point:",
          value.kind() == AnyKind::UINT64 ? std::to_string(value.rawUint64())
                                          : std::to_string(value.rawInt64()));
    case CastError::NO_SAFE_CONVERSION:
      break;
  }
  return StrCat("[Any::convert]: no known safe conversion between [", demangle(from), "] and [",
                demangle(to), "]");
}

}  // namespace detail

}  // namespace BT
