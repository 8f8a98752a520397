// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// Sequence / AsyncSequence: ticks the children in order, not re-ticking the
/// ones that already succeeded during this activation.
///
/// | child result | Sequence returns | remembers / resets |
/// |---|---|---|
/// | RUNNING | RUNNING | same child next tick |
/// | FAILURE | FAILURE | resets all children, index 0 |
/// | SUCCESS | next child (AsyncSequence: RUNNING + wake-up if it completed within this tick and more remain) | index+1 |
/// | SKIPPED | next child | index+1 |
/// | all done | SUCCESS, or SKIPPED when every child was skipped | resets all children |
class SequenceNode : public ControlNode {
 public:
  explicit SequenceNode(const std::string& name, bool make_async = false);
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  SequenceNode(const std::string& name, const NodeConfig& config, detail::FactoryBuilt,
               bool make_async = false);
  ~SequenceNode() override = default;

  void halt() override;

 private:
  NodeStatus tick() override;

  size_t current_child_idx_ = 0;
  size_t skipped_count_ = 0;
  bool asynch_ = false;
};

}  // namespace BT
