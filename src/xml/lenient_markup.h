// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tree files written for 4.x were read by tinyxml2, which takes things XML
// does not allow: a raw '<' or a bare '&' inside an attribute value
// (`_while="n < 10"`, `code="a && b"`), attributes with no space between
// them (`a="1"b="2"`), "--" inside a comment (`<!-- ----- -->`, `--->`),
// blanks before the XML declaration, a bare '&' in text, and bytes that are
// not UTF-8 (a Latin-1 file). Expat, our reader, refuses them. This makes
// such a text well-formed, with the meaning tinyxml2 gave it, so that a
// document 4.10 loaded still loads.
#pragma once

#include <string>
#include <string_view>

namespace BT::detail {

/// Writes into `out` the text with, inside attribute values, '<' as "&lt;";
/// in values and text, an '&' that starts no character or predefined entity
/// reference as "&amp;"; a space between an attribute's closing quote and a
/// name that follows it; the dashes of a comment that holds "--" or ends
/// with '-' as spaces; blanks before the XML declaration moved after it; and
/// `]]>` in text as "]]&gt;"; and each byte that starts no UTF-8 sequence
/// (in CDATA sections, processing instructions and DOCTYPEs too) as the UTF-8
/// form of the Latin-1 character of its value (the result is UTF-8: parse
/// it as UTF-8, whatever its declaration says). Newlines are kept, so line
/// numbers do not change. With `latin1` (the document declares ISO-8859-1)
/// every byte >= 0x80 is a Latin-1 character, also where it and the next
/// would form a UTF-8 sequence. Returns false (and `out` is unspecified)
/// when nothing needed a change.
bool makeWellFormed(std::string_view text, std::string& out, bool latin1 = false);

}  // namespace BT::detail
