// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Runs the fast form of a statement (fast_lowering.cpp) on a stack of plain
// doubles (an in-place integer step on int64 where doubles would give the
// same, and chains of tests straight to bools). Every step computes what the
// general operator computes for plain numbers; a value that is anything else (a string, an empty or missing
// entry, an integer a double cannot hold, a write the in-place store does
// not cover) sends the statement back to its general code, and since the
// only write is the last step, nothing has changed when that happens.
#include "script/program.h"
#include "script/value_ops.h"
#include "util/tick_time.h"

namespace BT::script {

inline __attribute__((always_inline)) bool Evaluator::loadNumber(uint32_t name,
                                                                 Ast::Environment& env,
                                                                 FastValue& out) {
  NameSlot& slot = slots_[name];
  if (slot.is_enum) {
    out = {slot.enum_value, false};
    return true;
  }
  Blackboard::Entry* entry = entryFor(slot, name, env.vars.get());
  if (entry == nullptr) {
    return false;
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  const Any& value = entry->value;
  if (!exactDouble(value, out.number)) {
    return false;
  }
  out.integral = value.kind() == detail::AnyKind::INT64;
  return true;
}

namespace {

// && and || take a double as "!= 0" and an integer only as 0 or 1 (Any's
// cast to bool); false when the general code would report an error.
bool logicOperand(const double number, const bool integral, bool& out) {
  if (integral && number != 0 && number != 1) {
    return false;
  }
  out = number != 0;
  return true;
}

// The write every fast assignment ends with: under the entry's lock,
// `store` changes its value in place (false: it could not, nothing was
// written); then the sequence number and the stamp, and the new value to
// `*assigned` when asked. False for a missing entry too.
template <typename Store>
inline __attribute__((always_inline)) bool storeInPlace(Blackboard::Entry* entry, Any* assigned,
                                                        const Store& store) {
  if (entry == nullptr) {
    return false;
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  if (!store(entry->value)) {
    return false;
  }
  entry->sequence_id++;
  entry->stamp = detail::currentTickTime();  // writeStamp(), inline
  if (assigned != nullptr) {
    *assigned = entry->value;
  }
  return true;
}

}  // namespace

// x <op> step on int64, for an x and a result within +-(2^53-1): there the
// double code computes exactly the same (false: let it decide).
inline bool integerStep(Op op, int64_t x, int64_t step, int64_t& out) {
  constexpr int64_t kMaxExact = kMaxExactInteger;
  if (x > kMaxExact || x < -kMaxExact) {
    return false;
  }
  bool overflow = false;
  switch (op) {
    case Op::ADD:
      overflow = __builtin_add_overflow(x, step, &out);
      break;
    case Op::SUB:
      overflow = __builtin_sub_overflow(x, step, &out);
      break;
    default:
      overflow = __builtin_mul_overflow(x, step, &out);
      break;
  }
  return !overflow && out <= kMaxExact && out >= -kMaxExact;
}

// `x := x <op> number` under one lock of x's entry. An enum named x, a value
// that is not a plain number, or a result the entry cannot hold in place:
// the general code (nothing was written).
Evaluator::FastOutcome Evaluator::update(const FastInstruction& ins, Ast::Environment& env,
                                         Any* assigned) {
  const bool done = storeInPlace(nonEnumEntry(ins.a, env), assigned, [&ins](Any& value) {
    int64_t stepped = 0;
    if (ins.b != 0 && value.kind() == detail::AnyKind::INT64 &&
        integerStep(ins.op, value.rawInt64(), static_cast<int64_t>(ins.number), stepped)) {
      value.setRawInt64(stepped);
      return true;
    }
    double current = 0;
    return exactDouble(value, current) &&
           storeDoubleInPlace(value, arithmeticOf(ins.op, current, ins.number));
  });
  return done ? FastOutcome::DONE : FastOutcome::GENERAL;
}

Evaluator::FastOutcome Evaluator::assignArithmetic(const FastInstruction* pair,
                                                   Ast::Environment& env) {
  // NAME_ARITHMETIC
  FastValue loaded;
  if (!loadNumber(pair[0].a, env, loaded)) {
    return FastOutcome::GENERAL;
  }
  const double computed = arithmeticOf(pair[0].op, loaded.number, pair[0].number);
  // ASSIGN_RESULT (a missing target: := creates it, = reports it, general code)
  const uint32_t target = pair[1].a;
  const bool done = storeInPlace(entryFor(slots_[target], target, env.vars.get()), nullptr,
                                 [computed](Any& value) { return storeDoubleInPlace(value, computed); });
  return done ? FastOutcome::DONE : FastOutcome::GENERAL;
}

inline __attribute__((always_inline)) bool Evaluator::numberTest(const FastInstruction& ins,
                                                                  Ast::Environment& env,
                                                                  bool& out) {
  FastValue loaded;
  if (!loadNumber(ins.a, env, loaded)) {
    return false;
  }
  out = compareNumbers(ins.op, loaded.number, ins.number);
  return true;
}

// The out-of-line entry for truth()'s `x cmp n` shortcut (program.h, inline
// in other files, cannot reach numberTest()).
bool Evaluator::compareTruth(const FastInstruction& ins, Ast::Environment& env, bool& out) {
  return numberTest(ins, env, out);
}

inline __attribute__((always_inline)) bool Evaluator::testTruth(const FastInstruction& ins,
                                                                 Ast::Environment& env,
                                                                 bool& out) {
  if (ins.code == FastCode::NAME_COMPARE) {
    return numberTest(ins, env, out);
  }
  // STRING_COMPARE
  Blackboard::Entry* entry = nonEnumEntry(ins.a, env);
  if (entry == nullptr) {
    return false;
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  if (!entry->value.isString()) {
    return false;
  }
  out = compareStrings(ins.op, entry->value.rawString(), program_->constants[ins.b].rawString());
  return true;
}

bool Evaluator::chainTruth(Ast::Environment& env, bool& out) {
  const FastInstruction* code = chain_code_;
  bool result = false;
  if (!testTruth(code[0], env, result)) {
    return false;
  }
  for (uint32_t i = 1; i < chain_length_; i += 2) {
    bool next = false;
    if (!testTruth(code[i], env, next)) {
      return false;
    }
    result = code[i + 1].op == Op::AND ? (result && next) : (result || next);
  }
  out = result;
  return true;
}

Evaluator::FastOutcome Evaluator::executeFast(const Statement& statement, Ast::Environment& env,
                                              FastValue& value, Any* assigned) {
  FastValue stack[kFastStackSize];
  size_t sp = 0;
  for (const FastInstruction& ins : statement.fast) {
    switch (ins.code) {
      case FastCode::NUMBER:
        stack[sp++] = {ins.number, ins.b != 0};
        break;
      case FastCode::LOAD:
        if (!loadNumber(ins.a, env, stack[sp])) {
          return FastOutcome::GENERAL;
        }
        sp++;
        break;
      case FastCode::STRING_COMPARE:
      case FastCode::NAME_COMPARE: {
        bool holds = false;
        if (!testTruth(ins, env, holds)) {
          return FastOutcome::GENERAL;
        }
        stack[sp++] = {holds ? 1.0 : 0.0, false};
        break;
      }
      case FastCode::NAME_ARITHMETIC: {
        FastValue loaded;
        if (!loadNumber(ins.a, env, loaded)) {
          return FastOutcome::GENERAL;
        }
        stack[sp++] = {arithmeticOf(ins.op, loaded.number, ins.number), false};
        break;
      }
      case FastCode::UPDATE:
        return update(ins, env, assigned);
      case FastCode::NEGATE:
        stack[sp - 1] = {-stack[sp - 1].number, false};
        break;
      case FastCode::NOT:
        stack[sp - 1] = {stack[sp - 1].number == 0 ? 1.0 : 0.0, false};
        break;
      case FastCode::ARITHMETIC:
        stack[sp - 2] = {arithmeticOf(ins.op, stack[sp - 2].number, stack[sp - 1].number), false};
        sp--;
        break;
      case FastCode::LOGIC: {
        bool a = stack[sp - 2].number != 0;
        bool b = stack[sp - 1].number != 0;
        // Only an integer entry's value needs the 0-or-1 check (the usual
        // operands, comparison results, are never integral).
        if (__builtin_expect(stack[sp - 2].integral | stack[sp - 1].integral, 0) &&
            (!logicOperand(stack[sp - 2].number, stack[sp - 2].integral, a) ||
             !logicOperand(stack[sp - 1].number, stack[sp - 1].integral, b))) {
          return FastOutcome::GENERAL;
        }
        const bool r = ins.op == Op::AND ? (a && b) : (a || b);
        stack[sp - 2] = {r ? 1.0 : 0.0, false};
        sp--;
        break;
      }
      case FastCode::COMPARE: {
        const bool holds = compareNumbers(ins.op, stack[sp - 2].number, stack[sp - 1].number);
        stack[sp - 2] = {holds ? 1.0 : 0.0, false};
        sp--;
        break;
      }
      case FastCode::ASSIGN_RESULT:
      case FastCode::ASSIGN_CONSTANT: {
        // A missing entry (or no blackboard): := creates it, = reports it,
        // general code.
        Blackboard::Entry* entry = entryFor(slots_[ins.a], ins.a, env.vars.get());
        const bool done =
            ins.code == FastCode::ASSIGN_RESULT
                ? storeInPlace(entry, assigned,
                               [computed = stack[sp - 1].number](Any& stored) {
                                 return storeDoubleInPlace(stored, computed);
                               })
                : storeInPlace(entry, assigned, [this, &ins](Any& stored) {
                    return storeNumberInPlace(stored, program_->constants[ins.b]);
                  });
        return done ? FastOutcome::DONE : FastOutcome::GENERAL;
      }
    }
  }
  value = stack[0];
  return FastOutcome::DONE;
}

}  // namespace BT::script
