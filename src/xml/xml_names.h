// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What may be an element or attribute name, for the writers: a registration
// ID that is not one is written in the explicit form, or left out of the
// schema, instead of giving a document no reader accepts.
#pragma once

#include <cstddef>
#include <string_view>

namespace BT::detail {

/// Length (2 to 4) of the well-formed UTF-8 sequence that starts `text[at]`
/// and encodes an XML 1.0 Char (§2.2: not a surrogate, U+FFFE or U+FFFF),
/// or 0. A byte that starts no such sequence has no form in a UTF-8
/// document: written as it is, a reader refuses it or reads another text.
inline size_t xmlCharSequenceLength(std::string_view text, size_t at) {
  const auto byte = [&](size_t i) -> unsigned {
    return at + i < text.size() ? static_cast<unsigned char>(text[at + i]) : 0u;
  };
  const unsigned lead = byte(0);
  size_t length = 0;
  unsigned low = 0x80;  // the second byte's range, narrowed for overlong forms
  unsigned high = 0xBF;  // and for surrogates or code points above U+10FFFF
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    low = lead == 0xE0 ? 0xA0 : 0x80;
    high = lead == 0xED ? 0x9F : 0xBF;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    low = lead == 0xF0 ? 0x90 : 0x80;
    high = lead == 0xF4 ? 0x8F : 0xBF;
  } else {
    return 0;
  }
  if (byte(1) < low || byte(1) > high) {
    return 0;
  }
  for (size_t i = 2; i < length; i++) {
    if (byte(i) < 0x80 || byte(i) > 0xBF) {
      return 0;
    }
  }
  if (lead == 0xEF && byte(1) == 0xBF && (byte(2) == 0xBE || byte(2) == 0xBF)) {
    return 0;  // U+FFFE, U+FFFF
  }
  return length;
}

/// Whether the XML reader (expat) takes `name`, well-formed UTF-8 with a
/// byte above 0x7F, as an element name. Which non-ASCII characters a name
/// may hold depends on the XML edition a reader follows; the writers must
/// give only what Canopy's own reader reads back.
bool readerAcceptsName(std::string_view name);

/// XML 1.0 "Name" (§2.3), or "NCName" (no ':') when `colon_allowed` is
/// false, as Canopy's reader reads it: ASCII by the grammar, a name with
/// other characters as expat decides (readerAcceptsName); a byte that is not
/// UTF-8 is no name character.
inline bool isXmlName(std::string_view name, bool colon_allowed = true) {
  const auto start = [colon_allowed](unsigned char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' ||
           (c == ':' && colon_allowed);
  };
  if (name.empty()) {
    return false;
  }
  bool non_ascii = false;
  for (size_t i = 0; i < name.size(); i++) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (c >= 0x80) {
      const size_t length = xmlCharSequenceLength(name, i);
      if (length == 0) {
        return false;
      }
      non_ascii = true;
      i += length - 1;
    } else if (!start(c) && (i == 0 || !((c >= '0' && c <= '9') || c == '-' || c == '.'))) {
      return false;
    }
  }
  return !non_ascii || readerAcceptsName(name);
}

/// The element names of the explicit form <Action ID="...">: a node
/// registered under one of them is written in that form, as is a node whose
/// ID is not an element name.
inline bool isExplicitFormName(std::string_view id) {
  return id == "Action" || id == "Condition" || id == "Control" || id == "Decorator";
}

}  // namespace BT::detail
