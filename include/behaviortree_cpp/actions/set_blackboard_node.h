// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// Writes `value` (a literal or "{src}") into the entry named by
/// `output_key`: SUCCESS; FAILURE when the value is empty. Text written into
/// a typed entry is converted with the entry's converter.
class SetBlackboardNode : public SyncActionNode {
 public:
  SetBlackboardNode(const std::string& name, const NodeConfig& config);

  static PortsList providedPorts();

 private:
  NodeStatus tick() override;
  // Kept across ticks, so that long keys reuse their capacity.
  std::string output_key_;
  std::string source_key_;
};

}  // namespace BT
