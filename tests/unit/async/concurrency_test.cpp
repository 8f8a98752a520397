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

namespace {
// Runs `body` on this thread while `other` loops on a second thread; the
// loop stops when the body returns (or throws).
template <typename Body, typename Other>
void whileAnotherThreadLoops(Body body, Other other) {
  std::atomic<bool> stop{false};
  std::atomic<bool> started{false};
  std::thread second([&] {
    while (!stop) {
      other();
      started = true;
    }
  });
  while (!started) {
    std::this_thread::yield();
  }
  try {
    body();
  } catch (...) {
    stop = true;
    second.join();
    throw;
  }
  stop = true;
  second.join();
}
}  // namespace

// A script's `:=` creates its entry and looked it up again: an unset from a
// callback thread in between left a null entry, dereferenced (a segfault
// within a second). The write now lands in the entry it created.
TEST(Concurrency, ScriptCreatingAnEntryWhileAnotherThreadUnsetsIt_DoesNotCrash) {
  BT::BehaviorTreeFactory factory;
  auto blackboard = BT::Blackboard::create();
  auto tree = factory.createTreeFromText(mainTree(R"(<Script code="flag := 1"/>)"), blackboard);
  whileAnotherThreadLoops(
      [&] {
        // (The old code crashed in 2 of 5 runs of 3,000 ticks.)
        for (int i = 0; i < 20000; i++) {
          ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
        }
      },
      [&] { blackboard->unset("flag"); });
  tree.tickWhileRunning();
  EXPECT_EQ(blackboard->get<int>("flag"), 1);
}

// The same pattern in ImportBlackboardFromJSON.
TEST(Concurrency, JsonImportCreatingAnEntryWhileAnotherThreadUnsetsIt_DoesNotCrash) {
  auto blackboard = BT::Blackboard::create();
  const nlohmann::json values = {{"speed", 1.5}};
  whileAnotherThreadLoops(
      [&] {
        for (int i = 0; i < 10000; i++) {
          BT::ImportBlackboardFromJSON(values, *blackboard);
        }
      },
      [&] { blackboard->unset("speed"); });
  BT::ImportBlackboardFromJSON(values, *blackboard);
  EXPECT_EQ(blackboard->get<double>("speed"), 1.5);
}

// A tree built (and SetBlackboard ticked) over a root blackboard whose
// entries a callback thread re-creates and writes: the first typed write
// replaces an entry's type info under the entry's lock, and tree creation,
// createEntry, SetBlackboard and debugMessage read it under that lock too
// (ThreadSanitizer reported the unlocked reads).
TEST(Concurrency, TypeInfoOfEntriesBeingWritten_IsReadUnderTheEntryLock) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  // Ticked: SetBlackboard writes into the entries. Only built (the Fallback
  // stops at AlwaysSuccess): ports connected to them, whose entries may be
  // gone by the time they would be read.
  std::string written;
  std::string connected;
  for (int i = 0; i < 8; i++) {
    const std::string key = "@k" + std::to_string(i);
    written += "<SetBlackboard value=\"7\" output_key=\"" + key + "\"/>";
    connected += "<SetBlackboard value=\"{" + key + "}\" output_key=\"copy" +
                 std::to_string(i) + "\"/>";
  }
  const std::string body = "<Sequence>" + written + "<Fallback><AlwaysSuccess/>" + connected +
                           "</Fallback></Sequence>";
  auto root = BT::Blackboard::create();
  root->set("stable", 1);  // never touched by the other thread
  for (int i = 0; i < 8; i++) {
    root->set("k" + std::to_string(i), std::string("1"));
  }
  whileAnotherThreadLoops(
      [&] {
        for (int round = 0; round < 100; round++) {
          auto tree = factory.createTreeFromText(mainTree(body), BT::Blackboard::create(root));
          ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
          root->createEntry("k0", BT::TypeInfo::Create<std::string>());
          ::testing::internal::CaptureStdout();
          root->debugMessage();
          const std::string printed = ::testing::internal::GetCapturedStdout();
          EXPECT_NE(printed.find("stable (int)"), std::string::npos) << printed;
        }
      },
      [&] {
        for (int i = 0; i < 8; i++) {
          const std::string key = "k" + std::to_string(i);
          root->unset(key);
          root->set(key, std::string("1"));  // creates an untyped entry
          root->set(key, std::string("2"));  // its first typed write replaces the type info
        }
      });
}

// A locked pointer keeps its entry alive: an unset by another thread while
// it was held freed the value and the lock under it (AddressSanitizer:
// heap-use-after-free in the unlock; 4.10's LockedPtr has the same hole).
TEST(Concurrency, LockedPointerHeldWhileAnotherThreadUnsetsTheEntry_StaysValid) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<CountingWorker>("CountingWorker");
  auto blackboard = BT::Blackboard::create();
  blackboard->set("k", 1);
  auto tree =
      factory.createTreeFromText(mainTree(R"(<CountingWorker counter="{k}"/>)"), blackboard);
  auto* node = tree.rootNode();  // never ticked: only its port is used
  long sum = 0;
  whileAnotherThreadLoops(
      [&] {
        for (int i = 0; i < 50000; i++) {
          auto locked = (i % 2 == 0) ? blackboard->getAnyLocked("k")
                                     : node->getLockedPortContent("counter");
          if (locked && !locked->empty()) {
            sum += locked->cast<int>();
          }
        }
      },
      [&] {
        blackboard->unset("k");
        blackboard->set("k", 1);
      });
  EXPECT_GT(sum, 0);
}

namespace {
// setStatus is public in 4.x's StatefulActionNode users' code: a helper
// thread of the node reports its result while the tick thread resets it.
class SetFromOutside : public BT::StatefulActionNode {
 public:
  SetFromOutside(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return NodeStatus::RUNNING; }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  void onHalted() override {}
  void set(NodeStatus status) { setStatus(status); }
};
}  // namespace

// Two threads changing one node's status notify its subscriber at once: the
// subscriber list is only read then (it was written on every notification,
// a data race ThreadSanitizer reports; CI runs this binary under TSan).
TEST(Concurrency, TwoThreadsChangingOneNodesStatus_NotifyItsSubscriberWithoutARace) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<SetFromOutside>("SetFromOutside");
  auto tree = factory.createTreeFromText(mainTree(R"(<SetFromOutside name="n"/>)"));
  auto* node = canopy_test::findNode<SetFromOutside>(tree, "n");
  std::atomic<int> calls{0};
  auto subscriber = node->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus) { calls++; });
  constexpr int kChanges = 2000;
  std::thread one([&] {
    for (int i = 0; i < kChanges; i++) {
      node->set(i % 2 ? NodeStatus::SUCCESS : NodeStatus::FAILURE);
    }
  });
  std::thread two([&] {
    for (int i = 0; i < kChanges; i++) {
      node->set(i % 2 ? NodeStatus::RUNNING : NodeStatus::FAILURE);
    }
  });
  one.join();
  two.join();
  // Every change to another status was delivered (some writes repeat the
  // status the other thread just stored, and notify nobody).
  EXPECT_GT(calls.load(), 0);
  EXPECT_LE(calls.load(), 2 * kChanges);
}
