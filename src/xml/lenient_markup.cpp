// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/lenient_markup.h"

namespace BT::detail {

namespace {

bool isHexDigit(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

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
  if (rest.substr(0, 4) == "<!--") {
    return past("-->");
  }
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

}  // namespace

bool makeAttributesWellFormed(std::string_view text, std::string& out) {
  out.clear();
  out.reserve(text.size() + 64);
  bool changed = false;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c != '<') {
      out.push_back(c);
      i++;
      continue;
    }
    const size_t skip_to = endOfNonTag(text, i);
    if (skip_to != std::string_view::npos) {
      out.append(text.substr(i, skip_to - i));
      i = skip_to;
      continue;
    }
    // A tag: copy up to its '>', rewriting the quoted values.
    out.push_back(c);
    i++;
    while (i < text.size() && text[i] != '>') {
      const char quote = text[i];
      if (quote != '"' && quote != '\'') {
        out.push_back(quote);
        i++;
        continue;
      }
      out.push_back(quote);
      i++;
      while (i < text.size() && text[i] != quote) {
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
        const bool separated = next == ' ' || next == '\t' || next == '\n' || next == '\r' ||
                               next == '/' || next == '>' || next == '?';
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
