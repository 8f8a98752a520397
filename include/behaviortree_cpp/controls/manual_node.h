// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>

#include "behaviortree_cpp/control_node.h"
#include "behaviortree_cpp/exceptions.h"

namespace BT {

/// ManualSelectorNode: 4.x's interactive selector, which asks on a terminal
/// (ncurses) which child to tick. Canopy does not provide it (docs/compat.md:
/// out of the core's scope, 03 §6); the header exists so that a program
/// including it, as 4.x installs it, still compiles. Creating one throws
/// RuntimeError saying so, where 4.x built without ncurses failed to link.
class ManualSelectorNode : public ControlNode {
 public:
  ManualSelectorNode(const std::string& name, const NodeConfig& config)
      : ControlNode(name, config) {
    throw RuntimeError("ManualSelectorNode [", name,
                       "]: not provided by Canopy (an interactive terminal selector; "
                       "see docs/compat.md)");
  }

  /// 4.x's port: select again the child chosen last time, without asking.
  static constexpr const char* REPEAT_LAST_SELECTION = "repeat_last_selection";

  static PortsList providedPorts() {
    return {InputPort<bool>(REPEAT_LAST_SELECTION, false,
                            "If true, tick again the child selected last time")};
  }

 private:
  NodeStatus tick() override { return NodeStatus::FAILURE; }  // never constructed
};

}  // namespace BT
