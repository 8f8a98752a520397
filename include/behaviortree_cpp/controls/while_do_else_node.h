// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// WhileDoElse: reactive IfThenElse; the condition (child 0) is ticked on
/// every tick and a change halts the branch that was running.
///
/// | condition | returns | resets |
/// |---|---|---|
/// | RUNNING | RUNNING | – |
/// | SKIPPED | SKIPPED | all children |
/// | SUCCESS | child 1's result | child 2; all when completed |
/// | FAILURE | child 2's result (FAILURE with 2 children) | child 1; all when completed |
class WhileDoElseNode : public ControlNode {
 public:
  explicit WhileDoElseNode(const std::string& name);
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  WhileDoElseNode(const std::string& name, const NodeConfig& config, detail::FactoryBuilt);
  ~WhileDoElseNode() override = default;

  void halt() override;

 private:
  NodeStatus tick() override;
};

}  // namespace BT
