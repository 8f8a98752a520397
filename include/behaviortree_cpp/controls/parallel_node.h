// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <vector>

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// Parallel: ticks every not-yet-completed child on each tick (one thread).
/// Succeeds when `success_count` children succeeded, fails when
/// `failure_count` failed or success became impossible. Negative thresholds
/// count from the number of children (-1 = all).
///
/// | event | returns | resets |
/// |---|---|---|
/// | successes reach S (or, with S<0, successes+skipped reach S) | SUCCESS | all children |
/// | failures reach F, or N - failures < S | FAILURE | all children |
/// | otherwise | RUNNING (SKIPPED when all children were skipped) | – |
class ParallelNode : public ControlNode {
 public:
  ParallelNode(const std::string& name, const NodeConfig& config);
  /// Does not read ports: set the thresholds by hand.
  explicit ParallelNode(const std::string& name);
  ~ParallelNode() override = default;

  static PortsList providedPorts();

  /// Effective thresholds (negative values resolved against the children count).
  size_t successThreshold() const;
  size_t failureThreshold() const;
  void setSuccessThreshold(int threshold) { success_threshold_ = threshold; }
  void setFailureThreshold(int threshold) { failure_threshold_ = threshold; }

  void halt() override;

 private:
  NodeStatus tick() override;
  void clear();
  NodeStatus tickWithDegenerateThresholds(size_t success_needed, size_t failure_allowed);

  int success_threshold_ = -1;
  int failure_threshold_ = 1;
  bool read_parameter_from_ports_ = false;
  std::vector<uint8_t> completed_;  // one flag per child, sized on first tick
  size_t success_count_ = 0;
  size_t failure_count_ = 0;
};

}  // namespace BT
