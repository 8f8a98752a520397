// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <cstdint>

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// Delay: returns RUNNING for `delay_msec` milliseconds (tree clock), then
/// ticks the child and returns its result. The child is not ticked while
/// waiting. A new activation waits again.
class DelayNode : public DecoratorNode {
 public:
  /// Does not read ports.
  DelayNode(const std::string& name, unsigned milliseconds);
  DelayNode(const std::string& name, const NodeConfig& config);
  ~DelayNode() override;

  static PortsList providedPorts();

  void halt() override;

 private:
  NodeStatus tick() override;
  void cancelTimer();
  /// Arms the timer of a new wait.
  void startDelay();

  unsigned msec_ = 0;
  bool read_parameter_from_ports_ = false;
  bool delay_started_ = false;
  std::atomic<bool> delay_complete_{false};
  detail::NodeTimer timer_;
};

}  // namespace BT
