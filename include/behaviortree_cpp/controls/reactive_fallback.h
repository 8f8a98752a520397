// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// ReactiveFallback: re-ticks every child from the first on each tick.
///
/// | child result | returns | remembers / resets |
/// |---|---|---|
/// | RUNNING | RUNNING | resets every other child |
/// | SUCCESS | SUCCESS | resets all children |
/// | FAILURE | next child | – |
/// | SKIPPED | next child | resets that child |
/// | all done | FAILURE, or SKIPPED when every child was skipped | resets all |
class ReactiveFallback : public ControlNode {
 public:
  explicit ReactiveFallback(const std::string& name) : ControlNode(name, {}) {}
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  ReactiveFallback(const std::string& name, const NodeConfig& config, detail::FactoryBuilt)
      : ControlNode(name, config) {}
  ~ReactiveFallback() override = default;

  /// See ReactiveSequence::EnableException. Default false. Process-wide.
  static void EnableException(bool enable);

  void halt() override;

 private:
  NodeStatus tick() override;

  int running_child_ = -1;
};

}  // namespace BT
