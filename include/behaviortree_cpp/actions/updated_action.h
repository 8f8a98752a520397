// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <cstdint>
#include <memory>

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// WasEntryUpdated: SUCCESS if the entry named by `entry` was written since
/// this node's previous tick, FAILURE otherwise (also when missing).
class EntryUpdatedAction : public SyncActionNode {
 public:
  EntryUpdatedAction(const std::string& name, const NodeConfig& config);

  static PortsList providedPorts();

 private:
  NodeStatus tick() override;

  uint64_t sequence_id_ = 0;
  std::string entry_key_;
};

}  // namespace BT
