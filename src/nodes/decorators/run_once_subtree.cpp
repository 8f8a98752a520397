// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// RunOnce and SubTree, two single-child pass-through decorators.
#include "behaviortree_cpp/decorators/run_once_node.h"
#include "behaviortree_cpp/decorators/subtree_node.h"
#include "node/inline_tick.h"

namespace BT {

RunOnceNode::RunOnceNode(const std::string& name, const NodeConfig& config)
    : DecoratorNode(name, config) {}

PortsList RunOnceNode::providedPorts() {
  return {InputPort<bool>("then_skip", true,
                          "If true, skip after the first execution, otherwise return the "
                          "same NodeStatus returned once by the child.")};
}

NodeStatus RunOnceNode::tick() {
  bool skip = true;
  if (auto const res = getInput<bool>("then_skip")) {
    skip = res.value();
  }
  if (already_ticked_) {
    return skip ? NodeStatus::SKIPPED : returned_status_;
  }
  setStatus(NodeStatus::RUNNING);
  const NodeStatus status = detail::InlineTick::run(tickedChild());
  if (isStatusCompleted(status)) {
    already_ticked_ = true;
    returned_status_ = status;
    resetChild();
  }
  return status;
}

SubTreeNode::SubTreeNode(const std::string& name, const NodeConfig& config)
    : DecoratorNode(name, config) {
  setRegistrationID("SubTree");
}

PortsList SubTreeNode::providedPorts() {
  // "_autoremap" is reserved for ports, so it is declared by hand.
  PortInfo autoremap(PortDirection::INPUT, typeid(bool), GetAnyFromStringFunctor<bool>());
  autoremap.setDefaultValue(false);
  autoremap.setDescription("If true, all the ports with the same name will be remapped");
  return {{"_autoremap", autoremap}};
}

NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::IDLE) {
    setStatus(NodeStatus::RUNNING);
  }
  TreeNode& child = tickedChild();
  const NodeStatus child_status = detail::InlineTick::run(child);
  if (isStatusCompleted(child_status)) {
    resetCompletedChild(child);
  }
  return child_status;
}

}  // namespace BT
