// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "node/instantiation.h"

#include "node/inline_tick.h"
#include "script/script_errors.h"
#include "util/interned_names.h"

namespace BT::detail {

namespace {
// The `_failureIf` ... `_post` attributes are compiled once, here.
void installConditionScripts(TreeNode& node, const NodeConfig& config) {
  const auto compile = [](const std::string& script) {
    auto executor = compileScript(script);
    if (!executor) {
      throw LogicError(scriptErrorText(script, executor.error()));
    }
    return std::move(executor.value());
  };
  for (const auto& [cond, script] : config.pre_conditions) {
    node.installConditionScript(true, size_t(cond), compile(script));
  }
  for (const auto& [cond, script] : config.post_conditions) {
    node.installConditionScript(false, size_t(cond), compile(script));
  }
  node.refreshTickFlags();
}
}  // namespace

void finishInstantiation(const std::unique_ptr<TreeNode>& node, const std::string& ID,
                         const std::shared_ptr<ScriptingEnumsRegistry>& enums,
                         const NodeConfig& conditions) {
  if (!node) {
    throw RuntimeError("The builder of node type [", ID, "] returned no node");
  }
  if (*node->registration_ID_ != ID) {  // built-in constructors set their own
    node->registration_ID_ = &internName(ID);
  }
  // (The node is not shared yet: no other thread reads its config.)
  if (node->configEnums() != enums) {
    node->config().enums = enums;  // makes the NodeConfig of a node without one
  }
  InlineTick::classify(*node);
  if (!conditions.pre_conditions.empty() || !conditions.post_conditions.empty()) {
    installConditionScripts(*node, conditions);
  }
}

}  // namespace BT::detail
