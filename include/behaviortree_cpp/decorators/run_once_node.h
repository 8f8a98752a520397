// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// RunOnce: runs the child to completion once in the node's lifetime; then
/// returns SKIPPED (then_skip=true) or the remembered result.
class RunOnceNode : public DecoratorNode {
 public:
  RunOnceNode(const std::string& name, const NodeConfig& config);
  ~RunOnceNode() override = default;

  static PortsList providedPorts();

 private:
  NodeStatus tick() override;

  bool already_ticked_ = false;
  NodeStatus returned_status_ = NodeStatus::IDLE;
};

}  // namespace BT
