// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// BT::SimpleString: the small string class of BehaviorTree.CPP 4.x, kept for
// user code that names it. Canopy's Any stores std::string and does not use
// this class; it is a thin wrapper with the 4.x interface.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace BT {

class SimpleString {
 public:
  SimpleString() = default;
  SimpleString(const std::string& text) : text_(text) {}  // NOLINT: implicit, as in 4.x
  SimpleString(const std::string_view& text) : text_(text) {}  // NOLINT
  SimpleString(const char* text) : text_(text != nullptr ? text : "") {}  // NOLINT
  SimpleString(const char* data, std::size_t size) : text_(data, size) {}

  std::string toStdString() const { return text_; }
  std::string_view toStdStringView() const { return text_; }
  const char* data() const { return text_.data(); }
  std::size_t size() const { return text_.size(); }
  /// Whether the text fits the small-object buffer of 4.x's layout (15 bytes).
  bool isSOO() const { return text_.size() <= kMaxSooSize; }

  bool operator==(const SimpleString& other) const { return text_ == other.text_; }
  bool operator!=(const SimpleString& other) const { return text_ != other.text_; }
  bool operator<(const SimpleString& other) const { return text_ < other.text_; }
  bool operator>(const SimpleString& other) const { return text_ > other.text_; }
  bool operator<=(const SimpleString& other) const { return text_ <= other.text_; }
  bool operator>=(const SimpleString& other) const { return text_ >= other.text_; }

 private:
  static constexpr std::size_t kMaxSooSize = 15;
  std::string text_;
};

}  // namespace BT

/// 4.x's spelling: its Any was built on SafeAny::SimpleString (01 §1).
namespace SafeAny {
using SimpleString = BT::SimpleString;
}  // namespace SafeAny
