// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Blackboard entries shared between threads, exceptions in halt during
// destruction, and a bounded stress test of many trees ticked on two threads.
// This binary also runs under ThreadSanitizer in CI.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

// Increments the shared counter entry from a worker thread, then succeeds.
class CountingWorker : public BT::ThreadedAction {
 public:
  CountingWorker(const std::string& name, const BT::NodeConfig& config)
      : BT::ThreadedAction(name, config) {}
  static BT::PortsList providedPorts() { return {BT::BidirectionalPort<int>("counter")}; }
  NodeStatus tick() override {
    auto locked = getLockedPortContent("counter");
    if (!locked || locked->empty()) {
      return NodeStatus::FAILURE;
    }
    locked.assign(locked->cast<int>() + 1);
    return NodeStatus::SUCCESS;
  }
};

// RUNNING for a few ticks, then SUCCESS.
class FewTicks : public BT::StatefulActionNode {
 public:
  FewTicks(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override {
    left_ = 2;
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override { return --left_ > 0 ? NodeStatus::RUNNING : NodeStatus::SUCCESS; }
  void onHalted() override {}

 private:
  int left_ = 0;
};

class ThrowsOnHalt : public BT::StatefulActionNode {
 public:
  ThrowsOnHalt(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return NodeStatus::RUNNING; }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  void onHalted() override { throw std::runtime_error("halt failed"); }
};

}  // namespace

TEST(Concurrency, BlackboardWritesFromWorkersAndTheTreeThread_AreSerialised) {
  auto shared = BT::Blackboard::create();
  shared->set("value", 0);
  std::atomic<bool> reading{false};
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    // Starts once the reader runs, so that the two overlap however the
    // threads are scheduled (a loaded machine used to finish the writes
    // before the first read).
    while (!reading) {
      std::this_thread::yield();
    }
    for (int i = 0; i < 2000; i++) {
      auto locked = shared->getAnyLocked("value");
      locked.assign(locked->cast<int>() + 1);
    }
    stop = true;
  });
  int last = 0;
  do {
    reading = true;  // (before any check: a failed one must not leave the writer waiting)
    int value = -1;
    const bool found = shared->get("value", value);
    EXPECT_TRUE(found);  // not ASSERT: the writer must be joined
    // Serialised increments: a read never sees a value go back or overshoot.
    EXPECT_GE(value, last);
    EXPECT_LE(value, 2000);
    if (!found) {
      break;
    }
    last = value;
  } while (!stop);
  writer.join();
  EXPECT_EQ(shared->get<int>("value"), 2000);
}

TEST(Concurrency, ExceptionFromHaltDuringDestruction_DoesNotTerminate) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ThrowsOnHalt>("ThrowsOnHalt");
  {
    auto tree = factory.createTreeFromText(mainTree(R"(<ThrowsOnHalt/>)"));
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
    // an explicit halt reports the exception to the caller
    EXPECT_THROW(tree.haltTree(), std::runtime_error);
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  }  // the destructor catches it (reported on stderr): the process goes on
  SUCCEED();
}

TEST(Concurrency, ThousandTreesOnTwoThreads_StressBounded) {
  constexpr int kTrees = 1000;
  constexpr int kRounds = 3;
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<CountingWorker>("CountingWorker");
  factory.registerNodeType<FewTicks>("FewTicks");
  factory.registerBehaviorTreeFromText(mainTree(R"(
    <Sequence>
      <FewTicks/>
      <CountingWorker counter="{@counter}"/>
      <Script code="@scripts += 1"/>
    </Sequence>)"));
  auto global = BT::Blackboard::create();
  global->set("counter", 0);
  global->set("scripts", 0);
  std::vector<BT::Tree> trees;
  trees.reserve(kTrees);
  for (int i = 0; i < kTrees; i++) {
    trees.push_back(factory.createTree("Main", BT::Blackboard::create(global)));
  }
  auto run = [&trees](size_t first, size_t last) {
    for (int round = 0; round < kRounds; round++) {
      size_t pending = last - first;
      std::vector<bool> done(trees.size(), false);
      for (int pass = 0; pending > 0 && pass < 100000; pass++) {
        for (size_t i = first; i < last; i++) {
          if (!done[i] && trees[i].tickOnce() == NodeStatus::SUCCESS) {
            done[i] = true;
            pending--;
          }
        }
        if (pending > 0) {
          std::this_thread::yield();
        }
      }
      ASSERT_EQ(pending, 0u);
    }
  };
  std::thread first_half(run, 0, kTrees / 2);
  std::thread second_half(run, kTrees / 2, kTrees);
  first_half.join();
  second_half.join();
  EXPECT_EQ(global->get<int>("counter"), kTrees * kRounds);
  EXPECT_EQ(global->get<int>("scripts"), kTrees * kRounds);
}
