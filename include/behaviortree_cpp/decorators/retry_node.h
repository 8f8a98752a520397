// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// RetryUntilSuccessful: re-runs a failing child up to `num_attempts` times
/// (-1 = forever).
///
/// | child result | returns | remembers |
/// |---|---|---|
/// | SUCCESS | SUCCESS | count 0 |
/// | FAILURE, attempts left, child completed within this tick | RUNNING + wake-up | count+1 |
/// | FAILURE, attempts left, child had been RUNNING | retries in the same tick | count+1 |
/// | FAILURE, no attempt left | FAILURE | count 0 |
/// | RUNNING | RUNNING | – |
/// | SKIPPED | SKIPPED | count kept |
class RetryNode : public DecoratorNode {
 public:
  /// Does not read ports.
  RetryNode(const std::string& name, int NTries);
  RetryNode(const std::string& name, const NodeConfig& config);
  ~RetryNode() override = default;

  static PortsList providedPorts();

  void halt() override;

 private:
  NodeStatus tick() override;

  int max_attempts_ = 0;
  int try_count_ = 0;
  bool read_parameter_from_ports_ = false;
};

/// Deprecated misspelling kept for compatibility.
class [[deprecated("RetryUntilSuccesful was a typo and deprecated, use RetryUntilSuccessful "
                   "instead.")]] RetryNodeTypo : public RetryNode {
 public:
  RetryNodeTypo(const std::string& name, const NodeConfig& config) : RetryNode(name, config) {}
};

}  // namespace BT
