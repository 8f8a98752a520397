// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/document_encoding.h"

#include <algorithm>
#include <cctype>

namespace BT::detail {

namespace {
std::string lowered(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}
}  // namespace

std::string declaredEncoding(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    text.remove_prefix(3);
  }
  const size_t start = text.find("<?xml");
  // Only blanks may come before the declaration (4.x files have some).
  if (start == std::string_view::npos ||
      text.substr(0, start).find_first_not_of(" \t\r\n") != std::string_view::npos) {
    return {};
  }
  const size_t end = text.find("?>", start);
  const std::string_view declaration =
      text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
  const size_t key = declaration.find("encoding");
  if (key == std::string_view::npos) {
    return {};
  }
  const size_t quote = declaration.find_first_of("\"'", key);
  if (quote == std::string_view::npos) {
    return {};
  }
  const size_t close = declaration.find(declaration[quote], quote + 1);
  if (close == std::string_view::npos) {
    return {};
  }
  return std::string(declaration.substr(quote + 1, close - quote - 1));
}

bool isAsciiOnly(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

bool isWideEncoding(std::string_view text) {
  if (text.substr(0, 2) == "\xFE\xFF" || text.substr(0, 2) == "\xFF\xFE") {
    return true;
  }
  return text.substr(0, 4).find('\0') != std::string_view::npos;
}

bool declaresEntities(std::string_view text) {
  return text.find("<!ENTITY") != std::string_view::npos;
}

bool isUtf8Misspelling(std::string_view name) { return lowered(name) == "utf8"; }

bool isRewritableEncoding(std::string_view name) {
  const std::string low = lowered(name);
  return low.empty() || low == "utf-8" || low == "utf8" || low == "iso-8859-1" ||
         low == "us-ascii";
}

bool isLatin1Name(std::string_view name) { return lowered(name) == "iso-8859-1"; }

}  // namespace BT::detail
