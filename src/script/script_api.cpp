// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// ValidateScript, ParseScript, ParseScriptAndExecute.
#include "behaviortree_cpp/scripting/script_parser.hpp"

#include <algorithm>
#include <iterator>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "script/compiled_script.h"
#include "script/script_errors.h"
#include "util/utf8.h"

namespace BT {

using script::CompiledScript;

namespace script {
void runForEffectsLookingUp(const ScriptFunction& script, Ast::Environment& env) {
  if (const auto* compiled = script.target<CompiledScript>()) {
    compiled->evaluator().runForEffects(env);
  } else {
    script(env);
  }
}

bool truthOfLookingUp(const ScriptFunction& script, Ast::Environment& env) {
  if (const auto* compiled = script.target<CompiledScript>()) {
    return compiled->evaluator().truth(env);
  }
  return script(env).cast<bool>();
}
}  // namespace script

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

namespace {
// Longer lines are shown as a window around the error's column, and longer
// scripts quoted by their start: a generated script may be megabytes long.
// Counted in characters, cut between them: a script's strings may hold any
// UTF-8 text, and a message must not end inside a character.
constexpr size_t kShownLine = 160;
constexpr size_t kShownAround = 60;
constexpr size_t kQuotedScript = 200;

// The offset of the character after the one at `at`: a well-formed UTF-8
// sequence is one character, any other byte one of its own (a script may
// hold bytes that are no UTF-8; each then counts, so the limits still hold).
size_t nextCharacter(std::string_view text, size_t at) {
  if (static_cast<unsigned char>(text[at]) < 0x80) {
    return at + 1;
  }
  const size_t length = utf8SequenceLength(text, at);
  return at + (length > 0 ? length : 1);
}

size_t countCharacters(std::string_view text) {
  size_t count = 0;
  for (size_t at = 0; at < text.size(); at = nextCharacter(text, at)) {
    count++;
  }
  return count;
}

// The offset `count` characters after `at` (or the end).
size_t charactersAfter(std::string_view text, size_t at, size_t count) {
  for (; at < text.size() && count > 0; count--) {
    at = nextCharacter(text, at);
  }
  return std::min(at, text.size());
}
}  // namespace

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
  // A position inside a character (a byte the lexer quoted) points at it.
  size_t character_start = line_start;
  size_t column = 0;  // characters from line_start to position
  while (character_start < position) {
    const size_t next = nextCharacter(script, character_start);
    if (next > position) {
      break;
    }
    character_start = next;
    column++;
  }
  position = character_start;
  std::string_view prefix;
  std::string_view suffix;
  if (countCharacters(script.substr(line_start, line_end - line_start)) > kShownLine) {
    if (column > kShownAround) {
      line_start = charactersAfter(script, line_start, column - kShownAround);
      prefix = "...";
    }
    if (countCharacters(script.substr(position, line_end - position)) > kShownAround) {
      line_end = charactersAfter(script, position, kShownAround);
      suffix = "...";
    }
  }
  std::string out(message);
  out += "\n    ";
  out += prefix;
  out += script.substr(line_start, line_end - line_start);
  out += suffix;
  out += "\n    ";
  // One pad per character before the caret; a tab stays a tab, so that the
  // caret lines up under it wherever the terminal's tab stops are.
  out.append(prefix.size(), ' ');
  for (size_t at = line_start; at < position; at = nextCharacter(script, at)) {
    out += script[at] == '\t' ? '\t' : ' ';
  }
  out += '^';
  return out;
}

std::string scriptErrorText(std::string_view script, std::string_view error) {
  const size_t characters = countCharacters(script);
  if (characters <= kQuotedScript) {
    return StrCat("Error in the script \"", script, "\"\n", error);
  }
  return StrCat("Error in the script \"",
                script.substr(0, charactersAfter(script, 0, kQuotedScript)), "...\" (",
                std::to_string(characters), " characters)\n", error);
}

namespace {
// Trees repeat the same few scripts ("_skipIf", "x := x + 1", ...) on many
// nodes: each distinct text is parsed once while some node still uses its
// program (a Program is immutable; every node gets its own Evaluator).
class ProgramCache {
 public:
  std::shared_ptr<const script::Program> find(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = programs_.find(text);
    return it != programs_.end() ? it->second.lock() : nullptr;
  }
  void add(const std::string& text, const std::shared_ptr<const script::Program>& program) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (programs_.size() >= next_prune_) {
      for (auto it = programs_.begin(); it != programs_.end();) {
        it = it->second.expired() ? programs_.erase(it) : std::next(it);
      }
      next_prune_ = std::max<size_t>(64, 2 * programs_.size());
    }
    programs_[text] = program;
  }

 private:
  std::mutex mutex_;
  std::unordered_map<std::string, std::weak_ptr<const script::Program>> programs_;
  size_t next_prune_ = 64;
};

ProgramCache& programCache() {
  static ProgramCache* cache = new ProgramCache();  // never destroyed: used by static trees
  return *cache;
}
}  // namespace

Expected<ScriptFunction> compileScript(const std::string& script) {
  // (Programs compiled without fast forms, for a test, are not shared.)
  const bool cached = script::fastFormsEnabled();
  if (auto program = cached ? programCache().find(script) : nullptr) {
    return ScriptFunction(CompiledScript(std::move(program)));
  }
  std::vector<script::ExprPtr> statements;
  script::ParseError error;
  if (!script::parseScript(script, statements, error)) {
    return nonstd::make_unexpected(describeScriptError(script, error.message, error.position));
  }
  auto program = script::compile(script, statements);
  if (cached) {
    programCache().add(script, program);
  }
  return ScriptFunction(CompiledScript(std::move(program)));
}

}  // namespace detail

}  // namespace BT
