// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <cstdint>

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// Returns RUNNING for `msec` milliseconds of the tree clock, then SUCCESS.
/// The wait is a timer of the tree's timer queue; it wakes the tick loop.
class SleepNode : public StatefulActionNode {
 public:
  SleepNode(const std::string& name, const NodeConfig& config);
  ~SleepNode() override;

  static PortsList providedPorts();

  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

 private:
  void cancelTimer();
  /// Arms the timer of a new sleep of `msec`.
  void startTimer(unsigned msec);

  std::atomic<bool> timer_waiting_{false};
  detail::NodeTimer timer_;
};

}  // namespace BT
