// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Script and ScriptCondition. A literal `code` is compiled once, when the
// node is built; a "{key}" code is re-read each tick and recompiled only
// when its text changes.
#include "behaviortree_cpp/actions/script_condition.h"
#include "behaviortree_cpp/actions/script_node.h"
#include "script/compiled_script.h"
#include "script/script_errors.h"
#include "node/building_node.h"

namespace BT {

namespace {
void compile(const TreeNode& node, const char* node_kind, std::string& cached_text,
             ScriptFunction& executor, const script::CompiledScript*& compiled) {
  std::string script;
  // With getInput's reason: an entry that is not there, or is not text, or
  // no memory for the copy (reported as a missing port alone before).
  if (const auto read = node.getInput("code", script); !read) {
    throw RuntimeError("Missing port [code] in ", node_kind, ": ", read.error());
  }
  if (executor && script == cached_text) {
    return;
  }
  auto parsed = detail::compileScript(script);
  if (!parsed) {
    throw RuntimeError(detail::scriptErrorText(script, parsed.error()));
  }
  executor = std::move(parsed.value());
  compiled = executor.target<script::CompiledScript>();
  cached_text = std::move(script);
}

bool codeIsPointer(const TreeNode& node) {
  StringView code;
  return detail::NodeConfigAccess::portText(node, "code", true, code) &&
         TreeNode::isBlackboardPointer(code);
}

// The environment follows the node's configuration. A node that never made a
// NodeConfig reads its subtree's shared fields, which are fixed once the tree
// is built, so after the first tick only a node whose config() was made
// (where a subclass or a user may assign a new blackboard) compares them.
__attribute__((noinline)) void refreshSlow(Ast::Environment& env, const TreeNode& node) {
  const auto current = detail::NodeConfigAccess::environment(node);
  if (env.vars != current.blackboard) {
    env.vars = current.blackboard;
  }
  if (env.enums != current.enums) {
    env.enums = current.enums;
  }
}

inline __attribute__((always_inline)) void refresh(Ast::Environment& env,
                                                   const TreeNode& node) {
  if (__builtin_expect(!env.vars || detail::NodeConfigAccess::madeConfig(node), 0)) {
    refreshSlow(env, node);
  }
}
}  // namespace

ScriptNode::ScriptNode(const std::string& name, const NodeConfig& config)
    : SyncActionNode(name, config) {
  setRegistrationID("ScriptNode");
  code_is_pointer_ = codeIsPointer(*this);
  loadExecutor();
}

PortsList ScriptNode::providedPorts() {
  return {InputPort<std::string>("code", "Piece of code that can be parsed")};
}

void ScriptNode::loadExecutor() { compile(*this, "Script", script_, executor_, compiled_); }

NodeStatus ScriptNode::tick() {
  if (code_is_pointer_) {
    loadExecutor();
  }
  refresh(env_, *this);
  compiled_->evaluator().runForEffects(env_);
  return NodeStatus::SUCCESS;
}

ScriptCondition::ScriptCondition(const std::string& name, const NodeConfig& config)
    : ConditionNode(name, config) {
  setRegistrationID("ScriptCondition");
  code_is_pointer_ = codeIsPointer(*this);
  loadExecutor();
}

PortsList ScriptCondition::providedPorts() {
  return {InputPort("code", "Piece of code that can be parsed. Must return false or true")};
}

void ScriptCondition::loadExecutor() { compile(*this, "ScriptCondition", script_, executor_, compiled_); }

NodeStatus ScriptCondition::tick() {
  if (code_is_pointer_) {
    loadExecutor();
  }
  refresh(env_, *this);
  return compiled_->evaluator().truth(env_) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace BT
