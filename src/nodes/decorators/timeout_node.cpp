// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/decorators/timeout_node.h"

#include "node/tree_context.h"
#include "node/inline_tick.h"

namespace BT {

TimeoutNode::TimeoutNode(const std::string& name, unsigned milliseconds)
    : DecoratorNode(name, {}), msec_(milliseconds) {
  setRegistrationID("Timeout");
}

TimeoutNode::TimeoutNode(const std::string& name, const NodeConfig& config)
    : DecoratorNode(name, config), read_parameter_from_ports_(true) {}

TimeoutNode::~TimeoutNode() { cancelTimer(); }

PortsList TimeoutNode::providedPorts() {
  return {InputPort<unsigned>("msec", "After a certain amount of time, halt() the child if "
                                      "it is still running.")};
}

void TimeoutNode::cancelTimer() { detail::cancelNodeTimer(timer_); }

void TimeoutNode::halt() {
  timeout_started_ = false;
  cancelTimer();
  DecoratorNode::halt();
}

void TimeoutNode::startTimeout() {
  cancelTimer();
  child_ticked_ = false;
  timeout_expired_ = false;
  if (msec_ > 0) {
    // The timer only raises a flag; the child is halted in tick(), on the
    // tick thread, so its halt() never races with its tick(). A
    // ThreadedAction whose worker finished before the deadline has not
    // timed out (4.x's timer found the status its worker had stored): the
    // next tick publishes its result.
    detail::armNodeTimer(
        timer_, *this, std::chrono::milliseconds(msec_), [this](bool aborted) {
          const TreeNode* watched = child();
          if (!aborted &&
              (watched == nullptr || !detail::InlineTick::finishedOffThread(*watched))) {
            timeout_expired_ = true;
            emitWakeUpSignal();
          }
        });
  }
  // Only once the timer exists: a timer that could not be armed (no thread
  // for it, out of memory) throws, and the next tick arms it again; marked
  // started before, the child then ran with no time limit at all.
  timeout_started_ = true;
}

NodeStatus TimeoutNode::tick() {
  if (read_parameter_from_ports_) {
    if (auto read = getInput("msec", msec_); !read) {
      throw RuntimeError("Missing parameter [msec] in TimeoutNode: ", read.error());
    }
  }
  if (!timeout_started_) {
    startTimeout();
    // After the timer is armed: an observer of this change may throw, and
    // the next tick then goes on with a timer that exists.
    setStatus(NodeStatus::RUNNING);
    if (!timeout_started_) {
      // Halted by an observer of that change (a haltTree() from its
      // callback), which cancelled the timer: the run starts again, as 4.x
      // armed its timer after the notification (the child ran with none).
      startTimeout();
    }
  }
  // Only a child ticked in this run times out (03 §4.7: the timer acts on a
  // RUNNING child): a timer that fired before the child's first tick (the
  // tick thread held up between the timer's start and the child, ≥ msec)
  // failed a child never ticked. It is then ticked; RUNNING, it is halted on
  // the next tick. (A child whose own thread completed it after the deadline
  // still gets FAILURE, as 4.x's timer halted it; one completed before it
  // raised no flag.)
  if (timeout_expired_ && child_ticked_) {
    timeout_started_ = false;
    // The deadline came first: halted (halt(), `_onHalted`) even if its
    // worker finished since, as 4.x's timer halted it at the deadline.
    TreeNode& late = tickedChild();
    if (late.status() == NodeStatus::RUNNING) {
      late.haltNode();
    }
    resetCompletedChild();  // then IDLE, as resetChild() leaves it
    return NodeStatus::FAILURE;
  }
  const NodeStatus child_status = detail::InlineTick::run(tickedChild());
  child_ticked_ = true;
  // SKIPPED ends the run too: this node is then left IDLE without a halt,
  // and a timer still armed would act on its next run.
  if (child_status != NodeStatus::RUNNING) {
    timeout_started_ = false;
    cancelTimer();
    resetChild();
  }
  return child_status;
}

}  // namespace BT
