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

/// `script(env)` for a caller that ignores the value.
inline void runForEffects(const ScriptFunction& script, Ast::Environment& env) {
  if (const auto* compiled = script.target<CompiledScript>()) {
    compiled->evaluator().runForEffects(env);
  } else {
    script(env);
  }
}

/// `script(env).cast<bool>()`, straight to the evaluator for a script
/// compiled here.
inline bool truthOf(const ScriptFunction& script, Ast::Environment& env) {
  if (const auto* compiled = script.target<CompiledScript>()) {
    return compiled->evaluator().truth(env);
  }
  return script(env).cast<bool>();
}

}  // namespace BT::script
