// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Well-formed UTF-8, for the XML reader's Latin-1 fallback, the writers'
// refusal of what a UTF-8 document cannot hold and the messages that quote
// input.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace BT::detail {

/// The length (2 to 4) of the well-formed UTF-8 sequence at text[at] (a
/// byte >= 0x80), or 0 when the bytes there are not one: overlong forms,
/// surrogates and code points above U+10FFFF are not.
inline size_t utf8SequenceLength(std::string_view text, size_t at) {
  const auto byte = [&](size_t k) -> unsigned {
    return at + k < text.size() ? static_cast<unsigned char>(text[at + k]) : 0u;
  };
  const unsigned lead = byte(0);
  size_t length = 0;
  unsigned second_low = 0x80;   // the second byte's range, narrowed for overlong
  unsigned second_high = 0xBF;  // forms, surrogates and code points above U+10FFFF
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    second_low = lead == 0xE0 ? 0xA0 : 0x80;
    second_high = lead == 0xED ? 0x9F : 0xBF;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    second_low = lead == 0xF0 ? 0x90 : 0x80;
    second_high = lead == 0xF4 ? 0x8F : 0xBF;
  } else {
    return 0;
  }
  if (byte(1) < second_low || byte(1) > second_high) {
    return 0;
  }
  for (size_t k = 2; k < length; k++) {
    if (byte(k) < 0x80 || byte(k) > 0xBF) {
      return 0;
    }
  }
  return length;
}

/// `text` with U+FFFD in place of each byte that starts no well-formed
/// UTF-8 sequence: for messages that must be UTF-8 but quote input.
inline std::string withValidUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t at = 0; at < text.size();) {
    if (static_cast<unsigned char>(text[at]) < 0x80) {
      out += text[at++];
      continue;
    }
    const size_t length = utf8SequenceLength(text, at);
    if (length == 0) {
      out += "\xEF\xBF\xBD";
      at++;
    } else {
      out.append(text, at, length);
      at += length;
    }
  }
  return out;
}

}  // namespace BT::detail
