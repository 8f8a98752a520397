// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A Pratt parser with the binding powers of spec 10 §4.
#include <algorithm>
#include <optional>

#include "behaviortree_cpp/utils/strcat.hpp"
#include "script/syntax.h"
#include "script/token.h"

namespace BT::script {

const char* opText(Op op) {
  switch (op) {
    case Op::NEGATE:
    case Op::SUB:
      return "-";
    case Op::COMPLEMENT:
      return "~";
    case Op::NOT:
      return "!";
    case Op::ADD:
      return "+";
    case Op::MUL:
      return "*";
    case Op::DIV:
      return "/";
    case Op::CONCAT:
      return "..";
    case Op::BIT_AND:
      return "&";
    case Op::BIT_OR:
      return "|";
    case Op::BIT_XOR:
      return "^";
    case Op::AND:
      return "&&";
    case Op::OR:
      return "||";
    case Op::EQUAL:
      return "==";
    case Op::NOT_EQUAL:
      return "!=";
    case Op::LESS:
      return "<";
    case Op::GREATER:
      return ">";
    case Op::LESS_EQUAL:
      return "<=";
    case Op::GREATER_EQUAL:
      return ">=";
    case Op::ASSIGN_CREATE:
      return ":=";
    case Op::ASSIGN_EXISTING:
      return "=";
    case Op::ASSIGN_ADD:
      return "+=";
    case Op::ASSIGN_SUB:
      return "-=";
    case Op::ASSIGN_MUL:
      return "*=";
    case Op::ASSIGN_DIV:
      return "/=";
  }
  return "?";
}

namespace {

constexpr int kAssignPower = 2;
constexpr int kTernaryPower = 4;
constexpr int kComparisonPower = 10;
constexpr int kPrefixPower = 20;

struct Infix {
  Op op;
  int power;
};

std::optional<Infix> infixOf(const Token& token) {
  if (token.kind != TokenKind::OPERATOR) {
    return std::nullopt;
  }
  static const std::pair<std::string_view, Infix> kTable[] = {
      {"||", {Op::OR, 6}},         {"&&", {Op::AND, 8}},
      {"|", {Op::BIT_OR, 12}},     {"^", {Op::BIT_XOR, 12}},
      {"&", {Op::BIT_AND, 14}},    {"+", {Op::ADD, 16}},
      {"-", {Op::SUB, 16}},        {"..", {Op::CONCAT, 16}},
      {"*", {Op::MUL, 18}},        {"/", {Op::DIV, 18}},
      {"==", {Op::EQUAL, 10}},     {"!=", {Op::NOT_EQUAL, 10}},
      {"<", {Op::LESS, 10}},       {">", {Op::GREATER, 10}},
      {"<=", {Op::LESS_EQUAL, 10}}, {">=", {Op::GREATER_EQUAL, 10}},
      {":=", {Op::ASSIGN_CREATE, 2}}, {"=", {Op::ASSIGN_EXISTING, 2}},
      {"+=", {Op::ASSIGN_ADD, 2}}, {"-=", {Op::ASSIGN_SUB, 2}},
      {"*=", {Op::ASSIGN_MUL, 2}}, {"/=", {Op::ASSIGN_DIV, 2}},
  };
  for (const auto& [text, infix] : kTable) {
    if (token.text == text) {
      return infix;
    }
  }
  return std::nullopt;
}

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  bool parseAll(std::vector<ExprPtr>& statements, ParseError& error) {
    try {
      if (peek().kind == TokenKind::END) {
        throw ParseError{"Empty Script", 0};
      }
      while (peek().kind != TokenKind::END) {
        statements.push_back(expression(0));
        while (isOperator(peek(), ";")) {
          advance();
        }
      }
      return true;
    } catch (ParseError& err) {
      error = std::move(err);
      return false;
    }
  }

 private:
  const Token& peek() const { return tokens_[index_]; }
  const Token& advance() { return tokens_[index_ < tokens_.size() - 1 ? index_++ : index_]; }
  static bool isOperator(const Token& token, std::string_view text) {
    return token.kind == TokenKind::OPERATOR && token.text == text;
  }

  static ExprPtr node(Expr::Kind kind, size_t position) {
    auto expr = std::make_unique<Expr>();
    expr->kind = kind;
    expr->position = position;
    return expr;
  }

  ExprPtr prefix() {
    const Token& token = advance();
    switch (token.kind) {
      case TokenKind::INTEGER: {
        auto expr = node(Expr::Kind::LITERAL, token.position);
        expr->literal = Any(token.integer);
        return expr;
      }
      case TokenKind::REAL: {
        auto expr = node(Expr::Kind::LITERAL, token.position);
        expr->literal = Any(token.real);
        return expr;
      }
      case TokenKind::STRING: {
        auto expr = node(Expr::Kind::LITERAL, token.position);
        expr->literal = Any(std::string(token.text));
        return expr;
      }
      case TokenKind::TRUE_KW:
      case TokenKind::FALSE_KW: {
        // Booleans are the doubles 1 and 0 (there is no boolean kind).
        auto expr = node(Expr::Kind::LITERAL, token.position);
        expr->literal = Any(token.kind == TokenKind::TRUE_KW ? 1.0 : 0.0);
        return expr;
      }
      case TokenKind::IDENTIFIER: {
        auto expr = node(Expr::Kind::NAME, token.position);
        expr->name = std::string(token.text);
        return expr;
      }
      case TokenKind::INVALID: {
        std::string message =
            StrCat("Invalid token '", token.text, "' at position ", std::to_string(token.position));
        if (token.problem != nullptr) {
          StrAppend(message, " (", token.problem, ")");
        }
        throw ParseError{std::move(message), token.position};
      }
      case TokenKind::OPERATOR:
        if (token.text == "(") {
          ExprPtr inner = expression(0);
          const Token& close = advance();
          if (!isOperator(close, ")")) {
            throw ParseError{StrCat("Parse error at position ", std::to_string(close.position),
                                    ": expected ')' (got '", close.text, "')"),
                             close.position};
          }
          return inner;
        }
        if (token.text == "-" || token.text == "~" || token.text == "!") {
          auto expr = node(Expr::Kind::UNARY, token.position);
          expr->op = token.text == "-" ? Op::NEGATE
                                       : (token.text == "~" ? Op::COMPLEMENT : Op::NOT);
          expr->operands.push_back(expression(kPrefixPower));
          return finished(std::move(expr));
        }
        break;
      case TokenKind::END:
        break;
    }
    throw ParseError{StrCat("Expected operand at position ", std::to_string(token.position),
                            " (got '", token.text, "')"),
                     token.position};
  }

  ExprPtr expression(int min_power) {
    // Deeply nested input must fail cleanly, not exhaust the stack.
    if (++depth_ > kMaxDepth) {
      throw ParseError{StrCat("Expression too deeply nested at position ",
                              std::to_string(peek().position)),
                       peek().position};
    }
    struct DepthGuard {
      int& depth;
      ~DepthGuard() { depth--; }
    } guard{depth_};
    ExprPtr lhs = prefix();
    while (true) {
      const Token& token = peek();
      if (isOperator(token, "?")) {
        if (kTernaryPower < min_power) {
          break;
        }
        advance();
        auto expr = node(Expr::Kind::TERNARY, lhs->position);
        expr->operands.push_back(std::move(lhs));
        expr->operands.push_back(expression(0));
        const Token& colon = advance();
        if (!isOperator(colon, ":")) {
          throw ParseError{
              StrCat("Parse error at position ", std::to_string(colon.position),
                     ": expected ':' in ternary expression (got '", colon.text, "')"),
              colon.position};
        }
        expr->operands.push_back(expression(kTernaryPower));
        return finished(std::move(expr));  // one ternary ends this level
      }
      const std::optional<Infix> infix = infixOf(token);
      if (!infix || infix->power < min_power) {
        break;
      }
      advance();
      if (infix->power == kAssignPower) {
        auto expr = node(Expr::Kind::ASSIGNMENT, lhs->position);
        expr->op = infix->op;
        expr->operands.push_back(std::move(lhs));
        expr->operands.push_back(expression(0));
        return finished(std::move(expr));  // one assignment ends this level
      }
      if (infix->power == kComparisonPower) {
        auto expr = node(Expr::Kind::COMPARISON, lhs->position);
        expr->operands.push_back(std::move(lhs));
        expr->comparison_ops.push_back(infix->op);
        expr->operands.push_back(expression(kComparisonPower + 1));
        while (true) {
          const std::optional<Infix> more = infixOf(peek());
          if (!more || more->power != kComparisonPower) {
            break;
          }
          advance();
          expr->comparison_ops.push_back(more->op);
          expr->operands.push_back(expression(kComparisonPower + 1));
        }
        lhs = finished(std::move(expr));
        continue;
      }
      auto expr = node(Expr::Kind::BINARY, lhs->position);
      expr->op = infix->op;
      expr->operands.push_back(std::move(lhs));
      expr->operands.push_back(expression(infix->power + 1));
      lhs = finished(std::move(expr));
    }
    return lhs;
  }

  /// Sets the height of a composite node from its operands'. A left-
  /// associative chain (`1+1+1...`) is built by a loop, so the nesting
  /// limit above does not bound it: the height does, before the passes that
  /// recurse on the tree could exhaust the stack.
  ExprPtr finished(ExprPtr expr) const {
    uint32_t below = 0;
    for (const ExprPtr& operand : expr->operands) {
      below = std::max(below, operand->height);
    }
    expr->height = below + 1;
    if (expr->height > kMaxHeight) {
      // Where the parser is: the operand that made the tree too high ends there.
      const size_t at = peek().position;
      throw ParseError{StrCat("Expression too deeply nested at position ", std::to_string(at),
                              " (more than ", std::to_string(kMaxHeight),
                              " levels)"),
                       at};
    }
    return expr;
  }

  static constexpr int kMaxDepth = 256;
  static constexpr uint32_t kMaxHeight = 1024;

  std::vector<Token> tokens_;
  size_t index_ = 0;
  int depth_ = 0;
};

}  // namespace

bool parseScript(std::string_view script, std::vector<ExprPtr>& statements,
                 ParseError& error) {
  Parser parser(tokenize(script));
  return parser.parseAll(statements, error);
}

}  // namespace BT::script
