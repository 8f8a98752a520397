// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The stateless decorators: Inverter, ForceSuccess, ForceFailure,
// KeepRunningUntilFailure.
#include "behaviortree_cpp/decorators/force_failure_node.h"
#include "behaviortree_cpp/decorators/force_success_node.h"
#include "behaviortree_cpp/decorators/inverter_node.h"
#include "behaviortree_cpp/decorators/keep_running_until_failure_node.h"
#include "nodes/child_status.h"
#include "node/inline_tick.h"

namespace BT {

InverterNode::InverterNode(const std::string& name) : DecoratorNode(name, {}) {
  setRegistrationID("Inverter");
}

InverterNode::InverterNode(const std::string& name, const NodeConfig& config,
                   detail::FactoryBuilt)
    : DecoratorNode(name, config) {
  setRegistrationID("Inverter");
}

NodeStatus InverterNode::tick() {
  setStatus(NodeStatus::RUNNING);
  TreeNode& child = tickedChild();
  const NodeStatus child_status = detail::InlineTick::run(child);
  switch (child_status) {
    case NodeStatus::SUCCESS:
      resetCompletedChild(child);
      return NodeStatus::FAILURE;
    case NodeStatus::FAILURE:
      resetCompletedChild(child);
      return NodeStatus::SUCCESS;
    case NodeStatus::RUNNING:
    case NodeStatus::SKIPPED:
      return child_status;
    case NodeStatus::IDLE:
      break;
  }
  detail::throwChildReturnedIdle(*this);
}

ForceSuccessNode::ForceSuccessNode(const std::string& name) : DecoratorNode(name, {}) {
  setRegistrationID("ForceSuccess");
}

ForceSuccessNode::ForceSuccessNode(const std::string& name, const NodeConfig& config,
                   detail::FactoryBuilt)
    : DecoratorNode(name, config) {
  setRegistrationID("ForceSuccess");
}

NodeStatus ForceSuccessNode::tick() {
  setStatus(NodeStatus::RUNNING);
  TreeNode& child = tickedChild();
  const NodeStatus child_status = detail::InlineTick::run(child);
  if (isStatusCompleted(child_status)) {
    resetCompletedChild(child);
    return NodeStatus::SUCCESS;
  }
  if (child_status == NodeStatus::IDLE) {
    detail::throwChildReturnedIdle(*this);
  }
  return child_status;
}

ForceFailureNode::ForceFailureNode(const std::string& name) : DecoratorNode(name, {}) {
  setRegistrationID("ForceFailure");
}

ForceFailureNode::ForceFailureNode(const std::string& name, const NodeConfig& config,
                   detail::FactoryBuilt)
    : DecoratorNode(name, config) {
  setRegistrationID("ForceFailure");
}

NodeStatus ForceFailureNode::tick() {
  setStatus(NodeStatus::RUNNING);
  TreeNode& child = tickedChild();
  const NodeStatus child_status = detail::InlineTick::run(child);
  if (isStatusCompleted(child_status)) {
    resetCompletedChild(child);
    return NodeStatus::FAILURE;
  }
  if (child_status == NodeStatus::IDLE) {
    detail::throwChildReturnedIdle(*this);
  }
  return child_status;
}

KeepRunningUntilFailureNode::KeepRunningUntilFailureNode(const std::string& name)
    : DecoratorNode(name, {}) {
  setRegistrationID("KeepRunningUntilFailure");
}

KeepRunningUntilFailureNode::KeepRunningUntilFailureNode(const std::string& name,
                                                         const NodeConfig& config,
                                                         detail::FactoryBuilt)
    : DecoratorNode(name, config) {
  setRegistrationID("KeepRunningUntilFailure");
}

NodeStatus KeepRunningUntilFailureNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = detail::InlineTick::run(tickedChild());
  switch (child_status) {
    case NodeStatus::FAILURE:
      resetChild();
      return NodeStatus::FAILURE;
    case NodeStatus::SUCCESS:
      resetChild();
      return NodeStatus::RUNNING;
    case NodeStatus::RUNNING:
      return NodeStatus::RUNNING;
    case NodeStatus::SKIPPED:
      return status();  // 4.x answers its own status (RUNNING) for a skipped child
    case NodeStatus::IDLE:
      break;
  }
  detail::throwChildReturnedIdle(*this);
}

}  // namespace BT
