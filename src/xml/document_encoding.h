// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What a document says and shows about its encoding, for the choices the
// reader makes when Expat refuses a text: whether the 4.x-compatible rewrite
// (lenient_markup.h), which works on 8-bit text and decodes stray bytes as
// Latin-1, may be used on it, and how to read an encoding Expat does not know.
#pragma once

#include <string>
#include <string_view>

namespace BT::detail {

/// The `encoding` of the XML declaration ("" when there is none).
std::string declaredEncoding(std::string_view text);

/// Whether every byte is below 0x80: the same text in UTF-8 and in any
/// encoding that extends ASCII.
bool isAsciiOnly(std::string_view text);

/// Whether the text is UTF-16 or UTF-32 (a byte-order mark, or a NUL byte
/// among the first four, as '<' encoded in them has).
bool isWideEncoding(std::string_view text);

/// Whether the text declares DTD entities (`<!ENTITY`): a rewrite that does
/// not know them would change what their references mean.
bool declaresEntities(std::string_view text);

/// Whether `name` (any case) is one the rewrite reads correctly: none,
/// UTF-8 (also spelled "utf8"), ISO-8859-1 or US-ASCII.
bool isRewritableEncoding(std::string_view name);
/// `name` is ISO-8859-1 (any case): every byte of the text is a character.
bool isLatin1Name(std::string_view name);

/// "utf8" in any case: a common misspelling of UTF-8 that Expat refuses.
bool isUtf8Misspelling(std::string_view name);

}  // namespace BT::detail
