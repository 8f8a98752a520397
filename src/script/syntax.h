// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The parse tree of a script. It lives only while a script is compiled:
// the compiler turns it into a flat Program (program.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT::script {

enum class Op : uint8_t {
  // unary
  NEGATE,
  COMPLEMENT,
  NOT,
  // binary
  ADD,
  SUB,
  MUL,
  DIV,
  CONCAT,
  BIT_AND,
  BIT_OR,
  BIT_XOR,
  AND,
  OR,
  // comparison
  EQUAL,
  NOT_EQUAL,
  LESS,
  GREATER,
  LESS_EQUAL,
  GREATER_EQUAL,
  // assignment
  ASSIGN_CREATE,  // :=
  ASSIGN_EXISTING,  // =
  ASSIGN_ADD,
  ASSIGN_SUB,
  ASSIGN_MUL,
  ASSIGN_DIV,
};

/// Source text of an operator, as used in error messages ("+", ":=", ...).
const char* opText(Op op);

struct Expr {
  enum class Kind : uint8_t { LITERAL, NAME, UNARY, BINARY, COMPARISON, TERNARY, ASSIGNMENT };
  Kind kind;
  Op op = Op::ADD;
  Any literal;                               // LITERAL
  std::string name;                          // NAME
  std::vector<std::unique_ptr<Expr>> operands;  // children (COMPARISON: e0..en)
  std::vector<Op> comparison_ops;            // COMPARISON: op1..opn
  size_t position = 0;                       // where the expression starts
  // Levels of this tree (1 for a leaf). Every pass over a parse tree
  // (compiler, lowering, destruction) recurses on it: the parser bounds it.
  uint32_t height = 1;
};

using ExprPtr = std::unique_ptr<Expr>;

/// A parse failure: the spec's message and the byte offset it points at.
struct ParseError {
  std::string message;
  size_t position = 0;
};

/// Parses a whole script (statements separated by any number of ';').
/// Returns false and fills `error` on failure.
bool parseScript(std::string_view script, std::vector<ExprPtr>& statements, ParseError& error);

}  // namespace BT::script
