// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/actions/sleep_node.h"

#include "node/tree_context.h"

namespace BT {

SleepNode::SleepNode(const std::string& name, const NodeConfig& config)
    : StatefulActionNode(name, config) {}

SleepNode::~SleepNode() { cancelTimer(); }

PortsList SleepNode::providedPorts() {
  return {InputPort<unsigned>("msec", "Time to sleep, in milliseconds")};
}

void SleepNode::cancelTimer() { detail::cancelNodeTimer(timer_); }

NodeStatus SleepNode::onStart() {
  unsigned msec = 0;
  if (auto read = getInput("msec", msec); !read) {
    throw RuntimeError("Missing parameter [msec] in SleepNode: ", read.error());
  }
  if (msec == 0) {
    return NodeStatus::SUCCESS;
  }

  startTimer(msec);
  // After the timer is armed: an observer of this change may throw, and the
  // next tick must still wait (it found no timer and succeeded at once).
  setStatus(NodeStatus::RUNNING);
  if (status() == NodeStatus::IDLE) {
    // Halted by an observer of that change (a haltTree() from its
    // callback), which cancelled the timer: the sleep starts again, as in
    // 4.x, which armed its timer after the notification (this Sleep
    // returned SUCCESS at the next tick without sleeping).
    startTimer(msec);
  }
  return NodeStatus::RUNNING;
}

void SleepNode::startTimer(unsigned msec) {
  cancelTimer();
  timer_waiting_ = true;
  detail::armNodeTimer(timer_, *this, std::chrono::milliseconds(msec),
                       [this](bool aborted) {
                         if (!aborted) {
                           timer_waiting_ = false;
                           emitWakeUpSignal();
                         }
                       });
}

NodeStatus SleepNode::onRunning() {
  return timer_waiting_ ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
}

void SleepNode::onHalted() {
  cancelTimer();
  timer_waiting_ = false;
}

}  // namespace BT
