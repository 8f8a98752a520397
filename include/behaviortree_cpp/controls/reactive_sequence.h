// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// ReactiveSequence: re-ticks every child from the first on each tick, so
/// conditions are re-evaluated while a later (asynchronous) child runs.
///
/// | child result | returns | remembers / resets |
/// |---|---|---|
/// | RUNNING | RUNNING | resets every other child (halts a running later one) |
/// | FAILURE | FAILURE | resets all children (halts the running one) |
/// | SUCCESS | next child | – |
/// | SKIPPED | next child | resets that child |
/// | all done | SUCCESS, or SKIPPED when every child was skipped | resets all |
class ReactiveSequence : public ControlNode {
 public:
  explicit ReactiveSequence(const std::string& name) : ControlNode(name, {}) {}
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  ReactiveSequence(const std::string& name, const NodeConfig& config, detail::FactoryBuilt)
      : ControlNode(name, config) {}
  ~ReactiveSequence() override = default;

  /// When true, a RUNNING child at another index than the first one that ran
  /// in this activation throws LogicError. Default false. Process-wide.
  static void EnableException(bool enable);

  void halt() override;

 private:
  NodeStatus tick() override;

  int running_child_ = -1;
};

}  // namespace BT
