// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <cstdint>

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// Timeout: FAILURE (and the child halted) if the child is still RUNNING
/// after `msec` milliseconds of the tree clock; otherwise the child's
/// result. msec = 0 means no limit. A class, not a template, as in 4.x
/// (3.x's TimeoutNode<> had clock parameters; time always comes from the
/// tree's clock). When the time limit expires the timer only raises a flag
/// and wakes the tree; the child is halted on the next tick, from the tick
/// thread.
class TimeoutNode : public DecoratorNode {
 public:
  TimeoutNode(const std::string& name, unsigned milliseconds);
  TimeoutNode(const std::string& name, const NodeConfig& config);
  ~TimeoutNode() override;

  static PortsList providedPorts();

  void halt() override;

 private:
  NodeStatus tick() override;
  void cancelTimer();
  /// Arms the timer of a new run (the flags of the run reset).
  void startTimeout();

  unsigned msec_ = 0;
  bool read_parameter_from_ports_ = false;
  bool timeout_started_ = false;
  bool child_ticked_ = false;  // in this run: only then does an expiry count
  std::atomic<bool> timeout_expired_{false};
  detail::NodeTimer timer_;
};

}  // namespace BT
