// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <cstdint>
#include <memory>

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// SkipUnlessUpdated / WaitValueUpdate: ticks the child only when the entry
/// named by `entry` was written since the last check; otherwise returns
/// `if_not_updated` (SKIPPED or RUNNING). A running child is ticked without check.
class EntryUpdatedDecorator : public DecoratorNode {
 public:
  EntryUpdatedDecorator(const std::string& name, const NodeConfig& config,
                        NodeStatus if_not_updated);
  ~EntryUpdatedDecorator() override = default;

  static PortsList providedPorts();

  void halt() override;

 private:
  NodeStatus tick() override;

  uint64_t sequence_id_ = 0;
  std::string entry_key_;
  std::shared_ptr<Blackboard::Entry> entry_;  // resolved on first check
  bool still_executing_child_ = false;
  NodeStatus if_not_updated_;
};

}  // namespace BT
