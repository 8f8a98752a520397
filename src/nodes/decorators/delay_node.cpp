// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/decorators/delay_node.h"

#include "node/tree_context.h"
#include "node/inline_tick.h"

namespace BT {

DelayNode::DelayNode(const std::string& name, unsigned milliseconds)
    : DecoratorNode(name, {}), msec_(milliseconds) {
  setRegistrationID("Delay");
}

DelayNode::DelayNode(const std::string& name, const NodeConfig& config)
    : DecoratorNode(name, config), read_parameter_from_ports_(true) {}

DelayNode::~DelayNode() { cancelTimer(); }

PortsList DelayNode::providedPorts() {
  return {InputPort<unsigned>("delay_msec", "Tick the child after a few milliseconds")};
}

void DelayNode::cancelTimer() { detail::cancelNodeTimer(timer_); }

void DelayNode::halt() {
  delay_started_ = false;
  cancelTimer();
  DecoratorNode::halt();
}

void DelayNode::startDelay() {
  cancelTimer();  // a previous timer must not complete this new wait
  delay_complete_ = false;
  detail::armNodeTimer(timer_, *this, std::chrono::milliseconds(msec_),
                       [this](bool aborted) {
                         if (!aborted) {
                           delay_complete_ = true;
                           emitWakeUpSignal();
                         }
                       });
  // Only once the timer exists: a timer that could not be armed (no thread
  // for it, out of memory) throws, and the next tick arms it again; marked
  // started before, every later tick waited for a timer that did not exist.
  delay_started_ = true;
}

NodeStatus DelayNode::tick() {
  if (read_parameter_from_ports_) {
    if (auto read = getInput("delay_msec", msec_); !read) {
      throw RuntimeError("Missing parameter [delay_msec] in DelayNode: ", read.error());
    }
  }
  if (!delay_started_) {
    startDelay();
    // After the timer is armed: an observer of this change may throw, and
    // the next tick then goes on waiting for a timer that exists.
    setStatus(NodeStatus::RUNNING);
    if (!delay_started_) {
      // Halted by an observer of that change (a haltTree() from its
      // callback), which cancelled the timer: the wait starts again (it
      // waited for no timer until a later tick).
      startDelay();
    }
  }
  if (!delay_complete_) {
    return NodeStatus::RUNNING;  // the child is not ticked while waiting
  }
  const NodeStatus child_status = detail::InlineTick::run(tickedChild());
  // SKIPPED ends the run too: this node is then left IDLE without a halt,
  // and its next run must wait again.
  if (child_status != NodeStatus::RUNNING) {
    delay_started_ = false;
    resetChild();
  }
  return child_status;
}

}  // namespace BT
