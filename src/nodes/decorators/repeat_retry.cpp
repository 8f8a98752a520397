// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Repeat and RetryUntilSuccessful: the two looping decorators.
#include "behaviortree_cpp/decorators/repeat_node.h"
#include "behaviortree_cpp/decorators/retry_node.h"
#include "nodes/child_status.h"
#include "node/inline_tick.h"

namespace BT {

RepeatNode::RepeatNode(const std::string& name, int NTries)
    : DecoratorNode(name, {}), num_cycles_(NTries) {
  setRegistrationID("Repeat");
}

RepeatNode::RepeatNode(const std::string& name, const NodeConfig& config)
    : DecoratorNode(name, config), read_parameter_from_ports_(true) {}

PortsList RepeatNode::providedPorts() {
  return {InputPort<int>("num_cycles", "Repeat a successful child up to N times. "
                                       "Use -1 to create an infinite loop.")};
}

void RepeatNode::halt() {
  repeat_count_ = 0;
  DecoratorNode::halt();
}

NodeStatus RepeatNode::tick() {
  if (read_parameter_from_ports_) {
    if (auto read = getInput("num_cycles", num_cycles_); !read) {
      throw RuntimeError("Missing parameter [num_cycles] in RepeatNode: ", read.error());
    }
  }
  bool do_loop = repeat_count_ < num_cycles_ || num_cycles_ == -1;
  setStatus(NodeStatus::RUNNING);

  while (do_loop) {
    TreeNode& child = tickedChild();
    const NodeStatus prev_status = child.status();
    const NodeStatus child_status = detail::InlineTick::run(child);
    switch (child_status) {
      case NodeStatus::SUCCESS:
        repeat_count_++;
        do_loop = repeat_count_ < num_cycles_ || num_cycles_ == -1;
        resetChild();
        // One iteration per tick for synchronous children: yield to the loop.
        if (requiresWakeUp() && prev_status == NodeStatus::IDLE && do_loop) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::FAILURE:
        repeat_count_ = 0;
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::IDLE:
        detail::throwChildReturnedIdle(*this);
    }
  }
  // A limit lowered to the count while the child ran (a blackboard entry)
  // ends the loop before the child is ticked: the child ends with it (4.x
  // left it RUNNING under a completed Repeat, beside its parent's next child).
  resetChild();
  repeat_count_ = 0;
  return NodeStatus::SUCCESS;
}

RetryNode::RetryNode(const std::string& name, int NTries)
    : DecoratorNode(name, {}), max_attempts_(NTries) {
  setRegistrationID("RetryUntilSuccessful");
}

RetryNode::RetryNode(const std::string& name, const NodeConfig& config)
    : DecoratorNode(name, config), read_parameter_from_ports_(true) {}

PortsList RetryNode::providedPorts() {
  return {InputPort<int>("num_attempts", "Execute again a failing child up to N times. "
                                         "Use -1 to create an infinite loop.")};
}

void RetryNode::halt() {
  try_count_ = 0;
  DecoratorNode::halt();
}

NodeStatus RetryNode::tick() {
  if (read_parameter_from_ports_) {
    if (auto read = getInput("num_attempts", max_attempts_); !read) {
      throw RuntimeError("Missing parameter [num_attempts] in RetryNode: ", read.error());
    }
  }
  bool do_loop = try_count_ < max_attempts_ || max_attempts_ == -1;
  setStatus(NodeStatus::RUNNING);

  while (do_loop) {
    TreeNode& child = tickedChild();
    const NodeStatus prev_status = child.status();
    const NodeStatus child_status = detail::InlineTick::run(child);
    switch (child_status) {
      case NodeStatus::SUCCESS:
        try_count_ = 0;
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
        try_count_++;
        // The limit is read again: it may be a blackboard entry.
        if (read_parameter_from_ports_) {
          static_cast<void>(getInput("num_attempts", max_attempts_));
        }
        do_loop = try_count_ < max_attempts_ || max_attempts_ == -1;
        resetChild();
        if (requiresWakeUp() && prev_status == NodeStatus::IDLE && do_loop) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::IDLE:
        detail::throwChildReturnedIdle(*this);
    }
  }
  resetChild();  // as in Repeat: a limit lowered while the child ran
  try_count_ = 0;
  return NodeStatus::FAILURE;
}

}  // namespace BT
