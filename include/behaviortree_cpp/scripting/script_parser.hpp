// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Public entry points of the scripting language (chapter 10 of the spec).
// Scripts are compiled once into a flat program whose blackboard names are
// resolved to entries on first use; see docs/scripting.md.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <unordered_map>

#include "behaviortree_cpp/basic_types.h"

namespace BT {

class Blackboard;

using EnumsTable = std::unordered_map<std::string, int>;
using EnumsTablePtr = std::shared_ptr<EnumsTable>;

namespace Ast {
/// What a script runs against: a blackboard and (optionally) an enum table.
struct Environment {
  std::shared_ptr<Blackboard> vars;
  EnumsTablePtr enums;
};
}  // namespace Ast

/// A compiled script. Calling it evaluates the script; run-time errors throw
/// RuntimeError("Error in script [<text>]\n<reason>").
using ScriptFunction = std::function<Any(Ast::Environment& env)>;

/// Parses `script` without running it; the error text when it is invalid.
/// Never throws. Thread-safe.
Result ValidateScript(const std::string& script);

/// Compiles `script`. The error text (e.g. "Invalid token '%' at position 3")
/// when it is invalid. Never throws. Thread-safe.
Expected<ScriptFunction> ParseScript(const std::string& script);

/// Compiles and runs `script`; parse and run-time errors are returned as text.
Expected<Any> ParseScriptAndExecute(Ast::Environment& env, const std::string& script);

}  // namespace BT
