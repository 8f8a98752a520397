// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The stack machine. A name is resolved (enum table, then blackboard entry)
// the first time it is used against a blackboard and kept until that
// blackboard's structure changes, so a steady-state evaluation does no
// lookup by name and, for numbers, no allocation.
#include <new>
#include <optional>
#include "script/program.h"
#include "script/value_ops.h"
#include "util/tick_time.h"

namespace BT::script {

namespace {
bool isFusedTest(const FastInstruction& ins) {
  return ins.code == FastCode::NAME_COMPARE || ins.code == FastCode::STRING_COMPARE;
}

// test, then (test, LOGIC) pairs: `t1 && t2 || t3` as written, left to right.
bool isTestChain(const std::vector<FastInstruction>& fast) {
  if (fast.size() % 2 == 0 || !isFusedTest(fast[0])) {
    return false;
  }
  for (size_t i = 1; i < fast.size(); i += 2) {
    if (!isFusedTest(fast[i]) || fast[i + 1].code != FastCode::LOGIC) {
      return false;
    }
  }
  return true;
}
}  // namespace

Evaluator::Evaluator(std::shared_ptr<const Program> program)
    : program_(std::move(program)),
      stack_(program_->max_stack + 1),
      slots_(program_->names.size()) {
  const auto& statements = program_->statements;
  if (statements.size() == 1 && !statements[0].fast.empty()) {
    const std::vector<FastInstruction>& fast = statements[0].fast;
    if (!statements[0].bare_name) {
      effects_statement_ = &statements[0];
      if (fast.size() == 1 && fast[0].code == FastCode::UPDATE) {
        update_code_ = fast.data();
      } else if (fast.size() == 2 && fast[0].code == FastCode::NAME_ARITHMETIC &&
                 fast[1].code == FastCode::ASSIGN_RESULT) {
        name_assign_code_ = fast.data();
      }
    }
    if (!isFastAssignment(statements[0])) {
      truth_statement_ = &statements[0];
      if (fast.size() == 1 && fast[0].code == FastCode::NAME_COMPARE) {
        compare_code_ = fast.data();
      } else if (isTestChain(fast)) {
        chain_code_ = fast.data();
        chain_length_ = static_cast<uint32_t>(fast.size());
      }
    }
    const FastInstruction& first = statements[0].fast.front();
    if (statements[0].bare_name && statements[0].fast.size() == 1 &&
        first.code == FastCode::LOAD) {
      bare_name_ = first.a;
    }
  }
}

void Evaluator::checkEnums(const EnumsTable* enums) {
  checked_enums_ = enums;
  checked_enums_size_ = enums != nullptr ? enums->size() : 0;
  for (size_t i = 0; i < slots_.size(); i++) {
    NameSlot& slot = slots_[i];
    slot.is_enum = false;
    if (enums != nullptr) {
      if (auto it = enums->find(program_->names[i]); it != enums->end()) {
        slot.is_enum = true;
        slot.enum_value = it->second;
      }
    }
  }
}

Blackboard::Entry* Evaluator::resolveEntry(NameSlot& slot, const std::string& name,
                                           Blackboard& bb) {
  Blackboard::Ptr owner;
  uint64_t epoch = 0;
  auto entry = bb.getEntryWithOwner(name, &owner, &epoch);
  if (!entry) {
    slot.cached.forget();
    return nullptr;
  }
  slot.cached.entry = std::move(entry);
  slot.cached.owner = std::move(owner);
  slot.cached.epoch = epoch;
  return slot.cached.entry.get();
}

void Evaluator::load(Any& out, uint32_t name_index, Ast::Environment& env) {
  NameSlot& slot = slots_[name_index];
  if (slot.is_enum) {
    out = Any(slot.enum_value);
    return;
  }
  Blackboard::Entry* entry = entryFor(slot, name_index, env.vars.get());
  if (entry == nullptr) {
    throw RuntimeError("Variable not found: ", program_->names[name_index]);
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  out = entry->value;
}

namespace {
[[noreturn]] void failMissingEntry(const std::string& name) {
  throw RuntimeError("The blackboard entry [", name,
                     "] doesn't exist, yet.\nIf you want to create a new one, use the operator "
                     "[:=] instead of [=]");
}
}  // namespace

void Evaluator::assign(Any& value, Op op, uint32_t name_index, Ast::Environment& env) {
  if (value.empty()) {
    throw RuntimeError("The right operand of the operator [", opText(op), "] is not initialized");
  }
  NameSlot& slot = slots_[name_index];
  const std::string& name = program_->names[name_index];
  if (!env.vars) {
    throw RuntimeError("Variable not found: ", name);
  }
  std::shared_ptr<Blackboard::Entry> created;
  // A new entry's value, copied before the entry exists and moved into it:
  // out of memory, no empty entry is left (copied into the entry, it was).
  std::optional<Any> first_value;
  Blackboard::Entry* entry = entryFor(slot, name_index, env.vars.get());
  if (entry == nullptr) {
    if (op != Op::ASSIGN_CREATE) {
      failMissingEntry(name);
    }
    // Created only now that the value is known: a failing right side
    // leaves no empty entry behind (4.x created it first). The entry made
    // here is kept: another thread may unset the key before it is looked
    // up again (the write then lands in the entry it removed, as if the
    // unset had come just after it).
    first_value.emplace(value);
    created = env.vars->createEntryImpl(name, TypeInfo());
    try {
      entry = resolveEntry(slot, name, *env.vars);
    } catch (const std::bad_alloc&) {
      entry = nullptr;  // written into the entry made here, found again later
    }
    if (entry == nullptr) {
      entry = created.get();
    }
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  // Unless another thread has written it first (then the usual rules).
  const bool store_first =
      first_value && entry->value.empty() && !entry->info.isStronglyTyped();
  if (store_first) {
    entry->value = std::move(*first_value);  // `value` is already its new value
  } else if (op == Op::ASSIGN_CREATE || op == Op::ASSIGN_EXISTING) {
    if (!storeNumberInPlace(entry->value, value)) {
      storeAssignment(*entry, name, value, env.enums.get());
    }
  } else {
    storeCompound(*entry, op, value);
  }
  entry->sequence_id++;
  entry->stamp = detail::currentTickTime();  // writeStamp(), inline
  if (!store_first) {
    value = entry->value;  // the value of an assignment is the entry's new value
  }
}

void Evaluator::forgetEntries(Ast::Environment& env) {
  for (auto& slot : slots_) {
    slot.cached.forget();
  }
  slots_blackboard_owner_ = env.vars;
}

const Any& Evaluator::execute(Ast::Environment& env, const Statement& statement) {
  const Instruction* const code = program_->code.data();
  const size_t code_end = statement.end;
  const Any* const constants = program_->constants.data();
  Any* const stack = stack_.data();
  const EnumsTable* enums = env.enums.get();
  size_t sp = 0;
  size_t last = 0;
  size_t pc = statement.begin;
  while (pc < code_end) {
    const Instruction& ins = code[pc];
    switch (ins.code) {
      case OpCode::PUSH_CONST:
        stack[sp++] = constants[ins.a];
        break;
      case OpCode::LOAD:
        load(stack[sp], ins.a, env);
        sp++;
        break;
      case OpCode::UNARY:
        applyUnary(ins.op, stack[sp - 1]);
        break;
      case OpCode::BINARY:
        if (!applyArithmeticFast(ins.op, stack[sp - 2], stack[sp - 1])) {
          applyBinary(ins.op, stack[sp - 2], stack[sp - 1]);
        }
        sp--;
        break;
      case OpCode::COMPARE_STEP:
        if (!compareFast(ins.op, stack[sp - 2], stack[sp - 1], enums)) {
          setDouble(stack[sp - 2], 0.0);
          sp--;
          pc = ins.a;  // the rest of the chain is not evaluated
          continue;
        }
        std::swap(stack[sp - 2], stack[sp - 1]);  // the right operand is the next left
        sp--;
        break;
      case OpCode::COMPARE_LAST: {
        const bool holds = compareFast(ins.op, stack[sp - 2], stack[sp - 1], enums);
        setDouble(stack[sp - 2], holds ? 1.0 : 0.0);
        sp--;
        break;
      }
      case OpCode::JUMP_IF_FALSE:
        sp--;
        if (!ternaryCondition(stack[sp])) {
          pc = ins.a;
          continue;
        }
        break;
      case OpCode::JUMP:
        pc = ins.a;
        continue;
      case OpCode::ASSIGN_CHECK:
        if (ins.op != Op::ASSIGN_CREATE &&
            entryFor(slots_[ins.a], ins.a, env.vars.get()) == nullptr) {
          failMissingEntry(program_->names[ins.a]);
        }
        break;
      case OpCode::ASSIGN:
        assign(stack[sp - 1], ins.op, ins.a, env);
        break;
      case OpCode::FAIL_NOT_ENTRY:
        throw RuntimeError("Assignment left operand not a blackboard entry");
      case OpCode::POP:
        last = --sp;  // the value stays in its slot; the last one is returned
        break;
    }
    pc++;
  }
  return stack[last];
}

void Evaluator::runStatements(Ast::Environment& env, size_t count, Any* result) {
  bindEnvironment(env);
  const auto& statements = program_->statements;
  for (size_t i = 0; i < count; i++) {
    const Statement& statement = statements[i];
    Any* const value_wanted = (i + 1 == count) ? result : nullptr;
    // A bare name's value is the entry's Any itself: the general code copies it.
    if (!statement.fast.empty() && !statement.bare_name) {
      FastValue value{};
      if (executeFast(statement, env, value, value_wanted) == FastOutcome::DONE) {
        if (value_wanted != nullptr && !isFastAssignment(statement)) {
          *value_wanted = Any(value.number);
        }
        continue;
      }
    }
    if (value_wanted != nullptr) {
      *value_wanted = execute(env, statement);
    } else {
      execute(env, statement);
    }
  }
}

Any Evaluator::run(Ast::Environment& env) {
  try {
    Any result;
    runStatements(env, program_->statements.size(), &result);
    return result;
  } catch (const std::exception& err) {
    throw RuntimeError("Error in script [", program_->source, "]\n", err.what());
  }
}

void Evaluator::runForEffectsGeneral(Ast::Environment& env) {
  try {
    runStatements(env, program_->statements.size(), nullptr);
  } catch (const std::exception& err) {
    throw RuntimeError("Error in script [", program_->source, "]\n", err.what());
  }
}

bool Evaluator::truthGeneral(Ast::Environment& env) {
  Any value;  // cast outside the try: a cast error is not a script error
  try {
    const auto& statements = program_->statements;
    if (!statements.empty()) {
      runStatements(env, statements.size() - 1, nullptr);  // all but the last
      const Statement& statement = statements.back();
      FastValue result{};
      if (statement.fast.empty() ||
          executeFast(statement, env, result, &value) != FastOutcome::DONE) {
        value = execute(env, statement);
      } else if (!isFastAssignment(statement)) {
        // Any(double) -> bool accepts every value; an integer only 0 and 1
        // (any other is left to the general code, for its error message).
        if (!result.integral) {
          return result.number != 0;
        }
        if (result.number == 0 || result.number == 1) {
          return result.number == 1;
        }
        value = execute(env, statement);
      }
      // else: the assignment's value is in `value`, cast below
    }
  } catch (const std::exception& err) {
    throw RuntimeError("Error in script [", program_->source, "]\n", err.what());
  }
  return value.cast<bool>();
}

}  // namespace BT::script
