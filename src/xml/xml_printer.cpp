// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/xml_printer.h"

#include <string_view>

#include "behaviortree_cpp/exceptions.h"
#include "util/strings.h"
#include "xml/xml_names.h"

namespace BT::detail {

namespace {

// Bytes of the character at text[at] if XML 1.0 can hold it, or 0: a
// control character other than tab, newline and return has no form, not even
// a character reference, and neither has a byte that is not part of a UTF-8
// character (the document is UTF-8; written raw, a reader refuses it, or
// reads it as Latin-1, another text).
size_t writableLength(std::string_view text, size_t at) {
  const auto byte = static_cast<unsigned char>(text[at]);
  if (byte >= 0x80) {
    return xmlCharSequenceLength(text, at);
  }
  return byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r' ? 0 : 1;
}

size_t findUnwritable(std::string_view text) {
  for (size_t at = 0; at < text.size();) {
    const size_t length = writableLength(text, at);
    if (length == 0) {
      return at;
    }
    at += length;
  }
  return std::string_view::npos;
}

// A NUL as carriedForXml() carries it through tinyxml2.
bool isCarriedNul(std::string_view text, size_t at) {
  return text.size() - at >= 2 && text[at] == '\xC0' && text[at + 1] == '\x80';
}

// How many bytes a character XML cannot hold takes at text[at] (for which
// writableLength gave 0): 3 for U+FFFE and U+FFFF, well-formed UTF-8 that is
// no XML character, 2 for a carried NUL, 1 for a control character or a byte
// that is not UTF-8.
size_t unwritableLength(std::string_view text, size_t at) {
  if (isCarriedNul(text, at)) {
    return 2;
  }
  const bool non_character = text.size() - at >= 3 && text.substr(at, 2) == "\xEF\xBF" &&
                             (text[at + 2] == '\xBE' || text[at + 2] == '\xBF');
  return non_character ? 3 : 1;
}

// "the control character 0x1B", "the character U+FFFE" or "the byte 0xFC, not
// part of a UTF-8 character", for "... holds <this>, which XML 1.0 cannot
// represent".
std::string describeUnwritable(std::string_view text, size_t at) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  if (isCarriedNul(text, at)) {
    return "the control character 0x00";
  }
  const auto byte = static_cast<unsigned char>(text[at]);
  if (unwritableLength(text, at) == 3) {
    return text[at + 2] == '\xBE' ? "the character U+FFFE" : "the character U+FFFF";
  }
  const std::string hex = std::string("0x") + kDigits[byte >> 4] + kDigits[byte & 0xF];
  return byte < 0x80 ? "the control character " + hex
                     : "the byte " + hex + ", not part of a UTF-8 character";
}

// `<input_port name="speed"> in <Action ID="Drive">`: an element of a
// message by its own name or ID and its nearest named ancestor's, so that a value that
// cannot be written is found in a model of hundreds of nodes (the tag alone
// named none).
std::string describeElement(const tinyxml2::XMLElement& element) {
  // What tells an element apart: its ID or name, but a name that repeats
  // its tag (the tree writer gives one to every unnamed node) or a value
  // that cannot be written (it would be copied raw into the message); and a
  // tree copy's _fullpath (every instance of a SubTree has one).
  const auto identity = [](const tinyxml2::XMLElement& e) {
    std::string text;
    const auto usable = [&e](const char* value) {
      return value != nullptr && *value != '\0' && std::string_view(value) != e.Name() &&
             findUnwritable(value) == std::string_view::npos;
    };
    for (const char* key : {"ID", "name"}) {
      if (const char* value = e.Attribute(key); usable(value)) {
        text += std::string(" ") + key + "=\"" + detail::shownInMessage(value) + "\"";
        break;
      }
    }
    if (const char* path = e.Attribute("_fullpath"); usable(path)) {
      text += std::string(" _fullpath=\"") + detail::shownInMessage(path) + "\"";
    }
    return text;
  };
  std::string text = std::string("<") + element.Name() + identity(element) + ">";
  // The nearest enclosing element that has one (a <Metadata> of a node's
  // <MetadataFields>, a port of a node's model, a node of a tree).
  for (const tinyxml2::XMLNode* up = element.Parent(); up != nullptr; up = up->Parent()) {
    const tinyxml2::XMLElement* enclosing = up->ToElement();
    if (enclosing == nullptr) {
      continue;
    }
    if (const std::string id = identity(*enclosing); !id.empty()) {
      text += std::string(" in <") + enclosing->Name() + id + ">";
      break;
    }
  }
  return text;
}

// tinyxml2's printer gives the layout of spec 14 §1; this one also writes a
// tab, newline or return in an attribute as a character reference. Written
// raw, a reader normalises them to spaces (XML 1.0 §3.3.3, as Canopy's does),
// and the tree read back was not the tree written. A value or name that XML
// cannot hold is an error naming it (or replaced, see Unwritable), not a
// document no reader accepts.
class TreePrinter : public tinyxml2::XMLPrinter {
 public:
  explicit TreePrinter(Unwritable policy) : policy_(policy) {}

  bool VisitEnter(const tinyxml2::XMLElement& element,
                  const tinyxml2::XMLAttribute* attribute) override {
    if (!isXmlName(element.Name())) {
      throw RuntimeError("Cannot write the XML: the element name [",
                         detail::shownInMessage(element.Name()), "] is not an XML name");
    }
    const tinyxml2::XMLNode* parent = element.Parent();
    const tinyxml2::XMLElement* parent_element = parent != nullptr ? parent->ToElement() : nullptr;
    OpenElement(element.Name(), parent_element != nullptr && CompactMode(*parent_element));
    for (; attribute != nullptr; attribute = attribute->Next()) {
      if (!isXmlName(attribute->Name())) {
        if (policy_ == Unwritable::REPLACE) {
          continue;
        }
        throw RuntimeError("Cannot write the XML: the attribute name [",
                           detail::shownInMessage(attribute->Name()), "] of ",
                           describeElement(element), " is not an XML name");
      }
      const std::string_view value = attribute->Value();
      if (const size_t bad = findUnwritable(value);
          bad != std::string_view::npos && policy_ == Unwritable::THROW) {
        throw RuntimeError("Cannot write the XML: the attribute [", attribute->Name(),
                           "] of ", describeElement(element), " holds ",
                           describeUnwritable(value, bad),
                           ", which XML 1.0 cannot represent");
      }
      Write(" ");
      Write(attribute->Name());
      Write("=\"");
      writeAttributeValue(attribute->Value());
      Write("\"");
    }
    return true;
  }

  bool Visit(const tinyxml2::XMLText& text) override {
    const std::string_view value = text.Value();
    if (const size_t bad = findUnwritable(value);
        bad != std::string_view::npos && policy_ == Unwritable::THROW) {
      const tinyxml2::XMLElement* owner =
          text.Parent() != nullptr ? text.Parent()->ToElement() : nullptr;
      throw RuntimeError("Cannot write the XML: the text of ",
                         owner != nullptr ? describeElement(*owner) : std::string("<?>"),
                         " holds ", describeUnwritable(value, bad),
                         ", which XML 1.0 cannot represent");
    }
    // A return would be read back as a newline (XML 1.0 §2.11).
    std::string segment;
    for (size_t at = 0; at < value.size();) {
      const size_t length = writableLength(value, at);
      if (length == 0) {
        segment += kReplacement;  // only reached under Unwritable::REPLACE
        at += unwritableLength(value, at);
      } else if (value[at] == '\r') {
        PushText(segment.c_str());
        segment.clear();
        Write("&#13;");
        at++;
      } else {
        segment.append(value, at, length);
        at += length;
      }
    }
    PushText(segment.c_str());
    return true;
  }

 private:
  void writeAttributeValue(std::string_view value) {
    for (size_t at = 0; at < value.size();) {
      const size_t length = writableLength(value, at);
      if (length == 0) {
        Write(kReplacement);  // only reached under Unwritable::REPLACE
        at += unwritableLength(value, at);
        continue;
      }
      switch (value[at]) {
        case '&': Write("&amp;"); break;
        case '<': Write("&lt;"); break;
        case '>': Write("&gt;"); break;
        case '"': Write("&quot;"); break;
        case '\'': Write("&apos;"); break;
        case '\t': Write("&#9;"); break;
        case '\n': Write("&#10;"); break;
        case '\r': Write("&#13;"); break;
        default: Write(value.data() + at, length); break;
      }
      at += length;
    }
  }

  static constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD in UTF-8
  Unwritable policy_;
};

}  // namespace

std::string carriedForXml(std::string_view text) {
  std::string carried;
  carried.reserve(text.size());
  for (const char c : text) {
    if (c == '\0') {
      carried += "\xC0\x80";
    } else {
      carried += c;
    }
  }
  return carried;
}

std::string unwritablePartOf(std::string_view text) {
  const size_t bad = findUnwritable(text);
  return bad == std::string_view::npos ? std::string() : describeUnwritable(text, bad);
}

std::string printXml(const tinyxml2::XMLDocument& doc, Unwritable policy) {
  TreePrinter printer(policy);
  doc.Print(&printer);
  return std::string(printer.CStr(), size_t(printer.CStrSize() - 1));
}

}  // namespace BT::detail
