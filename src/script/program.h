// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A compiled script: a flat list of instructions for a small stack machine,
// a constant pool and a table of the names it uses. Evaluation does no
// parsing and no name lookup once a name has been resolved against a
// blackboard (the resolution is cached per evaluator, see Evaluator).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"
#include "script/syntax.h"

namespace BT::script {

enum class OpCode : uint8_t {
  PUSH_CONST,      // a = constant index
  LOAD,            // a = name index
  UNARY,           // op
  BINARY,          // op
  COMPARE_STEP,    // op; a = jump target if false (pushes 0.0 there)
  COMPARE_LAST,    // op
  JUMP_IF_FALSE,   // a = target; pops the ternary condition
  JUMP,            // a = target
  ASSIGN_CHECK,    // op, a = name index: existence checks before the right side runs
  ASSIGN,          // op, a = name index
  FAIL_NOT_ENTRY,  // the left side of an assignment is not a name
  POP,             // end of a statement
};

struct Instruction {
  OpCode code;
  Op op = Op::ADD;
  uint32_t a = 0;
};

struct Program {
  std::string source;
  std::vector<Instruction> code;
  std::vector<Any> constants;
  std::vector<std::string> names;  // as written, e.g. "x" or "@x"
  size_t max_stack = 0;
};

/// Compiles parsed statements. Never fails (all checks are syntactic).
std::shared_ptr<const Program> compile(std::string_view source,
                                       const std::vector<ExprPtr>& statements);

/// Runs a Program. Holds the evaluation stack and, per name, the entry (or
/// enum value) it resolved to for the last blackboard it ran against.
/// One evaluator per script instance; not thread-safe.
class Evaluator {
 public:
  explicit Evaluator(std::shared_ptr<const Program> program);

  /// The value of the last statement. Throws RuntimeError
  /// "Error in script [<source>]\n<reason>" on any run-time error.
  Any run(Ast::Environment& env);

  const Program& program() const { return *program_; }
  const std::shared_ptr<const Program>& programPtr() const { return program_; }

 private:
  struct NameSlot {
    std::shared_ptr<Blackboard::Entry> entry;
    std::shared_ptr<Blackboard> owner;
    uint64_t epoch = 0;
    const EnumsTable* enums = nullptr;  // table the enum check was made against
    size_t enums_size = 0;
    bool is_enum = false;
    double enum_value = 0;
  };

  Any execute(Ast::Environment& env);
  bool resolveEnum(NameSlot& slot, const std::string& name, const EnumsTable* enums);
  Blackboard::Entry* resolveEntry(NameSlot& slot, const std::string& name, Blackboard& bb);
  // The cached answers, inline; the lookups above only when they are stale.
  bool isEnum(NameSlot& slot, uint32_t name, const EnumsTable* enums) {
    if (slot.enums == enums && (enums == nullptr || slot.enums_size == enums->size())) {
      return slot.is_enum;
    }
    return resolveEnum(slot, program_->names[name], enums);
  }
  Blackboard::Entry* entryFor(NameSlot& slot, uint32_t name, Blackboard& bb) {
    if (slot.entry && slot.owner->structureEpoch() == slot.epoch) {
      return slot.entry.get();
    }
    return resolveEntry(slot, program_->names[name], bb);
  }
  void load(Any& out, uint32_t name, Ast::Environment& env);
  void assign(Any& value, Op op, uint32_t name, Ast::Environment& env);

  std::shared_ptr<const Program> program_;
  std::vector<Any> stack_;
  std::vector<NameSlot> slots_;
  // Blackboard the slots were resolved in (held, so a new blackboard at the
  // same address is never mistaken for it).
  std::shared_ptr<Blackboard> slots_blackboard_owner_;
};

}  // namespace BT::script
