// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A compact, read-only XML document: elements with their attributes and line
// numbers, nothing else (text, comments and processing instructions are not
// needed to build trees). Parsed by a strict scanner for the common subset
// (xml_fast_scan.cpp), or with Expat for everything else. tinyxml2 9.0, the version of
// Debian 12, refuses documents nested 99 levels or more, below both the 256
// levels the format allows and the trees BehaviorTree.CPP users load.
#pragma once

#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "util/chunk_arena.h"

namespace BT::detail {

class XmlDocument;

struct XmlAttribute {
  std::string_view name;
  const char* value;  // NUL-terminated, owned by the document
};

/// The attributes of one element, in document order (owned by the document).
class XmlAttributes {
 public:
  const XmlAttribute* begin() const { return first_; }
  const XmlAttribute* end() const { return first_ + count_; }
  size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }

 private:
  friend class XmlDocument;
  const XmlAttribute* first_ = nullptr;
  size_t count_ = 0;
};

class XmlElement {
 public:
  std::string_view name() const { return name_; }
  int line() const { return line_; }

  /// The attribute's value, or nullptr.
  const char* attribute(std::string_view name) const;
  const XmlAttributes& attributes() const { return attributes_; }

  /// First child element (with that name, if given), or nullptr.
  const XmlElement* firstChild() const { return first_child_; }
  const XmlElement* firstChild(std::string_view name) const;
  /// Next sibling element (with that name, if given), or nullptr.
  const XmlElement* nextSibling() const { return next_sibling_; }
  const XmlElement* nextSibling(std::string_view name) const;
  size_t childCount() const;

 private:
  friend class XmlDocument;
  std::string_view name_;
  int line_ = 0;
  XmlAttributes attributes_;
  XmlElement* first_child_ = nullptr;
  XmlElement* last_child_ = nullptr;
  XmlElement* next_sibling_ = nullptr;
};

/// Line numbers of positions met in increasing order (the elements of a
/// document): each count starts where the previous one stopped. LF, CR LF
/// and a lone CR end a line, as in XML.
class LineCounter {
 public:
  explicit LineCounter(std::string_view text);
  /// The line of `offset`, which is never between a CR and its LF (it is the
  /// '<' of a tag) and never before the previous one.
  int lineAt(size_t offset) {
    const char* from = text_.data() + counted_to_;
    const char* to = text_.data() + (offset < text_.size() ? offset : text_.size());
    if (!has_cr_) {
      while (from < to) {  // memchr: most of a document is not line ends
        const void* found = std::memchr(from, '\n', static_cast<size_t>(to - from));
        if (found == nullptr) {
          break;
        }
        line_++;
        from = static_cast<const char*>(found) + 1;
      }
    } else {
      for (; from < to; ++from) {
        if (*from == '\n' || (*from == '\r' && (from + 1 == to || from[1] != '\n'))) {
          line_++;
        }
      }
    }
    counted_to_ = static_cast<size_t>(to - text_.data());
    return line_;
  }
  /// Whether the text contains a CR (then the count walks byte by byte).
  bool hasCarriageReturn() const { return has_cr_; }

 private:
  std::string_view text_;
  bool has_cr_ = false;
  size_t counted_to_ = 0;
  int line_ = 1;
};

class XmlDocument {
 public:
  XmlDocument();
  ~XmlDocument();
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  /// Parses `text`. On failure returns false and sets error() and errorLine().
  /// Never throws (except std::bad_alloc).
  /// `fast_scan` false: Expat only (for the tests that compare the two).
  /// A raw '<' or bare '&' in an attribute value, or attributes not
  /// separated by a space, are read as tinyxml2 (4.x) read them.
  bool parse(std::string_view text, bool fast_scan = true);
  /// Whether the last parse() was done by the fast scanner (not Expat).
  bool fastScanned() const { return fast_scanned_; }

  /// The document element, or nullptr.
  const XmlElement* root() const { return root_; }
  const std::string& error() const { return error_; }
  int errorLine() const { return error_line_; }

 private:
  // One Expat pass over `text` (the document is cleared first).
  /// `encoding` overrides the document's declaration; null lets it decide.
  bool parseWithExpat(std::string_view text, const char* encoding);
  struct Builder;
  struct FastScanner;
  const char* store(const char* text, size_t length) { return storeCopy(text, length); }
  char* storeCopy(const char* text, size_t length);
  /// A new element, last child of `parent` (the root when null).
  XmlElement& appendElement(XmlElement* parent);
  /// Gives `element` a copy of `attributes`.
  void setAttributes(XmlElement& element, const std::vector<XmlAttribute>& attributes);
  void clear();
  // The common subset of XML with a cheap scanner (xml_fast_scan.cpp):
  // false, leaving the document empty, when Expat must parse the text.
  bool scanCommonSubset(std::string_view text);

  // Everything in chunks with stable addresses: one allocation per 16 KiB
  // of names and values, per 256 attributes, per 128 elements.
  ChunkArena<char, 16 * 1024> strings_;
  ChunkArena<XmlAttribute, 256> attribute_store_;
  ChunkArena<XmlElement, 128> elements_;
  XmlElement* root_ = nullptr;
  std::string error_;
  int error_line_ = 0;
  bool fast_scanned_ = false;
};



}  // namespace BT::detail
