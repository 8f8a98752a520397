// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Testing hooks of the XML reader (defined in src/xml/xml_dom.cpp).
#pragma once

#include <string>
#include <string_view>

namespace BT::detail {

/// Parses `text` into the library's XML document and describes it (one
/// element per line: name, line, attributes), or its error. With
/// `fast_scan` false only Expat parses; `*fast_scanned` tells whether the
/// fast scanner did.
std::string describeXmlDocument(std::string_view text, bool fast_scan, bool* fast_scanned);

}  // namespace BT::detail
