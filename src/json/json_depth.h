// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The nesting depth of a JSON text, measured before a document is built.
// nlohmann's ordered_json copies a member's value, recursively, each time
// an object's vector of members grows (its pair<const string, json> cannot
// be moved without a possible throw), so parsing `{"a": [[[...]]], "b": 1}`
// nested 100,000 deep overflowed the stack inside parse() itself.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace BT::detail {

/// The byte offset of the first `[` or `{` of `text` nested deeper than
/// `levels`, or nothing. Brackets inside strings do not count. On a
/// malformed text the count agrees with the JSON parser's up to the
/// parser's first error, which is as far as the parser builds anything.
inline std::optional<size_t> firstJsonNestingBeyond(std::string_view text, int levels) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // an escaped character cannot end the string
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > levels) {
        return i;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace BT::detail
