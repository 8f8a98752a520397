// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// A queue shared through the blackboard (LoopNode pops from it in place).
template <typename T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

template <>
[[nodiscard]] SharedQueue<int> convertFromString<SharedQueue<int>>(StringView str);
template <>
[[nodiscard]] SharedQueue<bool> convertFromString<SharedQueue<bool>>(StringView str);
template <>
[[nodiscard]] SharedQueue<double> convertFromString<SharedQueue<double>>(StringView str);
template <>
[[nodiscard]] SharedQueue<std::string> convertFromString<SharedQueue<std::string>>(
    StringView str);

namespace detail {
[[noreturn]] void throwLoopQueueType();
[[noreturn]] void throwLoopQueueEmpty();
[[noreturn]] void throwLoopIfEmpty(const std::string& reason);
}  // namespace detail

/// LoopInt/LoopBool/LoopDouble/LoopString: pops one item of `queue` per
/// iteration into `value` and ticks the child.
///
/// | event | returns |
/// |---|---|
/// | nothing (left) to pop, child not running | `if_empty` (default SUCCESS) |
/// | child FAILURE | FAILURE |
/// | child SUCCESS / SKIPPED / RUNNING | RUNNING (next item on the next tick) |
///
/// `queue` is a ';' literal (copied on each activation) or a "{key}" holding a
/// SharedQueue<T> (consumed in place), a std::vector<T> (copied) or a string.
template <typename T = Any>
class LoopNode : public DecoratorNode {
 public:
  LoopNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {
    auto raw_port = getRawPortValue("queue");
    if (!isBlackboardPointer(raw_port)) {
      static_queue_ = convertFromString<SharedQueue<T>>(raw_port);
    }
  }

  static PortsList providedPorts() {
    return {BidirectionalPort("queue", "Vector of values, or a SharedQueue"),
            InputPort<NodeStatus>("if_empty", NodeStatus::SUCCESS,
                                  "Status to return if queue is empty: SUCCESS, FAILURE, "
                                  "SKIPPED"),
            OutputPort<T>("value")};
  }

 private:
  NodeStatus tick() override {
    bool popped = false;
    if (status() == NodeStatus::IDLE) {
      child_running_ = false;
      current_queue_.reset();
      if (static_queue_) {
        current_queue_ = std::make_shared<std::deque<T>>(*static_queue_);
      }
    }
    if (!child_running_) {
      if (!static_queue_) {
        refreshQueueFromBlackboard();
      }
      if (current_queue_ && !current_queue_->empty()) {
        T value = std::move(current_queue_->front());
        current_queue_->pop_front();
        popped = true;
        static_cast<void>(setOutput("value", value));
      }
    }
    if (!popped && !child_running_) {
      auto if_empty = getInput<NodeStatus>("if_empty");
      if (!if_empty) {
        // The port has a default (SUCCESS): this is a remapped entry that
        // cannot be read, an error rather than a silent SUCCESS.
        detail::throwLoopIfEmpty(if_empty.error());
      }
      return *if_empty;
    }
    if (status() == NodeStatus::IDLE) {
      setStatus(NodeStatus::RUNNING);
    }
    const NodeStatus child_state = tickedChild().executeTick();
    child_running_ = (child_state == NodeStatus::RUNNING);
    if (isStatusCompleted(child_state)) {
      resetChild();
    }
    return child_state == NodeStatus::FAILURE ? NodeStatus::FAILURE : NodeStatus::RUNNING;
  }

  void refreshQueueFromBlackboard() {
    auto any_ref = getLockedPortContent("queue");
    if (!any_ref) {
      return;
    }
    if (any_ref->empty()) {
      detail::throwLoopQueueEmpty();
    }
    if (auto* shared = any_ref->template castPtr<SharedQueue<T>>()) {
      current_queue_ = *shared;
      return;
    }
    if (current_queue_) {
      return;
    }
    if (auto* vec = any_ref->template castPtr<std::vector<T>>()) {
      current_queue_ = std::make_shared<std::deque<T>>(vec->begin(), vec->end());
    } else if (any_ref->isString()) {
      current_queue_ = convertFromString<SharedQueue<T>>(any_ref->rawString());
    } else {
      detail::throwLoopQueueType();
    }
  }

  bool child_running_ = false;
  SharedQueue<T> static_queue_;
  SharedQueue<T> current_queue_;
};

}  // namespace BT
