// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/action_node.h"

namespace BT {

ActionNodeBase::ActionNodeBase(const std::string& name, const NodeConfig& config)
    : LeafNode(name, config) {}

SyncActionNode::SyncActionNode(const std::string& name, const NodeConfig& config)
    : ActionNodeBase(name, config) {}

SimpleActionNode::SimpleActionNode(const std::string& name, TickFunctor tick_functor,
                                   const NodeConfig& config)
    : SyncActionNode(name, config), tick_functor_(std::move(tick_functor)) {}

NodeStatus SimpleActionNode::tick() {
  NodeStatus prev = status();
  if (prev == NodeStatus::IDLE) {
    setStatus(NodeStatus::RUNNING);
    prev = NodeStatus::RUNNING;
  }
  const NodeStatus result = tick_functor_(*this);
  if (result != prev) {
    setStatus(result);
  }
  return result;
}

StatefulActionNode::StatefulActionNode(const std::string& name, const NodeConfig& config)
    : ActionNodeBase(name, config) {}

NodeStatus StatefulActionNode::tick() {
  const NodeStatus prev = status();
  if (prev == NodeStatus::IDLE) {
    halt_requested_.store(false);
    const NodeStatus result = onStart();
    if (result == NodeStatus::IDLE) {
      throw LogicError("StatefulActionNode::onStart() must not return IDLE");
    }
    return result;
  }
  if (prev == NodeStatus::RUNNING) {
    const NodeStatus result = onRunning();
    if (result == NodeStatus::IDLE) {
      throw LogicError("StatefulActionNode::onRunning() must not return IDLE");
    }
    if (result == NodeStatus::SKIPPED) {
      // Left IDLE as every node that returns SKIPPED (docs/compat.md): what
      // onStart() began is stopped here, as 4.x stopped it when the parent
      // reset the node that SKIPPED had left RUNNING (halt(), then the
      // `_onHalted` script; a halt that throws still ends the run). Without
      // it the work went on with no one to halt it.
      haltNode();
    }
    return result;
  }
  return prev;
}

void StatefulActionNode::halt() {
  halt_requested_.store(true);
  if (status() == NodeStatus::RUNNING) {
    onHalted();
  }
  resetStatus();
}

}  // namespace BT
