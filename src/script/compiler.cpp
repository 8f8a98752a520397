// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Parse tree -> flat stack-machine code (post-order, with jumps for the
// ternary and for the short-circuit of comparison chains).
#include <algorithm>
#include <string_view>
#include <unordered_map>

#include "script/program.h"

namespace BT::script {

namespace {

class Compiler {
 public:
  explicit Compiler(Program& program) : program_(program) {}

  void statement(const Expr& expr) {
    emit(expr);
    program_.code.push_back({OpCode::POP});
    depth_--;
  }

 private:
  // A map beside the list: a script of thousands of distinct names (a
  // generated one) compiled in quadratic time with a linear search.
  uint32_t nameIndex(const std::string& name) {
    auto it = index_.find(name);
    if (it != index_.end()) {
      return it->second;
    }
    const auto index = static_cast<uint32_t>(program_.names.size());
    program_.names.push_back(name);
    index_.emplace(name, index);
    return index;
  }

  void push() {
    depth_++;
    program_.max_stack = std::max(program_.max_stack, depth_);
  }

  size_t here() const { return program_.code.size(); }

  void emit(const Expr& expr) {
    switch (expr.kind) {
      case Expr::Kind::LITERAL:
        program_.constants.push_back(expr.literal);
        program_.code.push_back(
            {OpCode::PUSH_CONST, Op::ADD, uint32_t(program_.constants.size() - 1)});
        push();
        break;
      case Expr::Kind::NAME:
        program_.code.push_back({OpCode::LOAD, Op::ADD, nameIndex(expr.name)});
        push();
        break;
      case Expr::Kind::UNARY:
        emit(*expr.operands[0]);
        program_.code.push_back({OpCode::UNARY, expr.op});
        break;
      case Expr::Kind::BINARY:
        // Both sides are always evaluated (4.x has no short-circuit for && ||).
        emit(*expr.operands[0]);
        emit(*expr.operands[1]);
        program_.code.push_back({OpCode::BINARY, expr.op});
        depth_--;
        break;
      case Expr::Kind::COMPARISON: {
        emit(*expr.operands[0]);
        std::vector<size_t> patches;
        for (size_t i = 0; i < expr.comparison_ops.size(); i++) {
          emit(*expr.operands[i + 1]);
          const bool last = (i + 1 == expr.comparison_ops.size());
          program_.code.push_back(
              {last ? OpCode::COMPARE_LAST : OpCode::COMPARE_STEP, expr.comparison_ops[i]});
          if (!last) {
            patches.push_back(here() - 1);
          }
          depth_--;
        }
        for (size_t index : patches) {
          program_.code[index].a = static_cast<uint32_t>(here());
        }
        break;
      }
      case Expr::Kind::TERNARY: {
        emit(*expr.operands[0]);
        const size_t jump_else = here();
        program_.code.push_back({OpCode::JUMP_IF_FALSE});
        depth_--;
        emit(*expr.operands[1]);
        const size_t jump_end = here();
        program_.code.push_back({OpCode::JUMP});
        depth_--;
        program_.code[jump_else].a = static_cast<uint32_t>(here());
        emit(*expr.operands[2]);
        program_.code[jump_end].a = static_cast<uint32_t>(here());
        break;
      }
      case Expr::Kind::ASSIGNMENT: {
        const Expr& target = *expr.operands[0];
        if (target.kind != Expr::Kind::NAME) {
          // Checked when run, like 4.x: "3 = 2" parses but fails.
          program_.code.push_back({OpCode::FAIL_NOT_ENTRY, expr.op});
          push();
          break;
        }
        const uint32_t name = nameIndex(target.name);
        program_.code.push_back({OpCode::ASSIGN_CHECK, expr.op, name});
        emit(*expr.operands[1]);
        program_.code.push_back({OpCode::ASSIGN, expr.op, name});
        break;
      }
    }
  }

  std::unordered_map<std::string, uint32_t> index_;
  Program& program_;
  size_t depth_ = 0;
};

}  // namespace

std::shared_ptr<const Program> compile(std::string_view source,
                                       const std::vector<ExprPtr>& statements) {
  auto program = std::make_shared<Program>();
  program->source = std::string(source);
  Compiler compiler(*program);
  for (const auto& statement : statements) {
    compiler.statement(*statement);
  }
  lowerStatements(*program);
  return program;
}

}  // namespace BT::script
