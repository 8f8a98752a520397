// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <vector>

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// ParallelAll: ticks every child until all completed; fails when at least
/// `max_failures` of them failed (note: "at least", so 0 always fails).
///
/// | event | returns | resets |
/// |---|---|---|
/// | every child skipped | SKIPPED | – |
/// | every child completed or skipped | FAILURE if failures >= max_failures, else SUCCESS | all children |
/// | otherwise | RUNNING | – |
class ParallelAllNode : public ControlNode {
 public:
  ParallelAllNode(const std::string& name, const NodeConfig& config);
  ~ParallelAllNode() override = default;

  static PortsList providedPorts();

  size_t failureThreshold() const;
  void setFailureThreshold(int threshold) { failure_threshold_ = threshold; }

  void halt() override;

 private:
  NodeStatus tick() override;

  int failure_threshold_ = 1;
  std::vector<uint8_t> completed_;
  size_t completed_count_ = 0;
  size_t failure_count_ = 0;
};

}  // namespace BT
