// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The callable a ScriptFunction holds for a script compiled here. Code that
// runs scripts on the tick path (pre-conditions, ScriptCondition) looks it up
// in the std::function and calls the evaluator directly.
#pragma once

#include <memory>

#include "script/program.h"

namespace BT::script {

class CompiledScript {
 public:
  explicit CompiledScript(std::shared_ptr<const Program> program)
      : evaluator_(std::make_unique<Evaluator>(std::move(program))) {}
  // A copy gets its own evaluator (its own stack and name cache), sharing
  // the compiled program.
  CompiledScript(const CompiledScript& other)
      : evaluator_(std::make_unique<Evaluator>(other.evaluator_->programPtr())) {}
  CompiledScript(CompiledScript&&) noexcept = default;

  Any operator()(Ast::Environment& env) const { return evaluator_->run(env); }
  Evaluator& evaluator() const { return *evaluator_; }

 private:
  std::unique_ptr<Evaluator> evaluator_;
};

/// The two functions below for a caller that did not keep the
/// CompiledScript: looked up in the std::function (script_api.cpp).
void runForEffectsLookingUp(const ScriptFunction& script, Ast::Environment& env);
bool truthOfLookingUp(const ScriptFunction& script, Ast::Environment& env);

/// `script(env)` for a caller that ignores the value. `known` is what
/// `script` holds when the caller kept it, or null.
inline void runForEffects(const CompiledScript* known, const ScriptFunction& script,
                          Ast::Environment& env) {
  if (known != nullptr) {
    known->evaluator().runForEffects(env);
  } else {
    runForEffectsLookingUp(script, env);
  }
}

/// `script(env).cast<bool>()`, straight to the evaluator for a script
/// compiled here. `known` as for runForEffects().
inline bool truthOf(const CompiledScript* known, const ScriptFunction& script,
                    Ast::Environment& env) {
  return known != nullptr ? known->evaluator().truth(env) : truthOfLookingUp(script, env);
}

}  // namespace BT::script
