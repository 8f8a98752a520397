// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>

#include "behaviortree_cpp/condition_node.h"

namespace BT {

namespace script {
class CompiledScript;
}

/// ScriptCondition: SUCCESS if the script in `code` evaluates to true, else
/// FAILURE. A value that is not a boolean (e.g. the int 5) throws.
class ScriptCondition : public ConditionNode {
 public:
  ScriptCondition(const std::string& name, const NodeConfig& config);

  static PortsList providedPorts();

 private:
  NodeStatus tick() override;
  void loadExecutor();

  std::string script_;
  ScriptFunction executor_;
  // What executor_ holds (set with it): called directly, not through
  // std::function.
  const script::CompiledScript* compiled_ = nullptr;
  bool code_is_pointer_ = false;  // "{key}": re-read on every tick
  Ast::Environment env_;          // built once, not per tick
};

}  // namespace BT
