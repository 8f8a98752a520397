// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// IfThenElse: 2 or 3 children. Child 0 is the condition, evaluated once per
/// activation; child 1 runs on SUCCESS, child 2 (or FAILURE) otherwise.
///
/// | event | returns | resets |
/// |---|---|---|
/// | condition RUNNING | RUNNING | – |
/// | condition SKIPPED | throws LogicError naming the node | – |
/// | branch RUNNING | RUNNING | – |
/// | branch completed / skipped | the branch's result | all children |
/// | condition FAILURE, 2 children | FAILURE | all children |
class IfThenElseNode : public ControlNode {
 public:
  explicit IfThenElseNode(const std::string& name);
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  IfThenElseNode(const std::string& name, const NodeConfig& config, detail::FactoryBuilt);
  ~IfThenElseNode() override = default;

  void halt() override;

 private:
  NodeStatus tick() override;

  size_t child_idx_ = 0;
};

}  // namespace BT
