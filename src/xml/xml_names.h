// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What may be an element or attribute name, for the writers: a registration
// ID that is not one is written in the explicit form, or left out of the
// schema, instead of giving a document no reader accepts.
#pragma once

#include <string_view>

namespace BT::detail {

/// XML 1.0 "Name" (§2.3), or "NCName" (no ':') when `colon_allowed` is
/// false, with every byte of a multi-byte UTF-8 sequence taken as a name
/// character.
inline bool isXmlName(std::string_view name, bool colon_allowed = true) {
  const auto start = [colon_allowed](unsigned char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c >= 0x80 ||
           (c == ':' && colon_allowed);
  };
  const auto rest = [&start](unsigned char c) {
    return start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
  };
  if (name.empty() || !start(static_cast<unsigned char>(name.front()))) {
    return false;
  }
  for (size_t i = 1; i < name.size(); i++) {
    if (!rest(static_cast<unsigned char>(name[i]))) {
      return false;
    }
  }
  return true;
}

/// The element names of the explicit form <Action ID="...">: a node
/// registered under one of them is written in that form, as is a node whose
/// ID is not an element name.
inline bool isExplicitFormName(std::string_view id) {
  return id == "Action" || id == "Condition" || id == "Control" || id == "Decorator";
}

}  // namespace BT::detail
