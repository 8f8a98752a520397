// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What may be an element or attribute name, for the writers: a registration
// ID that is not one is written in the explicit form, or left out of the
// schema, instead of giving a document no reader accepts.
#pragma once

#include <cstddef>
#include <string_view>

#include "util/utf8.h"

namespace BT::detail {

/// Length (2 to 4) of the well-formed UTF-8 sequence that starts `text[at]`
/// and encodes an XML 1.0 Char (§2.2: U+FFFE and U+FFFF are none), or 0. A
/// byte that starts no such sequence has no form in a UTF-8 document:
/// written as it is, a reader refuses it or reads another text.
inline size_t xmlCharSequenceLength(std::string_view text, size_t at) {
  const size_t length = utf8SequenceLength(text, at);
  if (length == 3 && text[at] == '\xEF' && text[at + 1] == '\xBF' &&
      (text[at + 2] == '\xBE' || text[at + 2] == '\xBF')) {
    return 0;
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

/// Whether a node registered as `id` may be written as the element <id>: an
/// element name, not one of the names of the explicit form <Action ID="...">
/// (05 §3), and a name the loader takes as a node type in that place
/// (modelNameOk refuses "root", "a.b", "Nav::MoveTo"). Any other node is
/// written, and validated by the schema, in the explicit form.
bool isCompactFormName(std::string_view id);

}  // namespace BT::detail
