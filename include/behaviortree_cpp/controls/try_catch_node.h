// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include "behaviortree_cpp/control_node.h"

namespace BT {

/// TryCatch: children 0..N-2 run like a Sequence (the try block); when one
/// fails, the last child (catch) runs and the node returns FAILURE.
///
/// | event | returns | resets |
/// |---|---|---|
/// | try child RUNNING | RUNNING | – |
/// | try child FAILURE | catch runs in the same tick: RUNNING, else FAILURE | all children |
/// | try block done | SUCCESS (SKIPPED if all skipped) | all children |
/// | halted while the try block runs, catch_on_halt=true | catch ticked once | all |
class TryCatchNode : public ControlNode {
 public:
  TryCatchNode(const std::string& name, const NodeConfig& config);
  ~TryCatchNode() override = default;

  static PortsList providedPorts();

  void halt() override;

 private:
  NodeStatus tick() override;

  size_t current_child_idx_ = 0;
  size_t skipped_count_ = 0;
  bool in_catch_ = false;
};

}  // namespace BT
