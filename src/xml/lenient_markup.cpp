// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/lenient_markup.h"

#include "util/utf8.h"

namespace BT::detail {

namespace {

bool isHexDigit(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Copies text[at] (a byte >= 0x80) and what follows it of its UTF-8
// sequence; a byte that starts none is taken for the Latin-1 character of
// its value, as a tinyxml2 user's Latin-1 file meant it, and so is every
// byte of a document that declares ISO-8859-1 (`latin1`: "\xc3\xa9" there is
// two characters, as Expat reads it). Returns where the copy stopped.
size_t copyNonAscii(std::string_view text, size_t at, std::string& out, bool& changed,
                    bool latin1) {
  const size_t length = latin1 ? 0 : utf8SequenceLength(text, at);
  if (length != 0) {
    out.append(text.substr(at, length));
    return at + length;
  }
  const auto value = static_cast<unsigned char>(text[at]);
  out.push_back(static_cast<char>(0xC0 | (value >> 6)));
  out.push_back(static_cast<char>(0x80 | (value & 0x3F)));
  changed = true;
  return at + 1;
}

// A comment's text as tinyxml2 read it: up to the first "-->", dashes
// included ("<!-- ---- -->", "<!-- x --->"). XML allows no "--" inside one
// and no '-' before its end: the dashes become spaces (the text is dropped
// anyway), the newlines stay.
size_t copyComment(std::string_view text, size_t at, std::string& out, bool& changed,
                   bool latin1) {
  constexpr std::string_view kOpen = "<!--";
  const size_t body = at + kOpen.size();
  const size_t close = text.find("-->", body);
  const size_t end = close == std::string_view::npos ? text.size() : close;
  const std::string_view content = text.substr(body, end - body);
  out.append(kOpen);
  const bool dashes = content.find("--") != std::string_view::npos ||
                      (!content.empty() && content.back() == '-');
  changed = changed || dashes;
  for (size_t k = 0; k < content.size();) {
    const char c = content[k];
    if (static_cast<unsigned char>(c) >= 0x80) {
      k = copyNonAscii(content, k, out, changed, latin1);
    } else {
      out.push_back(dashes && c == '-' ? ' ' : c);
      k++;
    }
  }
  if (close == std::string_view::npos) {
    return text.size();  // unclosed: Expat says so
  }
  out.append("-->");
  return close + 3;
}

// tinyxml2 skipped blanks before the XML declaration; XML wants it first.
// The blanks move after it, so every line keeps its number. Returns where
// the copy stopped (`at` when there is nothing to move).
size_t copyDeclarationFirst(std::string_view text, size_t at, std::string& out, bool& changed) {
  size_t start = at;
  while (start < text.size() && isBlank(text[start])) {
    start++;
  }
  const bool declaration = start > at && text.substr(start, 5) == "<?xml" &&
                           start + 5 < text.size() &&
                           (isBlank(text[start + 5]) || text[start + 5] == '?');
  const size_t close = declaration ? text.find("?>", start) : std::string_view::npos;
  if (close == std::string_view::npos) {
    return at;
  }
  out.append(text.substr(start, close + 2 - start));
  out.append(text.substr(at, start - at));
  changed = true;
  return close + 2;
}

// Whether text[at] == '&' starts a reference XML defines: &amp; &lt; &gt;
// &quot; &apos; &#NN; &#xHH; (tinyxml2 kept any other '&' as it was).
bool startsReference(std::string_view text, size_t at) {
  const std::string_view rest = text.substr(at + 1);
  for (std::string_view name : {"amp;", "lt;", "gt;", "quot;", "apos;"}) {
    if (rest.substr(0, name.size()) == name) {
      return true;
    }
  }
  if (rest.empty() || rest[0] != '#') {
    return false;
  }
  const bool hex = rest.size() > 1 && rest[1] == 'x';
  size_t i = hex ? 2 : 1;
  const size_t first_digit = i;
  while (i < rest.size() && (hex ? isHexDigit(rest[i]) : isDigit(rest[i]))) {
    i++;
  }
  return i > first_digit && i < rest.size() && rest[i] == ';';
}

// Where the construct starting at text[at] ('<') ends, for those whose
// content is not markup: comments, CDATA, processing instructions and
// declarations. npos when it is a tag.
size_t endOfNonTag(std::string_view text, size_t at) {
  const std::string_view rest = text.substr(at);
  const auto past = [&](std::string_view terminator) {
    const size_t end = text.find(terminator, at);
    return end == std::string_view::npos ? text.size() : end + terminator.size();
  };
  if (rest.substr(0, 9) == "<![CDATA[") {
    return past("]]>");
  }
  if (rest.substr(0, 2) == "<?") {
    return past("?>");
  }
  if (rest.substr(0, 2) == "<!") {
    return past(">");  // a DOCTYPE: its internal subset holds no attribute we need
  }
  return std::string_view::npos;
}

// Copies text[from, to) with copyNonAscii's reading of the bytes that are
// not UTF-8 (a Latin-1 "K\xfcche" in a CDATA section or a processing
// instruction, which tinyxml2 kept as they were).
void copyTranscoding(std::string_view text, size_t from, size_t to, std::string& out,
                     bool& changed, bool latin1) {
  for (size_t k = from; k < to;) {
    if (static_cast<unsigned char>(text[k]) >= 0x80) {
      k = copyNonAscii(text, k, out, changed, latin1);
    } else {
      out.push_back(text[k++]);
    }
  }
}

}  // namespace

bool makeWellFormed(std::string_view text, std::string& out, bool latin1) {
  out.clear();
  out.reserve(text.size() + 64);
  bool changed = false;
  size_t i = 0;
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    out.append(kByteOrderMark);
    i = kByteOrderMark.size();
  }
  i = copyDeclarationFirst(text, i, out, changed);
  while (i < text.size()) {
    const char c = text[i];
    if (static_cast<unsigned char>(c) >= 0x80) {
      i = copyNonAscii(text, i, out, changed, latin1);
      continue;
    }
    if (c == '&' && !startsReference(text, i)) {
      out.append("&amp;");  // a bare '&' in text
      changed = true;
      i++;
      continue;
    }
    if (c == ']' && text.substr(i, 3) == "]]>") {
      out.append("]]&gt;");  // only a CDATA section's end in XML; text to tinyxml2
      changed = true;
      i += 3;
      continue;
    }
    if (c != '<') {
      out.push_back(c);
      i++;
      continue;
    }
    if (text.substr(i, 4) == "<!--") {
      i = copyComment(text, i, out, changed, latin1);
      continue;
    }
    const size_t skip_to = endOfNonTag(text, i);
    if (skip_to != std::string_view::npos) {
      copyTranscoding(text, i, skip_to, out, changed, latin1);
      i = skip_to;
      continue;
    }
    // A tag: copy up to its '>', rewriting the quoted values.
    out.push_back(c);
    i++;
    while (i < text.size() && text[i] != '>') {
      const char quote = text[i];
      if (static_cast<unsigned char>(quote) >= 0x80) {
        i = copyNonAscii(text, i, out, changed, latin1);
        continue;
      }
      if (quote != '"' && quote != '\'') {
        out.push_back(quote);
        i++;
        continue;
      }
      out.push_back(quote);
      i++;
      while (i < text.size() && text[i] != quote) {
        if (static_cast<unsigned char>(text[i]) >= 0x80) {
          i = copyNonAscii(text, i, out, changed, latin1);
          continue;
        }
        if (text[i] == '<') {
          out.append("&lt;");
          changed = true;
        } else if (text[i] == '&' && !startsReference(text, i)) {
          out.append("&amp;");
          changed = true;
        } else {
          out.push_back(text[i]);
        }
        i++;
      }
      if (i < text.size()) {
        out.push_back(quote);
        i++;
        const char next = i < text.size() ? text[i] : ' ';
        const bool separated = isBlank(next) || next == '/' || next == '>' || next == '?';
        if (!separated) {
          out.push_back(' ');
          changed = true;
        }
      }
    }
  }
  return changed;
}

}  // namespace BT::detail
