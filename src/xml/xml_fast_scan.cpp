// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A strict scanner for the XML behavior trees are written in: elements,
// attributes, comments, whitespace between elements and an XML
// declaration, all in ASCII. Expat costs about 120 instructions per byte of
// a tree file (it hashes every element and attribute name with SipHash,
// and copies every string through its own pools): a third of a tree's
// creation. This scanner reads each byte once and keeps the names and
// values in one copy of the text.
//
// It never decides that a document is malformed. Anything it does not know
// (a DOCTYPE, CDATA, text, a processing instruction, a byte above 0x7F, a
// character reference above 0x7F) and anything malformed makes it give up,
// and Expat parses the document from the start. So Expat remains the judge
// of well-formedness and the author of every error message; this scanner
// only accepts documents that Expat accepts, with the same elements,
// attribute values (normalised as XML says) and line numbers. The
// differential tests in tests/unit/xml/xml_fast_scan_test.cpp hold it to that.
#include <array>
#include <cstdint>
#include <cstring>

#include "xml/xml_dom.h"

namespace BT::detail {

namespace {

enum CharClass : uint8_t {
  kNameStart = 1,   // A-Z a-z _ :
  kName = 2,        // kNameStart, digits, - .
  kSpace = 4,       // the four XML white-space characters
  kValuePlain = 8,  // copied as is inside an attribute value (not < & " ')
  kCommentPlain = 16,
};

constexpr std::array<uint8_t, 256> makeClasses() {
  std::array<uint8_t, 256> classes{};
  for (int c = 0; c < 256; c++) {
    uint8_t bits = 0;
    const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
    if (letter || c == '_' || c == ':') {
      bits |= kNameStart | kName;
    }
    if ((c >= '0' && c <= '9') || c == '-' || c == '.') {
      bits |= kName;
    }
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      bits |= kSpace;
    }
    if (c >= 0x20 && c <= 0x7F && c != '<' && c != '&' && c != '"' && c != '\'') {
      bits |= kValuePlain;
    }
    if ((c >= 0x20 && c <= 0x7F && c != '-') || c == '\t' || c == '\n' || c == '\r') {
      bits |= kCommentPlain;
    }
    classes[static_cast<size_t>(c)] = bits;
  }
  return classes;
}

constexpr std::array<uint8_t, 256> kClasses = makeClasses();

inline bool is(char c, CharClass cls) {
  return (kClasses[static_cast<unsigned char>(c)] & cls) != 0;
}

}  // namespace

constexpr size_t kMaxScannedAttributes = 64;

struct XmlDocument::FastScanner {
  FastScanner(XmlDocument& document, std::string_view text) : doc(document), original(text) {}

  XmlDocument& doc;
  std::string_view original;  // line numbers are counted here
  char* begin = nullptr;      // the document's copy, rewritten in place
  char* end = nullptr;        // its terminating NUL
  char* p = nullptr;
  std::vector<XmlElement*> open;
  std::vector<XmlAttribute> attributes;  // of the start tag being read
  LineCounter lines{original};  // counted in the text as given, not the rewritten copy

  bool skipName() {
    if (!is(*p, kNameStart)) {
      return false;
    }
    do {
      ++p;
    } while (is(*p, kName));
    return true;
  }

  void skipSpace() {
    while (is(*p, kSpace)) {
      ++p;
    }
  }

  // S? '=' S? and an opening quote: true with `quote` set and `p` after it.
  bool equalsAndQuote(char& quote) {
    skipSpace();
    if (*p != '=') {
      return false;
    }
    ++p;
    skipSpace();
    quote = *p;
    if (quote != '"' && quote != '\'') {
      return false;
    }
    ++p;
    return true;
  }

  bool literal(const char* text) {
    const size_t length = std::strlen(text);
    if (static_cast<size_t>(end - p) < length || std::memcmp(p, text, length) != 0) {
      return false;
    }
    p += length;
    return true;
  }

  // "<!--" ... "-->" with no "--" inside and only ASCII characters.
  bool comment() {
    p += 4;  // past "<!--", checked by the caller
    for (;;) {
      if (is(*p, kCommentPlain)) {
        ++p;
      } else if (*p == '-' && p[1] != '-') {
        ++p;  // (a NUL after it is the end of the text: refused next round)
      } else if (*p == '-' && p[2] == '>') {
        p += 3;
        return true;
      } else {
        return false;  // "--" not closing, the end of the text, a control or non-ASCII byte
      }
    }
  }

  // White space and comments (before and after the root element).
  bool misc() {
    for (;;) {
      skipSpace();
      if (p[0] == '<' && p[1] == '!' && p[2] == '-' && p[3] == '-') {
        if (!comment()) {
          return false;
        }
      } else {
        return true;
      }
    }
  }

  // <?xml version="1.0" [encoding="UTF-8"] [standalone="yes|no"] ?>, from
  // just after "<?xml".
  enum class Pseudo { ABSENT, ACCEPTED, REFUSED };
  template <typename Accepts>
  Pseudo pseudoAttribute(const char* name, Accepts accepts) {
    char* start = p;
    skipSpace();
    if (p == start || !literal(name)) {
      p = start;
      return Pseudo::ABSENT;
    }
    char quote = 0;
    if (!equalsAndQuote(quote)) {
      return Pseudo::REFUSED;
    }
    const char* value = p;
    while (*p != quote && *p != '\0') {
      ++p;
    }
    if (*p != quote || !accepts(std::string_view(value, static_cast<size_t>(p - value)))) {
      return Pseudo::REFUSED;  // a version or an encoding this scanner does not take
    }
    ++p;
    return Pseudo::ACCEPTED;
  }

  bool declaration() {
    const auto version = [](std::string_view v) { return v == "1.0"; };
    const auto encoding = [](std::string_view v) { return v == "UTF-8" || v == "utf-8"; };
    const auto standalone = [](std::string_view v) { return v == "yes" || v == "no"; };
    if (pseudoAttribute("version", version) != Pseudo::ACCEPTED ||
        pseudoAttribute("encoding", encoding) == Pseudo::REFUSED ||
        pseudoAttribute("standalone", standalone) == Pseudo::REFUSED) {
      return false;
    }
    skipSpace();
    return literal("?>");
  }

  // A character or entity reference inside an attribute value, written at
  // `out` (never past the reference itself). Only the five predefined
  // entities and ASCII character references.
  bool reference(char*& out) {
    ++p;  // past '&'
    if (*p == '#') {
      ++p;
      const bool hex = *p == 'x';
      if (hex) {
        ++p;
      }
      uint32_t value = 0;
      int digits = 0;
      for (;; ++p, ++digits) {
        const char c = *p;
        uint32_t digit = 0;
        if (c >= '0' && c <= '9') {
          digit = static_cast<uint32_t>(c - '0');
        } else if (hex && (c | 0x20) >= 'a' && (c | 0x20) <= 'f') {
          digit = static_cast<uint32_t>((c | 0x20) - 'a' + 10);
        } else {
          break;
        }
        value = value * (hex ? 16 : 10) + digit;
        if (value >= 0x80) {
          return false;  // UTF-8 output and the Char production: Expat's job
        }
      }
      if (digits == 0 || *p != ';') {
        return false;
      }
      if (value < 0x20 && value != 0x9 && value != 0xA && value != 0xD) {
        return false;  // not an XML character
      }
      ++p;
      *out++ = static_cast<char>(value);  // a reference is not normalised
      return true;
    }
    struct Entity {
      const char* name;
      char value;
    };
    static constexpr Entity kEntities[] = {
        {"lt;", '<'}, {"gt;", '>'}, {"amp;", '&'}, {"quot;", '"'}, {"apos;", '\''}};
    for (const Entity& entity : kEntities) {
      if (literal(entity.name)) {
        *out++ = entity.value;
        return true;
      }
    }
    return false;
  }

  // The value after the opening quote, normalised in place (XML 1.0 §3.3.3:
  // each white-space character becomes a space, CR LF one space) and
  // NUL-terminated where the closing quote was.
  bool attributeValue(char quote, const char*& value) {
    char* out = p;
    value = p;
    for (;;) {
      const char c = *p;
      if (c == quote) {
        break;
      }
      if (is(c, kValuePlain) || c == '"' || c == '\'') {
        *out++ = c;
        ++p;
      } else if (c == '\t' || c == '\n') {
        *out++ = ' ';
        ++p;
      } else if (c == '\r') {
        *out++ = ' ';
        ++p;
        if (*p == '\n') {
          ++p;
        }
      } else if (c == '&') {
        if (!reference(out)) {
          return false;
        }
      } else {
        return false;  // '<', a control character, non-ASCII, the end of the text
      }
    }
    *out = '\0';
    ++p;
    return true;
  }

  // At '<' of a start tag.
  bool startTag() {
    const char* lt = p;
    ++p;
    const char* name = p;
    if (!skipName()) {
      return false;
    }
    XmlElement& element = doc.appendElement(open.empty() ? nullptr : open.back());
    element.name_ = std::string_view(name, static_cast<size_t>(p - name));
    element.line_ = lines.lineAt(static_cast<size_t>(lt - begin));
    attributes.clear();
    for (;;) {
      const char* before_space = p;
      skipSpace();
      if (*p == '>') {
        ++p;
        doc.setAttributes(element, attributes);
        open.push_back(&element);
        return true;
      }
      if (*p == '/') {
        if (p[1] != '>') {
          return false;
        }
        p += 2;
        doc.setAttributes(element, attributes);
        return true;
      }
      const char* attribute_name = p;
      if (p == before_space || !skipName()) {
        return false;  // attributes are separated by white space
      }
      const std::string_view attribute(attribute_name, static_cast<size_t>(p - attribute_name));
      char quote = 0;
      const char* value = nullptr;
      if (!equalsAndQuote(quote) || !attributeValue(quote, value)) {
        return false;
      }
      // The duplicate test compares with every earlier attribute: past a
      // few dozen (never seen in a tree), Expat's hashed test takes over, so
      // that an element with a huge number of attributes stays linear.
      if (attributes.size() >= kMaxScannedAttributes) {
        return false;
      }
      for (const XmlAttribute& earlier : attributes) {
        if (earlier.name == attribute) {
          return false;  // a duplicate attribute
        }
      }
      attributes.push_back({attribute, value});
    }
  }

  // At "</".
  bool endTag() {
    p += 2;
    const char* name = p;
    if (open.empty() || !skipName()) {
      return false;
    }
    if (std::string_view(name, static_cast<size_t>(p - name)) != open.back()->name_) {
      return false;
    }
    skipSpace();
    if (*p != '>') {
      return false;
    }
    ++p;
    open.pop_back();
    return true;
  }

  // From the root's '<' to the end of the root element.
  bool elements() {
    for (;;) {
      if (p[1] == '/') {
        if (!endTag()) {
          return false;
        }
      } else if (p[1] == '!') {
        if (p[2] != '-' || p[3] != '-' || !comment()) {
          return false;  // CDATA, a DOCTYPE, a malformed comment
        }
      } else if (p[1] == '?') {
        return false;  // a processing instruction
      } else if (!startTag()) {
        return false;
      }
      if (open.empty()) {
        return doc.root_ != nullptr;
      }
      skipSpace();
      if (*p != '<') {
        return false;  // text content, or the end of the text inside an element
      }
    }
  }

  bool run() {
    if (original.empty()) {
      return false;
    }
    char* copy = doc.storeCopy(original.data(), original.size());
    begin = copy;
    end = copy + original.size();
    p = begin;
    if (std::memchr(original.data(), '\0', original.size()) != nullptr) {
      return false;  // the copy's terminating NUL is the scanner's only end mark
    }
    if (literal("<?xml") && (!is(*p, kSpace) || !declaration())) {
      return false;  // "<?xml-stylesheet" and other instructions included
    }
    if (!misc() || *p != '<' || p[1] == '/' || p[1] == '!' || p[1] == '?') {
      return false;
    }
    if (!elements()) {
      return false;
    }
    return misc() && p == end;
  }
};

bool XmlDocument::scanCommonSubset(std::string_view text) {
  FastScanner scanner(*this, text);
  if (scanner.run()) {
    return true;
  }
  clear();  // Expat starts again from nothing
  return false;
}

}  // namespace BT::detail
