// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// Fallback / AsyncFallback: tries the children in order until one succeeds.
///
/// | child result | returns | remembers / resets |
/// |---|---|---|
/// | RUNNING | RUNNING | same child next tick |
/// | SUCCESS | SUCCESS | resets all children, index 0 |
/// | FAILURE | next child (AsyncFallback: RUNNING + wake-up if it completed within this tick and more remain) | index+1 |
/// | SKIPPED | next child | index+1 |
/// | all done | FAILURE, or SKIPPED when every child was skipped | resets all children |
class FallbackNode : public ControlNode {
 public:
  explicit FallbackNode(const std::string& name, bool make_asynch = false);
  /// The factory's constructor (detail::FactoryBuilt): the node keeps or
  /// takes over `config` instead of having it assigned after construction.
  FallbackNode(const std::string& name, const NodeConfig& config, detail::FactoryBuilt,
               bool make_asynch = false);
  ~FallbackNode() override = default;

  void halt() override;

 private:
  NodeStatus tick() override;

  size_t current_child_idx_ = 0;
  size_t skipped_count_ = 0;
  bool asynch_ = false;
};

}  // namespace BT
