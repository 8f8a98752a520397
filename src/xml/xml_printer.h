// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The printer of every XML Canopy writes (trees, models, the schema): the
// layout of spec 14 §1, and nothing a reader would refuse or read back as
// another text.
#pragma once

#include <tinyxml2.h>

#include <string>
#include <string_view>

namespace BT::detail {

/// What the printer does with what XML cannot hold (a control character, a
/// byte that is not UTF-8, U+FFFE, a name that is not an XML name): an error
/// for the public writers, a replacement for the observers (a tree that runs
/// must never be kept from being logged or monitored by a port's
/// "\x1b[31m"): U+FFFD for a character, an attribute left out for a name.
enum class Unwritable { THROW, REPLACE };

/// Empty if a UTF-8 XML document can hold `text`, else what it cannot
/// hold: "the control character 0x1B", "the character U+FFFE" or "the byte
/// 0xFC, not part of a UTF-8 character".
std::string unwritablePartOf(std::string_view text);

/// `text` as a tinyxml2 node can hold it. tinyxml2 takes C strings, so a
/// NUL would end the value there and another value would be written without
/// a word; a NUL is carried as the bytes C0 80 instead (its "modified UTF-8"
/// form, which no UTF-8 text holds), which the printer then refuses or
/// replaces as the control character 0x00 it stands for.
std::string carriedForXml(std::string_view text);

/// `doc` as text. Throws RuntimeError naming the element and attribute under
/// Unwritable::THROW.
std::string printXml(const tinyxml2::XMLDocument& doc, Unwritable policy = Unwritable::THROW);

}  // namespace BT::detail
