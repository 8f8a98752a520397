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
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  InverterNode(const std::string& name, const NodeConfig& config, detail::FactoryBuilt);
  ~InverterNode() override = default;

 private:
  NodeStatus tick() override;
};

}  // namespace BT
