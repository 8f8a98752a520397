// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// Precondition: evaluates `if` when the child is about to start; true ticks
/// the child, false returns `else` (default FAILURE) without ticking it.
///
/// | event | returns |
/// |---|---|
/// | child not running, `if` false | `else` |
/// | child not running, `if` true, or child running | the child's result |
/// | child completed | its result; the condition is checked again next time |
class PreconditionNode : public DecoratorNode {
 public:
  PreconditionNode(const std::string& name, const NodeConfig& config);
  ~PreconditionNode() override = default;

  static PortsList providedPorts();

  /// Also forgets that the child was running (4.x kept it across halts).
  void halt() override;

 private:
  NodeStatus tick() override;
  void loadExecutor();

  std::string script_;
  ScriptFunction executor_;
  bool children_running_ = false;
};

}  // namespace BT
