// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/xml_dom.h"

#include <expat.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "xml/document_encoding.h"
#include "xml/lenient_markup.h"

namespace BT::detail {

const char* XmlElement::attribute(std::string_view name) const {
  // Attribute names are short: a size check and a byte loop beat a memcmp
  // call per attribute.
  for (const auto& attr : attributes_) {
    if (attr.name.size() == name.size()) {
      size_t i = 0;
      while (i < name.size() && attr.name[i] == name[i]) {
        i++;
      }
      if (i == name.size()) {
        return attr.value;
      }
    }
  }
  return nullptr;
}

const XmlElement* XmlElement::firstChild(std::string_view name) const {
  for (const XmlElement* child = first_child_; child != nullptr; child = child->next_sibling_) {
    if (name.empty() || child->name_ == name) {
      return child;
    }
  }
  return nullptr;
}

const XmlElement* XmlElement::nextSibling(std::string_view name) const {
  for (const XmlElement* sibling = next_sibling_; sibling != nullptr;
       sibling = sibling->next_sibling_) {
    if (name.empty() || sibling->name_ == name) {
      return sibling;
    }
  }
  return nullptr;
}

size_t XmlElement::childCount() const {
  size_t count = 0;
  for (const XmlElement* child = first_child_; child != nullptr; child = child->next_sibling_) {
    count++;
  }
  return count;
}

LineCounter::LineCounter(std::string_view text)
    : text_(text),
      has_cr_(!text.empty() && std::memchr(text.data(), '\r', text.size()) != nullptr) {}

XmlDocument::XmlDocument() = default;
XmlDocument::~XmlDocument() = default;

char* XmlDocument::storeCopy(const char* text, size_t length) {
  char* out = strings_.allocate(length + 1);
  std::memcpy(out, text, length);
  out[length] = '\0';
  return out;
}

XmlElement& XmlDocument::appendElement(XmlElement* parent) {
  XmlElement& element = *elements_.allocate(1);
  if (parent == nullptr) {
    root_ = &element;
  } else {
    if (parent->last_child_ == nullptr) {
      parent->first_child_ = &element;
    } else {
      parent->last_child_->next_sibling_ = &element;
    }
    parent->last_child_ = &element;
  }
  return element;
}

void XmlDocument::setAttributes(XmlElement& element, const std::vector<XmlAttribute>& attributes) {
  if (attributes.empty()) {
    return;
  }
  XmlAttribute* stored = attribute_store_.allocate(attributes.size());
  std::copy(attributes.begin(), attributes.end(), stored);
  element.attributes_.first_ = stored;
  element.attributes_.count_ = attributes.size();
}

void XmlDocument::clear() {
  elements_.clear();
  attribute_store_.clear();
  strings_.clear();
  root_ = nullptr;
}

struct XmlDocument::Builder {
  XmlDocument& doc;
  XML_Parser parser;
  std::vector<XmlElement*> stack;
  std::vector<XmlAttribute> attributes;  // of the element being read
  // Line numbers: Expat's XML_GetCurrentLineNumber() walks the bytes since
  // its last call one by one (a tenth of a tree's creation). Elements come in
  // document order, so counting from the previous element gives the same
  // numbers. A text with any CR keeps Expat's count: the fast scanner counts
  // those with LineCounter, and the differential tests compare the two. So
  // does a UTF-16 text, whose byte 0x0A is often half of a character (上 is
  // 0A 4E): counted as newlines, they put every later line too far.
  LineCounter lines;
  bool wide = false;

  int currentLine() {
    if (wide || lines.hasCarriageReturn()) {
      return static_cast<int>(XML_GetCurrentLineNumber(parser));
    }
    return lines.lineAt(static_cast<size_t>(XML_GetCurrentByteIndex(parser)));
  }

  static void onStart(void* data, const XML_Char* name, const XML_Char** attributes) {
    auto& self = *static_cast<Builder*>(data);
    XmlDocument& doc = self.doc;
    XmlElement& element = doc.appendElement(self.stack.empty() ? nullptr : self.stack.back());
    element.name_ = std::string_view(doc.store(name, std::strlen(name)));
    element.line_ = self.currentLine();
    self.attributes.clear();
    for (const XML_Char** attr = attributes; *attr != nullptr; attr += 2) {
      const char* attr_name = doc.store(attr[0], std::strlen(attr[0]));
      const char* attr_value = doc.store(attr[1], std::strlen(attr[1]));
      self.attributes.push_back({std::string_view(attr_name), attr_value});
    }
    doc.setAttributes(element, self.attributes);
    self.stack.push_back(&element);
  }

  static void onEnd(void* data, const XML_Char* /*name*/) {
    static_cast<Builder*>(data)->stack.pop_back();
  }
};

bool XmlDocument::parse(std::string_view text, bool fast_scan) {
  clear();
  error_.clear();
  error_line_ = 0;
  fast_scanned_ = fast_scan && scanCommonSubset(text);
  if (fast_scanned_) {
    return true;
  }
  // The document's own encoding declaration decides (ISO-8859-1 is read as
  // such); none means UTF-8.
  if (parseWithExpat(text, nullptr)) {
    return true;
  }
  const std::string declared = declaredEncoding(text);
  const bool ascii = isAsciiOnly(text);
  if (error_ == XML_ErrorString(XML_ERROR_UNKNOWN_ENCODING)) {
    // 4.x ignored the declaration. That reads a text that is all ASCII
    // right in any encoding extending it ("windows-1252", "KOI8-R"), and
    // "utf8" is UTF-8's misspelling; any other text would be decoded with a
    // charset it does not declare, so it is refused.
    if (!ascii && !isUtf8Misspelling(declared)) {
      error_ = "the document declares the encoding '" + declared +
               "', which this reader cannot decode (it reads UTF-8, UTF-16, ISO-8859-1 and "
               "US-ASCII): convert the file to UTF-8";
      error_line_ = 1;
      return false;
    }
    if (parseWithExpat(text, "UTF-8")) {
      return true;
    }
  }
  // What tinyxml2 (4.x's reader) accepted is read as it read it. If the
  // text is still not well-formed, that attempt's error is the one to
  // report (same lines: the rewrite adds no newline): the first one may be
  // about what is accepted now. The rewritten text is UTF-8 whatever its
  // declaration says. The rewrite works on 8-bit text and decodes stray
  // bytes as Latin-1, and it knows no DTD: on a UTF-16 text, one declaring
  // another encoding, or one declaring entities it would change what was
  // written (an entity's nodes were dropped), so Expat's error stands.
  if (isWideEncoding(text) || declaresEntities(text) ||
      (!isRewritableEncoding(declared) && !ascii)) {
    return false;
  }
  std::string lenient;
  return makeWellFormed(text, lenient, isLatin1Name(declared)) &&
         parseWithExpat(lenient, "UTF-8");
}

bool XmlDocument::parseWithExpat(std::string_view text, const char* encoding) {
  clear();
  error_.clear();
  error_line_ = 0;
  XML_Parser parser = XML_ParserCreate(encoding);
  if (parser == nullptr) {
    error_ = "cannot create the XML parser";
    return false;
  }
  Builder builder{*this, parser, {}, {}, LineCounter(text), isWideEncoding(text)};
  XML_SetUserData(parser, &builder);
  XML_SetElementHandler(parser, &Builder::onStart, &Builder::onEnd);
  // Expat takes an int length: feed very large texts in pieces.
  constexpr size_t kChunk = 1u << 30;
  bool ok = true;
  size_t offset = 0;
  do {
    const size_t length = std::min(kChunk, text.size() - offset);
    const bool last = offset + length == text.size();
    if (XML_Parse(parser, text.data() + offset, static_cast<int>(length), last ? 1 : 0) ==
        XML_STATUS_ERROR) {
      ok = false;
      error_ = XML_ErrorString(XML_GetErrorCode(parser));
      error_line_ = static_cast<int>(XML_GetCurrentLineNumber(parser));
      break;
    }
    offset += length;
  } while (offset < text.size());
  XML_ParserFree(parser);
  if (!ok) {
    clear();
  }
  return ok;
}

}  // namespace BT::detail

namespace BT::detail {

// Testing hook (declared by tests/support/xml_internals.h): the document as
// text, one element per line in document order, so that the fast scanner
// and Expat can be compared on the same input.
std::string describeXmlDocument(std::string_view text, bool fast_scan, bool* fast_scanned) {
  XmlDocument doc;
  const bool ok = doc.parse(text, fast_scan);
  if (fast_scanned != nullptr) {
    *fast_scanned = doc.fastScanned();
  }
  if (!ok) {
    return "error at line " + std::to_string(doc.errorLine()) + ": " + doc.error();
  }
  std::string out;
  const auto visible = [&out](std::string_view value) {
    for (const char c : value) {
      if (static_cast<unsigned char>(c) < 0x20) {
        out += "\\x" + std::to_string(static_cast<int>(c));
      } else {
        out += c;
      }
    }
  };
  std::vector<std::pair<const XmlElement*, int>> pending{{doc.root(), 0}};
  while (!pending.empty()) {
    const auto [element, depth] = pending.back();
    pending.pop_back();
    out.append(static_cast<size_t>(depth) * 2, ' ');
    out += std::string(element->name()) + " @" + std::to_string(element->line());
    for (const XmlAttribute& attr : element->attributes()) {
      out += " " + std::string(attr.name) + "=[";
      visible(attr.value);
      out += "]";
    }
    out += "\n";
    std::vector<const XmlElement*> children;
    for (auto child = element->firstChild(); child != nullptr; child = child->nextSibling()) {
      children.push_back(child);
    }
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      pending.emplace_back(*it, depth + 1);
    }
  }
  return out;
}

}  // namespace BT::detail
