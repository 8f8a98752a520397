// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Recording test nodes for tick-by-tick tests. Tests set what a node returns
// before each tick and read back how often it was started, ticked, halted.
#pragma once

#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/clock.h"

namespace canopy_test {

/// A StatefulActionNode whose onStart/onRunning return `result` (set by the
/// test; RUNNING by default), counting each callback.
class AsyncAction : public BT::StatefulActionNode {
 public:
  AsyncAction(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }

  BT::NodeStatus onStart() override {
    starts++;
    return result;
  }
  BT::NodeStatus onRunning() override {
    runnings++;
    return result;
  }
  void onHalted() override { halts++; }

  BT::NodeStatus result = BT::NodeStatus::RUNNING;
  std::atomic<int> starts{0};
  std::atomic<int> runnings{0};
  std::atomic<int> halts{0};
};

/// A synchronous action returning `result` (SUCCESS by default), counting ticks.
class SyncAction : public BT::SyncActionNode {
 public:
  SyncAction(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }

  BT::NodeStatus tick() override {
    ticks++;
    return result;
  }

  BT::NodeStatus result = BT::NodeStatus::SUCCESS;
  std::atomic<int> ticks{0};  // atomic: read by tests while another thread ticks
};

/// A condition returning `result` (SUCCESS by default), counting ticks.
/// Advances `clock` by `step` in its tick: time passing inside a tick, on a
/// ManualClock (no clock set: the tree runs on another, nothing moves).
class AdvancesTheClock : public BT::SyncActionNode {
 public:
  AdvancesTheClock(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override {
    if (clock) {
      clock->advance(step);
    }
    return BT::NodeStatus::SUCCESS;
  }
  std::shared_ptr<BT::ManualClock> clock;
  std::chrono::nanoseconds step{0};
};

class TestCondition : public BT::ConditionNode {
 public:
  TestCondition(const std::string& name, const BT::NodeConfig& config)
      : BT::ConditionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }

  BT::NodeStatus tick() override {
    ticks++;
    return result;
  }

  BT::NodeStatus result = BT::NodeStatus::SUCCESS;
  std::atomic<int> ticks{0};  // atomic: read by tests while another thread ticks
};

/// Registers AsyncAction, SyncAction and TestCondition under those IDs.
inline void registerTestNodes(BT::BehaviorTreeFactory& factory) {
  factory.registerNodeType<AsyncAction>("AsyncAction");
  factory.registerNodeType<SyncAction>("SyncAction");
  factory.registerNodeType<TestCondition>("TestCondition");
}

/// The node of type T whose instance name is `name` (nullptr if none).
template <typename T>
T* findNode(BT::Tree& tree, const std::string& name) {
  T* found = nullptr;
  tree.applyVisitor([&](BT::TreeNode* node) {
    if (found == nullptr && node->name() == name) {
      found = dynamic_cast<T*>(node);
    }
  });
  return found;
}

/// Makes each AdvancesTheClock node named in `steps` move `clock` by its step.
inline void moveClockOnTick(
    BT::Tree& tree, const std::shared_ptr<BT::ManualClock>& clock,
    const std::vector<std::pair<std::string, std::chrono::nanoseconds>>& steps) {
  for (const auto& [name, step] : steps) {
    auto* node = findNode<AdvancesTheClock>(tree, name);
    node->clock = clock;
    node->step = step;
  }
}

/// Wraps a tree body in <root> with a main tree "Main" and optional extra trees.
inline std::string mainTree(const std::string& body, const std::string& extra = {}) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
         "<BehaviorTree ID=\"Main\">\n" +
         body + "\n</BehaviorTree>\n" + extra + "</root>\n";
}

/// Records every status transition of a tree as "name:PREV->NEW".
class TransitionRecorder {
 public:
  explicit TransitionRecorder(BT::Tree& tree) {
    tree.applyVisitor([this](BT::TreeNode* node) {
      subscribers_.push_back(node->subscribeToStatusChange(
          [this](BT::TimePoint, const BT::TreeNode& n, BT::NodeStatus prev,
                 BT::NodeStatus status) {
            transitions.push_back(n.name() + ":" + BT::toStr(prev) + "->" + BT::toStr(status));
          }));
    });
  }
  std::vector<std::string> transitions;

 private:
  std::vector<BT::TreeNode::StatusChangeSubscriber> subscribers_;
};

}  // namespace canopy_test
