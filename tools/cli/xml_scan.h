// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A small reader for the XML stored in .btlog files (WriteTreeToXML output):
// the elements and their attributes, nothing else. The library's XML reader
// lives in src/ and is not installed, and third-party headers stay in src/
// (STYLE.md), so the tools carry this one.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace BT::cli {

struct ScannedElement {
  std::string name;
  /// In document order, entities decoded.
  std::vector<std::pair<std::string, std::string>> attributes;
  /// Index of the parent in the scan result; -1 for the document element.
  int parent = -1;
  int line = 0;

  /// The attribute's value, or nullptr.
  const std::string* attribute(std::string_view attribute_name) const;
};

/// The elements of an XML document in document order (a parent before its
/// children). Text, comments, processing instructions, CDATA sections and
/// DOCTYPE declarations are skipped; DTDs and external entities are not
/// supported. Throws RuntimeError("line <n>: <problem>") when the document is
/// not well formed (unclosed or mismatched tags, bad attributes, unknown
/// entities, no or several document elements). Uses no recursion, so any
/// nesting depth is fine. Thread-safe (no shared state).
std::vector<ScannedElement> scanXmlElements(std::string_view text);

}  // namespace BT::cli
