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

namespace {

// A tree whose first leaf requests a halt of the tree it is in, during the
// tick, before a node that stays RUNNING: the halt must come before the next
// root tick, neither after a re-tick nor after a sleep.
struct HaltFromInside {
  BT::BehaviorTreeFactory factory;
  BT::Tree tree;
  canopy_test::AsyncAction* busy = nullptr;

  HaltFromInside() {
    canopy_test::registerTestNodes(factory);
    factory.registerSimpleAction("RequestHalt", [this](BT::TreeNode&) {
      tree.requestHalt();
      return NodeStatus::SUCCESS;
    });
    tree = factory.createTreeFromText(
        mainTree(R"(<Sequence><RequestHalt/><AsyncAction name="busy"/></Sequence>)"));
    busy = canopy_test::findNode<canopy_test::AsyncAction>(tree, "busy");
  }
};

}  // namespace

TEST(RequestHalt, DuringATick_TickOnceDoesNotReTickForTheRequestsSignal) {
  HaltFromInside f;
  ASSERT_NE(f.busy, nullptr);
  // The request's wake-up signal is pending when the pass ends; a re-tick for
  // it would tick `busy` again after the halt was asked for.
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.busy->starts.load(), 1);
  EXPECT_EQ(f.busy->runnings.load(), 0);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::IDLE);  // the halt, instead of a tick
  EXPECT_EQ(f.busy->halts.load(), 1);
  EXPECT_EQ(f.busy->runnings.load(), 0);
  // The request's signal went with the halt: the next tick is one pass.
  EXPECT_EQ(f.tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.busy->starts.load(), 2);
  EXPECT_EQ(f.busy->runnings.load(), 0);
}

TEST(RequestHalt, DuringATick_TickWhileRunningHaltsWithoutSleeping) {
  HaltFromInside f;
  ASSERT_NE(f.busy, nullptr);
  // One minute between ticks: returning in time means the halt did not wait
  // for the sleep (the request's signal was consumed by the pass).
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(f.tree.tickWhileRunning(std::chrono::minutes(1)), NodeStatus::IDLE);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_EQ(f.busy->starts.load(), 1);
  EXPECT_EQ(f.busy->runnings.load(), 0);
  EXPECT_EQ(f.busy->halts.load(), 1);
  EXPECT_EQ(f.busy->status(), NodeStatus::IDLE);
}

TEST(RequestHalt, MadeBetweenTicks_ItsSignalGoesWithTheHalt) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(<AsyncAction name="busy"/>)"));
  auto* busy = canopy_test::findNode<canopy_test::AsyncAction>(tree, "busy");
  ASSERT_NE(busy, nullptr);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.requestHalt();  // the request and its signal are both pending now
  EXPECT_EQ(tree.tickOnce(), NodeStatus::IDLE);
  EXPECT_EQ(busy->halts.load(), 1);
  // Had the signal outlived the halt, this tick would re-tick `busy` for it.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(busy->starts.load(), 2);
  EXPECT_EQ(busy->runnings.load(), 0);
}

TEST(RequestHalt, DuringATick_EndsTheSleepOfAHandWrittenLoop) {
  HaltFromInside f;
  ASSERT_NE(f.busy, nullptr);
  // tickOnce() consumed the request's signal in its re-tick check (and did
  // not re-tick); the request itself still ends a one-minute sleep.
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(f.tree.sleep(std::chrono::minutes(1)));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::IDLE);
  EXPECT_EQ(f.busy->halts.load(), 1);
}
