// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tree files written for 4.x were read by tinyxml2, which takes things XML
// does not allow: a raw '<' or a bare '&' inside an attribute value
// (`_while="n < 10"`, `code="a && b"`) and attributes with no space between
// them (`a="1"b="2"`). Expat, our reader, refuses them. This makes such a
// text well-formed, with the meaning tinyxml2 gave it, so that a document
// 4.10 loaded still loads.
#pragma once

#include <string>
#include <string_view>

namespace BT::detail {

/// Writes into `out` the text with, inside attribute values, '<' as "&lt;"
/// and an '&' that starts no character or predefined entity reference as
/// "&amp;", and a space between an attribute's closing quote and a name that
/// follows it. Newlines are kept, so line numbers do not change. Returns
/// false (and `out` is unspecified) when nothing needed a change.
bool makeAttributesWellFormed(std::string_view text, std::string& out);

}  // namespace BT::detail
