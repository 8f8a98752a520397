// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <list>
#include <memory>
#include <mutex>

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// A list with its own lock, shared through the blackboard.
template <typename T>
struct ProtectedQueue {
  std::list<T> items;
  std::mutex mtx;
};

/// Pops the front item of `queue` into `popped_item`: SUCCESS; FAILURE when
/// the queue is empty or missing. Not registered by default.
template <typename T>
class PopFromQueue : public SyncActionNode {
 public:
  PopFromQueue(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config) {}

  static PortsList providedPorts() {
    return {InputPort<std::shared_ptr<ProtectedQueue<T>>>("queue"),
            OutputPort<T>("popped_item")};
  }

 private:
  NodeStatus tick() override {
    std::shared_ptr<ProtectedQueue<T>> queue;
    if (getInput("queue", queue) && queue) {
      std::unique_lock<std::mutex> lk(queue->mtx);
      auto& items = queue->items;
      if (!items.empty()) {
        T val = items.front();
        items.pop_front();
        static_cast<void>(setOutput("popped_item", val));
        return NodeStatus::SUCCESS;
      }
    }
    return NodeStatus::FAILURE;
  }
};

/// Writes the size of `queue` into `size`: SUCCESS; FAILURE when empty or missing.
template <typename T>
class QueueSize : public SyncActionNode {
 public:
  QueueSize(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config) {}

  static PortsList providedPorts() {
    return {InputPort<std::shared_ptr<ProtectedQueue<T>>>("queue"), OutputPort<int>("size")};
  }

 private:
  NodeStatus tick() override {
    std::shared_ptr<ProtectedQueue<T>> queue;
    if (getInput("queue", queue) && queue) {
      std::unique_lock<std::mutex> lk(queue->mtx);
      if (!queue->items.empty()) {
        static_cast<void>(setOutput("size", int(queue->items.size())));
        return NodeStatus::SUCCESS;
      }
    }
    return NodeStatus::FAILURE;
  }
};

}  // namespace BT
