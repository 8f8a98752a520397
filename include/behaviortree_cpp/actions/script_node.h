// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>

#include "behaviortree_cpp/action_node.h"

namespace BT {

namespace script {
class CompiledScript;
}

/// Script: runs the script in `code` and returns SUCCESS. The script is
/// compiled when the node is built (a syntax error fails tree creation) and
/// again only if the text of `code` changes.
class ScriptNode : public SyncActionNode {
 public:
  ScriptNode(const std::string& name, const NodeConfig& config);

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
