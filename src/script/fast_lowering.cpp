// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Splits a Program into statements and gives each statement that qualifies a
// fast form (see FastCode in program.h). The general code stays the
// reference: a statement is lowered only when every step of it has a fast
// instruction that computes exactly what the general one computes for plain
// numbers, and that can tell at run time when it is not given plain numbers.
#include <atomic>
#include <optional>

#include "script/program.h"
#include "script/value_ops.h"

namespace BT::script {

namespace {

// Where a value on the (compile-time) stack comes from: a name or a
// constant taken as is, or the result of an operator (always a double).
enum class Origin : uint8_t { NAME, NUMBER, COMPUTED };

bool isAssignmentInPlace(Op op) { return op == Op::ASSIGN_CREATE || op == Op::ASSIGN_EXISTING; }

// `"s" op b` is `b mirrored(op) "s"`.
Op mirrored(Op op) {
  switch (op) {
    case Op::LESS:
      return Op::GREATER;
    case Op::GREATER:
      return Op::LESS;
    case Op::LESS_EQUAL:
      return Op::GREATER_EQUAL;
    case Op::GREATER_EQUAL:
      return Op::LESS_EQUAL;
    default:
      return op;
  }
}

// Whether `x <op> number` may be computed on int64 when x holds one: + - *
// by a whole number a double holds exactly (UPDATE's `b`). Within +-(2^53-1)
// both ways give the same result; outside it the double code decides.
bool allowsIntegerStep(Op op, double number) {
  constexpr auto kMaxExact = static_cast<double>(kMaxExactInteger);
  return (op == Op::ADD || op == Op::SUB || op == Op::MUL) && number >= -kMaxExact &&
         number <= kMaxExact && number == static_cast<double>(static_cast<int64_t>(number));
}

// LOAD, NUMBER, ARITHMETIC|COMPARE -> NAME_ARITHMETIC|NAME_COMPARE, and a
// whole `x := x <op> number` -> UPDATE. (NUMBER's integer flag only matters
// to && and ||, which these do not involve.)
std::vector<FastInstruction> fuse(const std::vector<FastInstruction>& code) {
  std::vector<FastInstruction> out;
  for (size_t i = 0; i < code.size(); i++) {
    if (i + 2 < code.size() && code[i].code == FastCode::LOAD &&
        code[i + 1].code == FastCode::NUMBER &&
        (code[i + 2].code == FastCode::ARITHMETIC || code[i + 2].code == FastCode::COMPARE)) {
      const FastCode fused = code[i + 2].code == FastCode::ARITHMETIC ? FastCode::NAME_ARITHMETIC
                                                                      : FastCode::NAME_COMPARE;
      out.push_back({fused, code[i + 2].op, code[i].a, 0, code[i + 1].number});
      i += 2;
      continue;
    }
    out.push_back(code[i]);
  }
  if (out.size() == 2 && out[0].code == FastCode::NAME_ARITHMETIC &&
      out[1].code == FastCode::ASSIGN_RESULT && out[0].a == out[1].a) {
    return {{FastCode::UPDATE, out[0].op, out[0].a, allowsIntegerStep(out[0].op, out[0].number) ? 1u : 0u,
             out[0].number}};
  }
  return out;
}

class StatementLowering {
 public:
  StatementLowering(const Program& program, const Statement& statement)
      : program_(program), begin_(statement.begin), pop_(statement.end - 1) {}

  /// The fast form, or nothing when the statement has none.
  std::optional<std::vector<FastInstruction>> lower() {
    if (lowerConstantAssignment() || lowerBareName()) {
      return std::move(out_);
    }
    for (size_t pc = begin_; pc < pop_; pc++) {
      if (!step(pc)) {
        return std::nullopt;
      }
    }
    if (stack_.size() != 1) {
      return std::nullopt;
    }
    // An assignment ends the statement; anything else must have been
    // computed (a name or constant alone would have to keep its own type).
    if (!assigned_ && stack_.back() != Origin::COMPUTED) {
      return std::nullopt;
    }
    return fuse(out_);
  }

  bool bareName() const { return bare_name_; }

 private:
  const Instruction& at(size_t pc) const { return program_.code[pc]; }

  // `name := <number>` / `name = <number>`.
  bool lowerConstantAssignment() {
    if (pop_ - begin_ != 3 || at(begin_).code != OpCode::ASSIGN_CHECK ||
        at(begin_ + 1).code != OpCode::PUSH_CONST || at(begin_ + 2).code != OpCode::ASSIGN ||
        !isAssignmentInPlace(at(begin_ + 2).op)) {
      return false;
    }
    const uint32_t constant = at(begin_ + 1).a;
    double ignored = 0;
    if (!exactDouble(program_.constants[constant], ignored)) {
      return false;
    }
    out_.push_back({FastCode::ASSIGN_CONSTANT, at(begin_ + 2).op, at(begin_ + 2).a, constant});
    return true;
  }

  // `name`: only a truth test can use it without the entry's own Any.
  bool lowerBareName() {
    if (pop_ - begin_ != 1 || at(begin_).code != OpCode::LOAD) {
      return false;
    }
    out_.push_back({FastCode::LOAD, Op::ADD, at(begin_).a});
    bare_name_ = true;
    return true;
  }

  bool isStringConstant(size_t pc) const {
    return at(pc).code == OpCode::PUSH_CONST && program_.constants[at(pc).a].isString();
  }

  // name <op> 'text' or 'text' <op> name, as one instruction: the string is
  // compared in the entry, under its lock, and never copied.
  bool fusedStringComparison(size_t& pc) {
    if (pc + 2 >= pop_ || at(pc + 2).code != OpCode::COMPARE_LAST) {
      return false;
    }
    const Op op = at(pc + 2).op;
    if (at(pc).code == OpCode::LOAD && isStringConstant(pc + 1)) {
      out_.push_back({FastCode::STRING_COMPARE, op, at(pc).a, at(pc + 1).a});
    } else if (isStringConstant(pc) && at(pc + 1).code == OpCode::LOAD) {
      out_.push_back({FastCode::STRING_COMPARE, mirrored(op), at(pc + 1).a, at(pc).a});
    } else {
      return false;
    }
    push(Origin::COMPUTED);
    pc += 2;
    return true;
  }

  void push(Origin origin) { stack_.push_back(origin); }

  bool popOperands(size_t count) {
    if (stack_.size() < count) {
      return false;
    }
    stack_.resize(stack_.size() - count);
    return true;
  }

  bool step(size_t& pc) {
    if (assigned_ || stack_.size() >= kFastStackSize) {
      return false;  // the assignment must be the last step
    }
    const Instruction& ins = at(pc);
    switch (ins.code) {
      case OpCode::PUSH_CONST: {
        if (fusedStringComparison(pc)) {
          return true;
        }
        const Any& constant = program_.constants[ins.a];
        double number = 0;
        if (!exactDouble(constant, number)) {
          return false;
        }
        const bool integral = constant.kind() == detail::AnyKind::INT64;
        out_.push_back({FastCode::NUMBER, Op::ADD, 0, integral ? 1u : 0u, number});
        push(Origin::NUMBER);
        return true;
      }
      case OpCode::LOAD:
        if (fusedStringComparison(pc)) {
          return true;
        }
        out_.push_back({FastCode::LOAD, Op::ADD, ins.a});
        push(Origin::NAME);
        return true;
      case OpCode::UNARY:
        if ((ins.op != Op::NEGATE && ins.op != Op::NOT) || !popOperands(1)) {
          return false;
        }
        out_.push_back({ins.op == Op::NEGATE ? FastCode::NEGATE : FastCode::NOT, ins.op});
        push(Origin::COMPUTED);
        return true;
      case OpCode::BINARY: {
        FastCode code;
        if (ins.op >= Op::ADD && ins.op <= Op::DIV) {
          code = FastCode::ARITHMETIC;
        } else if (ins.op == Op::AND || ins.op == Op::OR) {
          code = FastCode::LOGIC;
        } else {
          return false;
        }
        if (!popOperands(2)) {
          return false;
        }
        out_.push_back({code, ins.op});
        push(Origin::COMPUTED);
        return true;
      }
      case OpCode::COMPARE_LAST:
        if (!popOperands(2)) {
          return false;
        }
        out_.push_back({FastCode::COMPARE, ins.op});
        push(Origin::COMPUTED);
        return true;
      case OpCode::ASSIGN_CHECK:
        // The fast assignment finds the entry missing and gives up; the
        // general code then reports it before evaluating the right side.
        return isAssignmentInPlace(ins.op);
      case OpCode::ASSIGN:
        if (!isAssignmentInPlace(ins.op) || stack_.empty() ||
            stack_.back() != Origin::COMPUTED) {
          return false;
        }
        out_.push_back({FastCode::ASSIGN_RESULT, ins.op, ins.a});
        assigned_ = true;
        return true;
      default:
        return false;  // chains, ternaries, compound assignments, ...
    }
  }

  const Program& program_;
  const size_t begin_;
  const size_t pop_;
  std::vector<FastInstruction> out_;
  std::vector<Origin> stack_;
  bool assigned_ = false;
  bool bare_name_ = false;
};

std::atomic<bool> g_fast_forms_enabled{true};

}  // namespace

bool fastFormsEnabled() { return g_fast_forms_enabled.load(std::memory_order_relaxed); }

void lowerStatements(Program& program) {
  program.statements.clear();
  const bool fast_forms = fastFormsEnabled();
  size_t begin = 0;
  for (size_t pc = 0; pc < program.code.size(); pc++) {
    if (program.code[pc].code != OpCode::POP) {
      continue;
    }
    Statement statement;
    statement.begin = begin;
    statement.end = pc + 1;
    if (fast_forms) {
      StatementLowering lowering(program, statement);
      if (auto fast = lowering.lower()) {
        statement.fast = std::move(*fast);
        statement.bare_name = lowering.bareName();
      }
    }
    program.statements.push_back(std::move(statement));
    begin = pc + 1;
  }
}

}  // namespace BT::script

namespace BT::detail {
// Testing hook, declared by tests/support/script_internals.h: scripts
// compiled while it is off have no fast forms, so a test can compare the
// two paths on the same input.
void setScriptFastFormsEnabled(bool enabled) {
  script::g_fast_forms_enabled.store(enabled, std::memory_order_relaxed);
}
}  // namespace BT::detail
