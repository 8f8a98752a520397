// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <memory>

#include "behaviortree_cpp/actions/pop_from_queue.hpp"
#include "behaviortree_cpp/decorator_node.h"

namespace BT {

/// Deprecated (use LoopNode): while the queue has items, pops one into
/// `popped_item` and ticks the child. RUNNING suspends; FAILURE stops.
template <typename T>
class [[deprecated("You are encouraged to use the LoopNode instead")]] ConsumeQueue
    : public DecoratorNode {
 public:
  ConsumeQueue(const std::string& name, const NodeConfig& config)
      : DecoratorNode(name, config) {}

  static PortsList providedPorts() {
    return {InputPort<std::shared_ptr<ProtectedQueue<T>>>("queue"),
            OutputPort<T>("popped_item")};
  }

 private:
  NodeStatus tick() override {
    if (running_child_) {
      const NodeStatus child_state = tickedChild().executeTick();
      running_child_ = (child_state == NodeStatus::RUNNING);
      if (running_child_) {
        return NodeStatus::RUNNING;
      }
      haltChild();
      if (child_state == NodeStatus::FAILURE) {
        return NodeStatus::FAILURE;
      }
    }
    std::shared_ptr<ProtectedQueue<T>> queue;
    if (getInput("queue", queue) && queue) {
      std::unique_lock<std::mutex> lk(queue->mtx);
      auto& items = queue->items;
      while (!items.empty()) {
        setStatus(NodeStatus::RUNNING);
        T val = items.front();
        items.pop_front();
        static_cast<void>(setOutput("popped_item", val));
        lk.unlock();
        const NodeStatus child_state = tickedChild().executeTick();
        lk.lock();
        running_child_ = (child_state == NodeStatus::RUNNING);
        if (running_child_) {
          return NodeStatus::RUNNING;
        }
        haltChild();
        if (child_state == NodeStatus::FAILURE) {
          return NodeStatus::FAILURE;
        }
      }
    }
    return NodeStatus::SUCCESS;
  }

  bool running_child_ = false;
};

}  // namespace BT
