// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

namespace detail {
/// The Timeout logic (not a template). When the time limit expires the timer
/// only raises a flag and wakes the tree; the child is halted on the next
/// tick, from the tick thread.
class TimeoutNodeBase : public DecoratorNode {
 public:
  TimeoutNodeBase(const std::string& name, unsigned milliseconds);
  TimeoutNodeBase(const std::string& name, const NodeConfig& config);
  ~TimeoutNodeBase() override;

  static PortsList providedPorts();

  void halt() override;

 private:
  NodeStatus tick() override;
  void cancelTimer();

  unsigned msec_ = 0;
  bool read_parameter_from_ports_ = false;
  bool timeout_started_ = false;
  bool child_ticked_ = false;  // in this run: only then does an expiry count
  std::atomic<bool> timeout_expired_{false};
  uint64_t timer_id_ = 0;
};
}  // namespace detail

/// Timeout: FAILURE (and the child halted) if the child is still RUNNING
/// after `msec` milliseconds of the tree clock; otherwise the child's
/// result. msec = 0 means no limit. The template parameters are kept for
/// source compatibility; time always comes from the tree's clock.
template <typename Clock = std::chrono::steady_clock,
          typename TimeDuration = std::chrono::steady_clock::duration>
class TimeoutNode : public detail::TimeoutNodeBase {
 public:
  // Declared, not inherited: C++17 deduces `TimeoutNode node("t", 20);` (as
  // TimeoutNode<>, 4.x code does it) only from constructors of the class.
  TimeoutNode(const std::string& name, unsigned milliseconds)
      : detail::TimeoutNodeBase(name, milliseconds) {}
  TimeoutNode(const std::string& name, const NodeConfig& config)
      : detail::TimeoutNodeBase(name, config) {}
};

}  // namespace BT
