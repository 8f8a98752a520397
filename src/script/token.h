// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace BT::script {

enum class TokenKind : uint8_t {
  INTEGER,     // decimal or hexadecimal
  REAL,
  STRING,      // text between single quotes (quotes excluded from `text`)
  IDENTIFIER,  // also "@x" and "@"
  TRUE_KW,
  FALSE_KW,
  OPERATOR,    // one- or two-character operator or punctuation
  INVALID,
  END,
};

struct Token {
  TokenKind kind;
  std::string_view text;  // view into the script
  size_t position;        // byte offset in the script
  int64_t integer = 0;    // INTEGER
  double real = 0;        // REAL
  const char* problem = nullptr;  // INVALID: why, when more than "invalid"
};

/// Splits a script into tokens (spec 10 §3). Never throws; invalid input
/// becomes INVALID tokens, reported by the parser when it meets them. The
/// last token is END.
std::vector<Token> tokenize(std::string_view script);

}  // namespace BT::script
