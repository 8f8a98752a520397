// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml_scan.h"

#include <cctype>
#include <cstdint>
#include <unordered_set>

#include "behaviortree_cpp/exceptions.h"

namespace BT::cli {

namespace {

constexpr size_t kLinearAttributeSearch = 16;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool isNameChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') ||
         c == '_' || c == '-' || c == '.' || c == ':' || u >= 0x80;
}

void appendUtf8(std::string& out, uint32_t code) {
  if (code < 0x80) {
    out.push_back(static_cast<char>(code));
  } else if (code < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (code >> 6)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  } else if (code < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (code >> 12)));
    out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (code >> 18)));
    out.push_back(static_cast<char>(0x80 | ((code >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  }
}

// Invariant: pos_ <= text_.size(); line_ counts the '\n' before pos_, plus one.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::vector<ScannedElement> run() {
    checkCharacters();
    while (pos_ < text_.size()) {
      if (text_[pos_] != '<') {
        if (open_.empty() && !isSpace(text_[pos_])) {
          fail("text outside the document element");
        }
        advance(1);
      } else if (startsWith("<?")) {
        skipPast("?>", "processing instruction");
      } else if (startsWith("<!--")) {
        skipPast("-->", "comment");
      } else if (startsWith("<![CDATA[")) {
        if (open_.empty()) {
          fail("CDATA outside the document element");
        }
        skipPast("]]>", "CDATA section");
      } else if (startsWith("<!DOCTYPE")) {
        skipDoctype();
      } else if (startsWith("<!")) {
        skipPast(">", "declaration");
      } else if (startsWith("</")) {
        readEndTag();
      } else {
        readStartTag();
      }
    }
    if (!open_.empty()) {
      fail("element <" + elements_[static_cast<size_t>(open_.back())].name +
           "> is not closed");
    }
    if (elements_.empty()) {
      fail("no document element");
    }
    return std::move(elements_);
  }

 private:
  // Well-formed XML is (here) UTF-8 with no NUL: the writer's output always
  // is, and a NUL or a broken sequence would reach the terminal as is.
  void checkCharacters() const {
    size_t line = 1;
    for (size_t i = 0; i < text_.size();) {
      const auto byte = [this](size_t at) {
        return at < text_.size() ? static_cast<unsigned char>(text_[at]) : 0u;
      };
      const unsigned c = byte(i);
      if (c == '\n') {
        line++;
      }
      if (c == 0) {
        throw RuntimeError("line ", std::to_string(line), ": NUL byte");
      }
      // XML 1.0 §2.2 Char, as for a character reference (readEntity): a
      // control character would reach the terminal as it is.
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
        throw RuntimeError("line ", std::to_string(line), ": control character ",
                           std::to_string(c), " (not an XML character)");
      }
      if (c < 0x80) {
        i++;
        continue;
      }
      if (c == 0xEF && byte(i + 1) == 0xBF && (byte(i + 2) == 0xBE || byte(i + 2) == 0xBF)) {
        throw RuntimeError("line ", std::to_string(line), ": U+FFFE or U+FFFF (not an XML ",
                           "character)");
      }
      // The second byte's range depends on the first (no overlong forms,
      // no surrogates, nothing above U+10FFFF); the others are 80..BF.
      size_t length = 0;
      unsigned low = 0x80;
      unsigned high = 0xBF;
      if (c >= 0xC2 && c <= 0xDF) {
        length = 2;
      } else if (c >= 0xE0 && c <= 0xEF) {
        length = 3;
        low = c == 0xE0 ? 0xA0 : 0x80;
        high = c == 0xED ? 0x9F : 0xBF;
      } else if (c >= 0xF0 && c <= 0xF4) {
        length = 4;
        low = c == 0xF0 ? 0x90 : 0x80;
        high = c == 0xF4 ? 0x8F : 0xBF;
      }
      bool valid = length != 0 && byte(i + 1) >= low && byte(i + 1) <= high;
      for (size_t k = 2; valid && k < length; k++) {
        valid = byte(i + k) >= 0x80 && byte(i + k) <= 0xBF;
      }
      if (!valid) {
        throw RuntimeError("line ", std::to_string(line), ": invalid UTF-8");
      }
      i += length;
    }
  }

  // <!DOCTYPE name [internal subset]>: the subset may hold '>' of its own.
  void skipDoctype() {
    // The '[' of an internal subset comes before the first '>': looking for
    // it further would scan the rest of the text for every DOCTYPE (quadratic
    // on a text of many).
    const size_t close = text_.find('>', pos_);
    const size_t bracket =
        text_.substr(0, close == std::string_view::npos ? text_.size() : close).find('[', pos_);
    if (bracket != std::string_view::npos) {
      advance(bracket + 1 - pos_);
      skipPast("]", "DOCTYPE internal subset");
      skipSpaces();
      expect('>');
      return;
    }
    skipPast(">", "declaration");
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw RuntimeError("line ", std::to_string(line_), ": ", problem);
  }

  bool startsWith(std::string_view prefix) const {
    return text_.compare(pos_, prefix.size(), prefix) == 0;
  }

  void advance(size_t count) {
    for (size_t i = 0; i < count && pos_ < text_.size(); i++) {
      if (text_[pos_++] == '\n') {
        line_++;
      }
    }
  }

  void skipPast(std::string_view terminator, const char* what) {
    const size_t end = text_.find(terminator, pos_);
    if (end == std::string_view::npos) {
      fail(std::string("unterminated ") + what);
    }
    advance(end + terminator.size() - pos_);
  }

  void skipSpaces() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) {
      advance(1);
    }
  }

  void expect(char c) {
    if (pos_ >= text_.size() || text_[pos_] != c) {
      fail(std::string("expected '") + c + "'");
    }
    advance(1);
  }

  std::string readName() {
    const size_t start = pos_;
    while (pos_ < text_.size() && isNameChar(text_[pos_])) {
      pos_++;  // names hold no '\n'
    }
    if (pos_ == start) {
      fail("expected a name");
    }
    return std::string(text_.substr(start, pos_ - start));
  }

  // REQUIRES: text_[pos_] == '&'.
  void readEntity(std::string& out) {
    // The reference's own characters, then its ';' (leading zeros make a
    // character reference as long as it likes: &#x0000000041; is 'A').
    size_t end = pos_ + 1;
    while (end < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[end])) != 0 ||
                                  text_[end] == '#')) {
      end++;
    }
    if (end >= text_.size() || text_[end] != ';') {
      fail("unterminated entity");
    }
    const std::string_view entity = text_.substr(pos_ + 1, end - pos_ - 1);
    if (entity == "lt") {
      out.push_back('<');
    } else if (entity == "gt") {
      out.push_back('>');
    } else if (entity == "amp") {
      out.push_back('&');
    } else if (entity == "quot") {
      out.push_back('"');
    } else if (entity == "apos") {
      out.push_back('\'');
    } else if (entity.size() >= 2 && entity[0] == '#') {
      const bool hex = entity[1] == 'x';
      const std::string_view digits = entity.substr(hex ? 2 : 1);
      uint32_t code = 0;
      for (char c : digits) {
        uint32_t digit = 16;
        if (c >= '0' && c <= '9') {
          digit = static_cast<uint32_t>(c - '0');
        } else if (hex && c >= 'a' && c <= 'f') {
          digit = static_cast<uint32_t>(c - 'a' + 10);
        } else if (hex && c >= 'A' && c <= 'F') {
          digit = static_cast<uint32_t>(c - 'A' + 10);
        }
        if (digit >= (hex ? 16u : 10u)) {
          fail("bad character reference &" + std::string(entity) + ";");
        }
        if (code <= 0x10FFFF) {  // beyond it the code stays invalid: no overflow
          code = code * (hex ? 16 : 10) + digit;
        }
      }
      // XML 1.0 §2.2 Char: what the library's reader accepts too. Anything
      // else (a control character, a surrogate, U+FFFE) would reach the
      // terminal as it is, or as bytes that are not UTF-8.
      const bool is_char = code == 0x9 || code == 0xA || code == 0xD ||
                           (code >= 0x20 && code <= 0xD7FF) ||
                           (code >= 0xE000 && code <= 0xFFFD) ||
                           (code >= 0x10000 && code <= 0x10FFFF);
      if (digits.empty() || !is_char) {
        fail("bad character reference &" + std::string(entity) + ";");
      }
      appendUtf8(out, code);
    } else {
      fail("unknown entity &" + std::string(entity) + ";");
    }
    advance(end + 1 - pos_);
  }

  std::string readValue() {
    if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\'')) {
      fail("expected a quoted attribute value");
    }
    const char quote = text_[pos_];
    advance(1);
    std::string value;
    while (pos_ < text_.size() && text_[pos_] != quote) {
      if (text_[pos_] == '<') {
        fail("'<' in an attribute value");
      } else if (text_[pos_] == '&') {
        readEntity(value);
      } else if (text_[pos_] == '\r' && pos_ + 1 < text_.size() &&
                 text_[pos_ + 1] == '\n') {
        advance(1);  // one line end (XML 1.0 §2.11), made a space below
      } else {
        // Attribute-value normalisation (XML 1.0 §3.3.3), as the library's
        // reader does: a raw line end or tab is a space; one written as a
        // character reference (&#10;) stays what it is.
        const char c = text_[pos_];
        value.push_back(c == '\n' || c == '\r' || c == '\t' ? ' ' : c);
        advance(1);
      }
    }
    if (pos_ >= text_.size()) {
      fail("unterminated attribute value");
    }
    advance(1);
    return value;
  }

  void readStartTag() {
    if (open_.empty() && !elements_.empty()) {
      fail("more than one document element");
    }
    advance(1);
    ScannedElement element;
    element.line = line_;
    element.name = readName();
    element.parent = open_.empty() ? -1 : open_.back();
    // The names seen, once there are more than a few: the linear search
    // made an element with many attributes cost their count squared.
    std::unordered_set<std::string> seen;
    while (true) {
      const size_t before = pos_;
      skipSpaces();
      if (pos_ >= text_.size()) {
        fail("unterminated tag <" + element.name + ">");
      }
      if (startsWith("/>") || text_[pos_] == '>') {
        const bool closes = text_[pos_] == '/';
        advance(closes ? 2 : 1);
        elements_.push_back(std::move(element));
        if (!closes) {
          open_.push_back(static_cast<int>(elements_.size() - 1));
        }
        return;
      }
      if (pos_ == before) {
        fail("expected a space before an attribute of <" + element.name + ">");
      }
      std::string name = readName();
      skipSpaces();
      expect('=');
      skipSpaces();
      std::string value = readValue();
      bool repeated = false;
      if (element.attributes.size() < kLinearAttributeSearch) {
        repeated = element.attribute(name) != nullptr;
      } else {
        if (seen.empty()) {
          for (const auto& attribute : element.attributes) {
            seen.insert(attribute.first);
          }
        }
        repeated = !seen.insert(name).second;
      }
      if (repeated) {
        fail("attribute '" + name + "' repeated in <" + element.name + ">");
      }
      element.attributes.emplace_back(std::move(name), std::move(value));
    }
  }

  void readEndTag() {
    advance(2);
    const std::string name = readName();
    skipSpaces();
    expect('>');
    if (open_.empty() || elements_[static_cast<size_t>(open_.back())].name != name) {
      fail("unexpected </" + name + ">");
    }
    open_.pop_back();
  }

  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
  std::vector<ScannedElement> elements_;
  std::vector<int> open_;  // indices of the elements not closed yet
};

}  // namespace

const std::string* ScannedElement::attribute(std::string_view attribute_name) const {
  for (const auto& [key, value] : attributes) {
    if (key == attribute_name) {
      return &value;
    }
  }
  return nullptr;
}

std::vector<ScannedElement> scanXmlElements(std::string_view text) {
  return Scanner(text).run();
}

}  // namespace BT::cli
