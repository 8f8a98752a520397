// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/parallel_all_node.h"

#include <algorithm>

#include "nodes/child_status.h"
#include "nodes/controls/sequence_loop.h"
#include "node/inline_tick.h"

namespace BT {

ParallelAllNode::ParallelAllNode(const std::string& name, const NodeConfig& config)
    : ControlNode(name, config) {}

PortsList ParallelAllNode::providedPorts() {
  return {InputPort<int>("max_failures", 1,
                         "If the number of children returning FAILURE reaches this value, "
                         "the node returns FAILURE (0 always fails)")};
}

size_t ParallelAllNode::failureThreshold() const {
  if (failure_threshold_ < 0) {
    return static_cast<size_t>(
        std::max(static_cast<int>(children_nodes_.size()) + failure_threshold_ + 1, 0));
  }
  return static_cast<size_t>(failure_threshold_);
}

void ParallelAllNode::halt() {
  std::fill(completed_.begin(), completed_.end(), uint8_t(0));
  completed_count_ = 0;
  failure_count_ = 0;
  ControlNode::halt();
}

NodeStatus ParallelAllNode::tick() {
  int max_failures = 0;
  if (auto read = getInput("max_failures", max_failures); !read) {
    throw RuntimeError("Missing parameter [max_failures] in ParallelNode: ", read.error());
  }
  setFailureThreshold(max_failures);
  const size_t children_count = children_nodes_.size();
  if (children_count < failureThreshold()) {
    throw LogicError("Number of children is less than threshold. Can never fail.");
  }
  if (completed_.size() != children_count) {
    completed_.assign(children_count, 0);
  }
  setStatus(NodeStatus::RUNNING);

  // The two arrays in locals (children's virtual calls would make the
  // compiler reload them from the members after every child), the common
  // result tested first and the rest as a chain, not a jump table.
  TreeNode* const* children = children_nodes_.data();
  uint8_t* completed = completed_.data();
  size_t skipped_count = 0;
  for (size_t i = 0; i < children_count; i++) {
    if (completed[i] != 0) {
      continue;
    }
    const NodeStatus child_status = detail::InlineTick::run(*children[i]);
    if (__builtin_expect(child_status == NodeStatus::SUCCESS, 1)) {
      completed[i] = 1;
      completed_count_++;
    } else if (child_status == NodeStatus::RUNNING) {
      continue;
    } else if (child_status == NodeStatus::FAILURE) {
      completed[i] = 1;
      completed_count_++;
      failure_count_++;
    } else if (child_status == NodeStatus::SKIPPED) {
      skipped_count++;
    } else {
      detail::throwChildReturnedIdle(*this);
    }
  }
  if (skipped_count == children_count) {
    return NodeStatus::SKIPPED;
  }
  if (skipped_count + completed_count_ >= children_count) {
    detail::resetAllChildren(*this);
    std::fill(completed_.begin(), completed_.end(), uint8_t(0));
    completed_count_ = 0;
    const NodeStatus result =
        failure_count_ >= failureThreshold() ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
    failure_count_ = 0;
    return result;
  }
  return NodeStatus::RUNNING;
}

}  // namespace BT
