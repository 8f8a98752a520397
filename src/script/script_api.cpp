// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// ValidateScript, ParseScript, ParseScriptAndExecute.
#include "behaviortree_cpp/scripting/script_parser.hpp"

#include <algorithm>

#include "script/compiled_script.h"
#include "script/script_errors.h"

namespace BT {

using script::CompiledScript;

Result ValidateScript(const std::string& script) {
  std::vector<script::ExprPtr> statements;
  script::ParseError error;
  if (!script::parseScript(script, statements, error)) {
    return nonstd::make_unexpected(error.message);
  }
  return {};
}

Expected<ScriptFunction> ParseScript(const std::string& script) {
  std::vector<script::ExprPtr> statements;
  script::ParseError error;
  if (!script::parseScript(script, statements, error)) {
    return nonstd::make_unexpected(error.message);
  }
  return ScriptFunction(CompiledScript(script::compile(script, statements)));
}

Expected<Any> ParseScriptAndExecute(Ast::Environment& env, const std::string& script) {
  auto executor = ParseScript(script);
  if (!executor) {
    return nonstd::make_unexpected(executor.error());
  }
  try {
    return executor.value()(env);
  } catch (const RuntimeError& err) {
    return nonstd::make_unexpected(std::string(err.what()));
  }
}

namespace detail {

std::string describeScriptError(std::string_view script, std::string_view message,
                                size_t position) {
  // Show the line of the script that holds `position`, with a caret under it.
  position = std::min(position, script.size());
  size_t line_start = 0;
  if (position > 0) {
    const size_t newline = script.rfind('\n', position - 1);
    line_start = newline == std::string_view::npos ? 0 : newline + 1;
  }
  size_t line_end = script.find('\n', line_start);
  if (line_end == std::string_view::npos) {
    line_end = script.size();
  }
  const size_t column = position >= line_start ? position - line_start : 0;
  std::string out(message);
  out += "\n    ";
  out += script.substr(line_start, line_end - line_start);
  out += "\n    ";
  out += std::string(column, ' ');
  out += '^';
  return out;
}

Expected<ScriptFunction> compileScript(const std::string& script) {
  std::vector<script::ExprPtr> statements;
  script::ParseError error;
  if (!script::parseScript(script, statements, error)) {
    return nonstd::make_unexpected(describeScriptError(script, error.message, error.position));
  }
  return ScriptFunction(CompiledScript(script::compile(script, statements)));
}

}  // namespace detail

}  // namespace BT
