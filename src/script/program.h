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

/// The fast form of a statement (fast_lowering.cpp): the same computation on
/// plain doubles (on int64 for `x := x <op> whole number` within +-(2^53-1),
/// where it is exactly the same), for statements made only of numbers, names, + - * /, ! and
/// unary -, && ||, single comparisons (a name against a string literal too)
/// and a final `name := ...` / `name = ...`. It reads the same entries the
/// general code reads and writes only at its last step, so whenever a value
/// turns out not to be a plain number it gives up having changed nothing,
/// and the statement's general code runs instead.
enum class FastCode : uint8_t {
  NUMBER,          // push `number`
  LOAD,            // push the number held by name `a`
  STRING_COMPARE,  // push (name `a` <op> string constant `b`) ? 1 : 0
  NEGATE,
  NOT,
  ARITHMETIC,      // op: + - * /
  LOGIC,           // op: && ||
  COMPARE,         // op: == != < > <= >=
  ASSIGN_RESULT,   // name `a` <op> the value computed by the statement
  ASSIGN_CONSTANT, // name `a` <op> constant `b`
  // Fused forms of the commonest sequences (one dispatch, one entry access):
  NAME_ARITHMETIC, // push (name `a` <op> `number`)       = LOAD, NUMBER, ARITHMETIC
  NAME_COMPARE,    // push (name `a` <op> `number`) ? 1:0  = LOAD, NUMBER, COMPARE
  UPDATE,          // name `a` := name `a` <op> `number`   = NAME_ARITHMETIC, ASSIGN_RESULT
                   // (`b` = 1: `number` is whole, the step may run on int64)
};

struct FastInstruction {
  FastCode code;
  Op op = Op::ADD;
  uint32_t a = 0;
  uint32_t b = 0;
  double number = 0;
};

/// One statement of a Program: its general code is code[begin, end), the POP
/// that ends it included.
struct Statement {
  size_t begin = 0;
  size_t end = 0;
  std::vector<FastInstruction> fast;  // empty: no fast form
  bool bare_name = false;             // the statement is one name and nothing else
};

/// Whether the fast form of `statement` ends with an assignment.
inline bool isFastAssignment(const Statement& statement) {
  if (statement.fast.empty()) {
    return false;
  }
  const FastCode last = statement.fast.back().code;
  return last == FastCode::ASSIGN_RESULT || last == FastCode::ASSIGN_CONSTANT ||
         last == FastCode::UPDATE;
}

/// Deepest stack a fast statement may use (deeper ones have no fast form).
constexpr size_t kFastStackSize = 16;

struct Program {
  std::string source;
  std::vector<Instruction> code;
  std::vector<Any> constants;
  std::vector<std::string> names;  // as written, e.g. "x" or "@x"
  std::vector<Statement> statements;
  size_t max_stack = 0;
};

/// Fills program.statements (and their fast forms) from program.code.
void lowerStatements(Program& program);

/// False only while a test compares the general code with the fast forms
/// (detail::setScriptFastFormsEnabled).
bool fastFormsEnabled();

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

  /// run(), for a caller that does not want the value.
  void runForEffects(Ast::Environment& env) {
    // `x := x + 1`, `y := x * 2`: run without the fast-form loop (whose
    // frame costs more than the assignment itself).
    if (const FastInstruction* code = update_code_) {
      bindEnvironment(env);
      if (update(*code, env, nullptr) != FastOutcome::DONE) {
        runForEffectsGeneral(env);
      }
      return;
    }
    if (const FastInstruction* code = name_assign_code_) {
      bindEnvironment(env);
      if (assignArithmetic(code, env) != FastOutcome::DONE) {
        runForEffectsGeneral(env);
      }
      return;
    }
    // One statement with a fast form, the usual script: no loop, no Any.
    if (const Statement* statement = effects_statement_) {
      bindEnvironment(env);
      FastValue ignored{};
      if (executeFast(*statement, env, ignored, nullptr) == FastOutcome::DONE) {
        return;
      }
    }
    runForEffectsGeneral(env);
  }

  /// `run(env).cast<bool>()`, without building the Any when the last
  /// statement has a fast form. Same errors. Always inline: g++ stops
  /// inlining it into the pre-condition check once it has four shapes, and
  /// the call costs a `_skipIf` leaf 9 instructions.
  __attribute__((always_inline)) bool truth(Ast::Environment& env) {
    // A lone name (`_skipIf="flag"`, `_while="busy"`): one entry read under
    // its lock, no interpreter loop. Anything but a plain number or boolean
    // (an enum, a missing entry, a string) goes to the general code.
    if (bare_name_ != kNoName) {
      return truthBy(env, [&](bool& value) { return bareNameTruth(env, value); });
    }
    // `x > 0`, `battery <= 20`: one fused comparison, without the loop.
    if (const FastInstruction* compare = compare_code_) {
      return truthBy(env, [&](bool& value) { return compareTruth(*compare, env, value); });
    }
    // Fused tests joined by && and || (`a > 10 && b != 'x'`): each test to
    // a bool, without the stack of doubles.
    if (chain_code_ != nullptr) {
      return truthBy(env, [&](bool& value) { return chainTruth(env, value); });
    }
    // One statement whose fast form computes a number, the usual condition:
    // no Any, no loop. (The fast path raises no script error: it hands
    // anything unusual to the general code.)
    // (A bare name qualifies here: its truth needs no copy of the entry.)
    if (const Statement* statement = truth_statement_) {
      bindEnvironment(env);
      FastValue result{};
      if (executeFast(*statement, env, result, nullptr) == FastOutcome::DONE &&
          (!result.integral || result.number == 0 || result.number == 1)) {
        return result.number != 0;
      }
    }
    return truthGeneral(env);
  }

  const Program& program() const { return *program_; }
  const std::shared_ptr<const Program>& programPtr() const { return program_; }

 private:
  struct NameSlot {
    BT::detail::CachedEntry cached;
    // The name is a scripting enum (its value is enum_value), as of the
    // table the evaluator last checked (see bindEnvironment()).
    bool is_enum = false;
    double enum_value = 0;
  };

  // A number on the fast path's stack; `integral` when it came from an
  // integer entry (&& and || accept only 0 and 1 from those, like Any's cast).
  struct FastValue {
    double number;
    bool integral;
  };
  enum class FastOutcome : uint8_t { DONE, GENERAL };

  bool truthGeneral(Ast::Environment& env);
  // truth() by one of its shortcuts: `test(value)` once the environment is
  // bound, the general code when the shortcut says no.
  template <typename Test>
  __attribute__((always_inline)) bool truthBy(Ast::Environment& env, const Test& test) {
    bindEnvironment(env);
    bool value = false;
    return test(value) ? value : truthGeneral(env);
  }
  void runForEffectsGeneral(Ast::Environment& env);
  // Runs the first `count` statements; the last one's value goes to
  // `*result` when not null.
  void runStatements(Ast::Environment& env, size_t count, Any* result);
  // The program's only statement when it has a fast form: for
  // runForEffects() (not a bare name: its value is the entry's Any) and for
  // truth() (not an assignment). Found once, at construction.
  const Statement* effects_statement_ = nullptr;
  // The commonest fast statements, run without executeFast() (found once,
  // at construction): for runForEffects(), `x := x <op> n` (UPDATE) and
  // `y := x <op> n` (NAME_ARITHMETIC then ASSIGN_RESULT); for truth(), `x <cmp> n` (NAME_COMPARE).
  const FastInstruction* update_code_ = nullptr;
  const FastInstruction* name_assign_code_ = nullptr;  // the pair
  const FastInstruction* compare_code_ = nullptr;
  const Statement* truth_statement_ = nullptr;
  // A truth statement that is a chain of fused tests (NAME_COMPARE,
  // STRING_COMPARE) joined left to right by && or ||: test, then (test,
  // LOGIC) pairs; chain_length_ instructions. Found once, at construction.
  const FastInstruction* chain_code_ = nullptr;
  uint32_t chain_length_ = 0;
  // truth() of that chain. Every test runs, as the general code evaluates
  // both sides of && and ||; false when one of them needs the general code.
  bool chainTruth(Ast::Environment& env, bool& out);
  bool testTruth(const FastInstruction& ins, Ast::Environment& env, bool& out);
  // The name of a program that is one bare name with a fast form (else
  // kNoName), for truth(). Found once, at construction.
  static constexpr uint32_t kNoName = UINT32_MAX;
  uint32_t bare_name_ = kNoName;
  // truth() of the bare name: false when the general code must decide
  // (same answers as the fast form's LOAD followed by truth()'s test).
  bool bareNameTruth(Ast::Environment& env, bool& out) {
    Blackboard::Entry* entry = nonEnumEntry(bare_name_, env);
    if (entry == nullptr) {
      return false;
    }
    std::unique_lock<EntryMutex> lock(entry->entry_mutex);
    const Any& value = entry->value;
    if (value.kind() == detail::AnyKind::INT64) {
      const int64_t number = value.rawInt64();
      out = number == 1;
      return number == 0 || number == 1;  // others: the cast's error message
    }
    if (value.kind() == detail::AnyKind::DOUBLE) {
      out = value.rawDouble() != 0;
      return true;
    }
    return false;
  }
  // Called first by every run: the slots' cached entries and enum answers
  // then hold for `env` for the whole run, so a name's read tests neither
  // again. Registering enums only adds names, so the table's size tells
  // whether it changed since the last check.
  void bindEnvironment(Ast::Environment& env) {
    if (env.vars != slots_blackboard_owner_) {
      forgetEntries(env);
    }
    const EnumsTable* enums = env.enums.get();
    if (enums != checked_enums_ || (enums != nullptr && enums->size() != checked_enums_size_)) {
      checkEnums(enums);
    }
  }
  void forgetEntries(Ast::Environment& env);
  void checkEnums(const EnumsTable* enums);
  // The general code of one statement; returns its value, which stays in
  // its stack slot until the next run (a caller that discards it copies nothing).
  const Any& execute(Ast::Environment& env, const Statement& statement);
  // The fast form of `statement`. GENERAL: nothing was written, run the
  // general code. DONE: `value` holds the result, or, for an assignment,
  // `*assigned` (when not null) the entry's new value.
  FastOutcome executeFast(const Statement& statement, Ast::Environment& env, FastValue& value,
                          Any* assigned);
  bool loadNumber(uint32_t name, Ast::Environment& env, FastValue& out);
  FastOutcome update(const FastInstruction& ins, Ast::Environment& env, Any* assigned);
  // The NAME_ARITHMETIC, ASSIGN_RESULT pair at `pair`, as executeFast() runs it.
  FastOutcome assignArithmetic(const FastInstruction* pair, Ast::Environment& env);
  // truth() of a lone NAME_COMPARE; false: the general code decides.
  bool compareTruth(const FastInstruction& ins, Ast::Environment& env, bool& out);
  // Its body, inline in fast_evaluator.cpp (chains of tests, executeFast).
  bool numberTest(const FastInstruction& ins, Ast::Environment& env, bool& out);
  // The entry a name stands for, or null when the name is an enum (its
  // value is a number) or has no entry.
  __attribute__((always_inline)) Blackboard::Entry* nonEnumEntry(uint32_t name,
                                                                 Ast::Environment& env) {
    NameSlot& slot = slots_[name];
    if (slot.is_enum) {
      return nullptr;
    }
    return entryFor(slot, name, env.vars.get());
  }
  Blackboard::Entry* resolveEntry(NameSlot& slot, const std::string& name, Blackboard& bb);
  // The cached entry, inline; the lookup above only when it is stale. A
  // cached entry was found in `bb` (bindEnvironment() forgets them when the
  // blackboard changes), so a null `bb` (no blackboard) only matters here.
  Blackboard::Entry* entryFor(NameSlot& slot, uint32_t name, Blackboard* bb) {
    if (slot.cached.current()) {
      Blackboard::Entry* entry = slot.cached.entry.get();
      if (entry == nullptr) {
        __builtin_unreachable();  // a current cached entry is never null
      }
      return entry;  // so that the callers' null tests fold away on this path
    }
    return bb != nullptr ? resolveEntry(slot, program_->names[name], *bb) : nullptr;
  }
  void load(Any& out, uint32_t name, Ast::Environment& env);
  void assign(Any& value, Op op, uint32_t name, Ast::Environment& env);

  std::shared_ptr<const Program> program_;
  std::vector<Any> stack_;
  std::vector<NameSlot> slots_;
  // Blackboard the slots were resolved in (held, so a new blackboard at the
  // same address is never mistaken for it).
  std::shared_ptr<Blackboard> slots_blackboard_owner_;
  // The enums table (and its size) the slots' is_enum answers are for.
  const EnumsTable* checked_enums_ = nullptr;
  size_t checked_enums_size_ = 0;
};

}  // namespace BT::script
