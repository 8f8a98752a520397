// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>

#include "script/token.h"

namespace BT::script {

namespace {

// The power of ten of a real literal's value (digits, '.', digits, an
// optional exponent): negative when it is below 1. Only its sign matters:
// it tells a literal too small for a double from one too large.
int64_t decimalMagnitude(std::string_view literal) {
  const size_t e = literal.find_first_of("eE");
  const std::string_view mantissa = literal.substr(0, e);
  int64_t exponent = 0;
  if (e != std::string_view::npos) {
    size_t i = e + 1;
    const bool negative = i < literal.size() && literal[i] == '-';
    if (i < literal.size() && (literal[i] == '-' || literal[i] == '+')) {
      i++;
    }
    for (; i < literal.size() && exponent < 100000000; i++) {
      exponent = exponent * 10 + (literal[i] - '0');  // saturates far beyond any double
    }
    exponent = negative ? -exponent : exponent;
  }
  const size_t point = std::min(mantissa.find('.'), mantissa.size());
  for (size_t i = 0; i < mantissa.size(); i++) {
    if (mantissa[i] >= '1' && mantissa[i] <= '9') {
      const int64_t position = i < point ? int64_t(point - i - 1) : -int64_t(i - point);
      return position + exponent;
    }
  }
  return -1;  // all zeros (not out of range anyway)
}


bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isHexDigit(char c) {
  return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isIdentChar(char c) { return isLetter(c) || isDigit(c) || c == '_'; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    while (true) {
      while (pos_ < text_.size() && isSpace(text_[pos_])) {
        pos_++;
      }
      if (pos_ >= text_.size()) {
        tokens.push_back({TokenKind::END, text_.substr(text_.size()), text_.size()});
        return tokens;
      }
      tokens.push_back(next());
    }
  }

 private:
  Token make(TokenKind kind, size_t start) const {
    return {kind, text_.substr(start, pos_ - start), start};
  }

  // Swallows the rest of a malformed lump so the error shows all of it.
  Token invalidLump(size_t start, const char* problem = nullptr) {
    while (pos_ < text_.size() && (isIdentChar(text_[pos_]) || text_[pos_] == '.' ||
                                   text_[pos_] == '@')) {
      pos_++;
    }
    Token token = make(TokenKind::INVALID, start);
    token.problem = problem;
    return token;
  }

  Token number(size_t start) {
    if (text_[pos_] == '0' && pos_ + 1 < text_.size() &&
        (text_[pos_ + 1] == 'x' || text_[pos_ + 1] == 'X')) {
      pos_ += 2;
      const size_t digits_start = pos_;
      while (pos_ < text_.size() && isHexDigit(text_[pos_])) {
        pos_++;
      }
      if (pos_ == digits_start ||
          (pos_ < text_.size() && (isIdentChar(text_[pos_]) || text_[pos_] == '.'))) {
        return invalidLump(start);
      }
      Token token = make(TokenKind::INTEGER, start);
      const auto res = std::from_chars(text_.data() + digits_start, text_.data() + pos_,
                                       token.integer, 16);
      if (res.ec != std::errc()) {
        token.kind = TokenKind::INVALID;
        token.problem = "integer literal out of range";
      }
      return token;
    }
    while (pos_ < text_.size() && isDigit(text_[pos_])) {
      pos_++;
    }
    bool real = false;
    if (pos_ < text_.size() && text_[pos_] == '.') {
      if (pos_ + 1 < text_.size() && text_[pos_ + 1] == '.') {
        // "65..66" is 65, "..", 66
      } else if (pos_ + 1 < text_.size() && isDigit(text_[pos_ + 1])) {
        real = true;
        pos_++;
        while (pos_ < text_.size() && isDigit(text_[pos_])) {
          pos_++;
        }
      } else {
        pos_++;
        return invalidLump(start);
      }
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      real = true;
      pos_++;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) {
        pos_++;
      }
      if (pos_ >= text_.size() || !isDigit(text_[pos_])) {
        return invalidLump(start);
      }
      while (pos_ < text_.size() && isDigit(text_[pos_])) {
        pos_++;
      }
    }
    if (pos_ < text_.size() && (isLetter(text_[pos_]) || text_[pos_] == '_' ||
                                text_[pos_] == '@')) {
      return invalidLump(start);
    }
    Token token = make(real ? TokenKind::REAL : TokenKind::INTEGER, start);
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    if (real) {
      if (std::from_chars(first, last, token.real).ec != std::errc()) {
        // Out of a double's range. Too small (1e-400) is as near zero as a
        // double gets; too large (1e400) is an error, as for integers (it
        // silently became 0, so `1e400 > 1` was false).
        if (decimalMagnitude(std::string_view(first, static_cast<size_t>(last - first))) < 0) {
          token.real = 0.0;
        } else {
          token.kind = TokenKind::INVALID;
          token.problem = "real literal out of range";
        }
      }
    } else if (std::from_chars(first, last, token.integer).ec != std::errc()) {
      // 4.x silently turned an overflowing literal into 0.
      token.kind = TokenKind::INVALID;
      token.problem = "integer literal out of range";
    }
    return token;
  }

  Token next() {
    const size_t start = pos_;
    const char c = text_[pos_];
    if (c == '\'') {
      const size_t close = text_.find('\'', pos_ + 1);
      if (close == std::string_view::npos) {
        pos_ = text_.size();
        return make(TokenKind::INVALID, start);
      }
      pos_ = close + 1;
      Token token = make(TokenKind::STRING, start);
      token.text = text_.substr(start + 1, close - start - 1);
      return token;
    }
    if (isDigit(c)) {
      return number(start);
    }
    if (isLetter(c) || c == '_' || c == '@') {
      pos_++;
      while (pos_ < text_.size() && isIdentChar(text_[pos_])) {
        pos_++;
      }
      Token token = make(TokenKind::IDENTIFIER, start);
      if (token.text == "true") {
        token.kind = TokenKind::TRUE_KW;
      } else if (token.text == "false") {
        token.kind = TokenKind::FALSE_KW;
      }
      return token;
    }
    static constexpr std::string_view kTwoChar[] = {"..", "&&", "||", "==", "!=", "<=",
                                                    ">=", ":=", "+=", "-=", "*=", "/="};
    if (pos_ + 1 < text_.size()) {
      const std::string_view pair = text_.substr(pos_, 2);
      for (const auto& op : kTwoChar) {
        if (pair == op) {
          pos_ += 2;
          return make(TokenKind::OPERATOR, start);
        }
      }
    }
    static constexpr std::string_view kOneChar = "+-*/&|^~!<>=?:();";
    pos_++;
    return make(kOneChar.find(c) != std::string_view::npos ? TokenKind::OPERATOR
                                                           : TokenKind::INVALID,
                start);
  }

  std::string_view text_;
  size_t pos_ = 0;
};

}  // namespace

std::vector<Token> tokenize(std::string_view script) { return Lexer(script).run(); }

}  // namespace BT::script
