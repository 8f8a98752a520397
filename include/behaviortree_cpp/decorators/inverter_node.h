// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// Inverter: SUCCESS <-> FAILURE; RUNNING and SKIPPED pass through.
/// A completed child is reset.
class InverterNode : public DecoratorNode {
 public:
  explicit InverterNode(const std::string& name);
  ~InverterNode() override = default;

 private:
  NodeStatus tick() override;
};

}  // namespace BT
