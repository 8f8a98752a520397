// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The wake-up signal: emitted from any thread, it ends the sleep between
// ticks at once.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

// RUNNING until another thread sets `done` (and wakes the tree).
class WaitsForFlag : public BT::StatefulActionNode {
 public:
  WaitsForFlag(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return NodeStatus::RUNNING; }
  NodeStatus onRunning() override {
    polls++;
    return done ? NodeStatus::SUCCESS : NodeStatus::RUNNING;
  }
  void onHalted() override {}
  std::atomic<bool> done{false};
  std::atomic<int> polls{0};
};

}  // namespace

TEST(WakeUp, SignalFromAnotherThread_EndsTickWhileRunningsSleepAtOnce) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<WaitsForFlag>("WaitsForFlag");
  auto tree = factory.createTreeFromText(mainTree(R"(<WaitsForFlag name="w"/>)"));
  auto* node = canopy_test::findNode<WaitsForFlag>(tree, "w");
  std::thread finisher([node] {
    while (node->status() != NodeStatus::RUNNING) {  // the first tick happened
      std::this_thread::yield();
    }
    node->done = true;
    node->emitWakeUpSignal();
  });
  // With a one-minute sleep between ticks, only the wake-up signal can make
  // this return in time.
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::minutes(1)), NodeStatus::SUCCESS);
  finisher.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
}

TEST(WakeUp, SleepWithoutSignal_WaitsOnTheConditionVariable) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  // no signal: the sleep times out (it is a wait, not a loop of re-checks)
  EXPECT_FALSE(tree.sleep(std::chrono::milliseconds(5)));
  tree.wakeUpSignal()->emitSignal();
  EXPECT_TRUE(tree.sleep(std::chrono::minutes(1)));
}

TEST(WakeUp, SignalsFromManyThreads_AreAllHarmless) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; t++) {
    threads.emplace_back([&tree] {
      for (int i = 0; i < 200; i++) {
        tree.emitWakeUpSignal();
      }
    });
  }
  for (auto& thread : threads) {
    thread.join();
  }
  EXPECT_TRUE(tree.sleep(std::chrono::minutes(1)));  // sticky: the signal was kept
  EXPECT_FALSE(tree.sleep(std::chrono::milliseconds(1)));  // and consumed
}

TEST(RequestHalt, FromAnotherThread_HaltsTheTreeOnItsTickThread) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<WaitsForFlag>("WaitsForFlag");
  auto tree = factory.createTreeFromText(mainTree(R"(<WaitsForFlag name="w"/>)"));
  auto* node = canopy_test::findNode<WaitsForFlag>(tree, "w");
  std::thread::id halted_on;
  auto subscriber = node->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus prev, NodeStatus next) {
        if (prev == NodeStatus::RUNNING && next == NodeStatus::IDLE) {
          halted_on = std::this_thread::get_id();
        }
      });
  std::thread requester([&tree, node] {
    while (node->status() != NodeStatus::RUNNING) {
      std::this_thread::yield();
    }
    tree.requestHalt();
  });
  // The node never finishes by itself: only the halt request ends the loop.
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::minutes(1)), NodeStatus::IDLE);
  requester.join();
  EXPECT_EQ(node->status(), NodeStatus::IDLE);
  EXPECT_EQ(halted_on, std::this_thread::get_id());
  // the request was consumed: the tree ticks normally again
  node->done = true;
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(1)), NodeStatus::SUCCESS);
}
