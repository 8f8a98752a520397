// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/parallel_node.h"

#include <algorithm>

#include "nodes/child_status.h"
#include "nodes/controls/sequence_loop.h"
#include "node/inline_tick.h"

namespace BT {

namespace {
// Negative thresholds count from the number of children, Python style.
size_t resolveThreshold(int threshold, size_t children) {
  if (threshold < 0) {
    return static_cast<size_t>(std::max(static_cast<int>(children) + threshold + 1, 0));
  }
  return static_cast<size_t>(threshold);
}
}  // namespace

ParallelNode::ParallelNode(const std::string& name, const NodeConfig& config)
    : ControlNode(name, config), read_parameter_from_ports_(true) {}

ParallelNode::ParallelNode(const std::string& name) : ControlNode(name, {}) {}

PortsList ParallelNode::providedPorts() {
  return {InputPort<int>("success_count", -1,
                         "number of children that need to succeed to trigger a SUCCESS"),
          InputPort<int>("failure_count", 1,
                         "number of children that need to fail to trigger a FAILURE")};
}

size_t ParallelNode::successThreshold() const {
  return resolveThreshold(success_threshold_, children_nodes_.size());
}

size_t ParallelNode::failureThreshold() const {
  return resolveThreshold(failure_threshold_, children_nodes_.size());
}

void ParallelNode::clear() {
  std::fill(completed_.begin(), completed_.end(), uint8_t(0));
  success_count_ = 0;
  failure_count_ = 0;
}

void ParallelNode::halt() {
  clear();
  ControlNode::halt();
}

namespace {

// Out of line: inlined, its operands stayed live into the child loop and
// cost an instruction per child there.
__attribute__((noinline)) bool thresholdMetAtStart(size_t successes, size_t failures,
                                                   size_t children, size_t success_needed,
                                                   size_t failure_allowed) {
  return successes >= success_needed || children - failures < success_needed ||
         failures == failure_allowed;
}

}  // namespace

NodeStatus ParallelNode::tick() {
  if (read_parameter_from_ports_) {
    if (auto read = getInput("success_count", success_threshold_); !read) {
      throw RuntimeError("Missing parameter [success_count] in ParallelNode: ", read.error());
    }
    if (auto read = getInput("failure_count", failure_threshold_); !read) {
      throw RuntimeError("Missing parameter [failure_count] in ParallelNode: ", read.error());
    }
  }
  const size_t children_count = children_nodes_.size();
  const size_t success_needed = successThreshold();
  const size_t failure_allowed = failureThreshold();
  if (children_count < success_needed) {
    throw LogicError("Number of children is less than threshold. Can never succeed.");
  }
  if (children_count < failure_allowed) {
    throw LogicError("Number of children is less than threshold. Can never fail.");
  }
  if (completed_.size() != children_count) {
    completed_.assign(children_count, 0);  // sized once, then reused: no per-tick allocation
  }
  setStatus(NodeStatus::RUNNING);

  // The loop below tests the thresholds only when a count changes. That is
  // the same as testing after every child (the spec's algorithm) unless a
  // threshold is met before any child changes a count: a zero threshold, or
  // thresholds read from the blackboard that changed since the last tick.
  // Those take the per-child form.
  if (success_needed == 0 || failure_allowed == 0 ||
      thresholdMetAtStart(success_count_, failure_count_, children_count, success_needed,
                          failure_allowed)) {
    return tickWithDegenerateThresholds(success_needed, failure_allowed);
  }
  // The thresholds can only be reached when a counter changes, so they are
  // tested after a completion or a skip, not after every child. What the
  // success threshold compares is the successes, plus this tick's skips
  // when they count as successes (success_count < 0). The counts are the
  // members, read after each child: a halt during a child's tick (a
  // haltTree() from it) clears them, as it cleared 4.x's.
  const bool skips_count_as_successes = success_threshold_ < 0;
  TreeNode* const* children = children_nodes_.data();
  uint8_t* completed = completed_.data();
  size_t skipped_count = 0;
  size_t skips_counted = 0;
  for (size_t i = 0; i < children_count; i++) {
    if (completed[i] != 0) {
      continue;
    }
    const NodeStatus child_status = detail::InlineTick::run(*children[i]);
    if (__builtin_expect(child_status == NodeStatus::SUCCESS, 1)) {
      completed[i] = 1;
      success_count_++;
    } else if (child_status == NodeStatus::RUNNING) {
      continue;
    } else if (child_status == NodeStatus::FAILURE) {
      completed[i] = 1;
      failure_count_++;
      if (children_count - failure_count_ < success_needed ||
          failure_count_ == failure_allowed) {
        clear();
        detail::resetAllChildren(*this);
        return NodeStatus::FAILURE;
      }
      continue;
    } else if (child_status == NodeStatus::SKIPPED) {
      skipped_count++;
      skips_counted += skips_count_as_successes ? 1 : 0;
    } else {
      detail::throwChildReturnedIdle(*this);
    }
    if (success_count_ + skips_counted >= success_needed) {
      clear();
      detail::resetAllChildren(*this);
      return NodeStatus::SUCCESS;
    }
  }
  return skipped_count == children_count ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
}

// The general form of the loop, with both tests after every child: for a
// threshold of zero, reached before any child completes, and for counts
// that already meet a threshold when the tick starts (see tick()).
NodeStatus ParallelNode::tickWithDegenerateThresholds(size_t success_needed,
                                                      size_t failure_allowed) {
  const size_t children_count = children_nodes_.size();
  size_t skipped_count = 0;
  for (size_t i = 0; i < children_count; i++) {
    if (completed_[i] == 0) {
      const NodeStatus child_status = detail::InlineTick::run(*children_nodes_[i]);
      switch (child_status) {
        case NodeStatus::SKIPPED:
          skipped_count++;
          break;
        case NodeStatus::SUCCESS:
          completed_[i] = 1;
          success_count_++;
          break;
        case NodeStatus::FAILURE:
          completed_[i] = 1;
          failure_count_++;
          break;
        case NodeStatus::RUNNING:
          break;
        case NodeStatus::IDLE:
          detail::throwChildReturnedIdle(*this);
      }
    }
    const bool enough_successes =
        success_count_ >= success_needed ||
        (success_threshold_ < 0 && success_count_ + skipped_count >= success_needed);
    if (enough_successes) {
      clear();
      detail::resetAllChildren(*this);
      return NodeStatus::SUCCESS;
    }
    if (children_count - failure_count_ < success_needed || failure_count_ == failure_allowed) {
      clear();
      detail::resetAllChildren(*this);
      return NodeStatus::FAILURE;
    }
  }
  return skipped_count == children_count ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
}

}  // namespace BT
