// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// Repeat: runs the child `num_cycles` times (-1 = forever) while it succeeds.
///
/// | child result | returns | remembers |
/// |---|---|---|
/// | SUCCESS, more cycles, child completed within this tick | RUNNING + wake-up | count+1 |
/// | SUCCESS, more cycles, child had been RUNNING | loops in the same tick | count+1 |
/// | SUCCESS, last cycle | SUCCESS | count 0 |
/// | FAILURE | FAILURE | count 0 |
/// | RUNNING | RUNNING | – |
/// | SKIPPED | SKIPPED | count kept |
class RepeatNode : public DecoratorNode {
 public:
  /// Does not read ports.
  RepeatNode(const std::string& name, int NTries);
  RepeatNode(const std::string& name, const NodeConfig& config);
  ~RepeatNode() override = default;

  static PortsList providedPorts();

  void halt() override;

 private:
  NodeStatus tick() override;

  int num_cycles_ = 0;
  int repeat_count_ = 0;
  bool read_parameter_from_ports_ = false;
};

}  // namespace BT
