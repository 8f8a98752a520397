// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// SequenceWithMemory: like Sequence, but a failure keeps the index, so the
/// next activation resumes from the failed child; a halt keeps it too.
///
/// | child result | returns | remembers / resets |
/// |---|---|---|
/// | RUNNING | RUNNING | same child next tick |
/// | FAILURE | FAILURE | resets children from the failed one; index kept |
/// | SUCCESS | RUNNING + wake-up if it completed within this tick and more remain, else next child | index+1 |
/// | SKIPPED | next child | index+1 |
/// | all done | SUCCESS (SKIPPED if all skipped) | resets all, index 0 |
class SequenceWithMemory : public ControlNode {
 public:
  explicit SequenceWithMemory(const std::string& name);
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  SequenceWithMemory(const std::string& name, const NodeConfig& config, detail::FactoryBuilt);
  ~SequenceWithMemory() override = default;

  void halt() override;

 private:
  NodeStatus tick() override;

  size_t current_child_idx_ = 0;
  size_t skipped_count_ = 0;
};

}  // namespace BT
