// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A halt of the whole tree made during a tick of it (Tree::haltTree() from a
// node's tick or from a status callback), and a tree ticked again from a
// node of its own tick: the nodes whose state lives in locals while their
// children tick must still end as the halt left them (spec 03 §1.1 "Halt:
// index = 0", §Parallel "clear() on halt").
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/clock.h"

namespace {

using BT::NodeStatus;

/// Counts its ticks and returns SUCCESS.
class Counted : public BT::SyncActionNode {
 public:
  Counted(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    ticks++;
    return NodeStatus::SUCCESS;
  }
  int ticks = 0;
};

/// Calls `*halt_target`'s haltTree() from its first start, then stays RUNNING.
class HaltsThenRuns : public BT::StatefulActionNode {
 public:
  HaltsThenRuns(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override {
    if (halt_target != nullptr && !halted) {
      halted = true;
      halt_target->haltTree();
    }
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  void onHalted() override {}
  BT::Tree* halt_target = nullptr;
  bool halted = false;
};

/// Calls `*halt_target`'s haltTree() (when set, once) from its tick, then returns
/// SUCCESS.
class HaltsThenSucceeds : public BT::SyncActionNode {
 public:
  HaltsThenSucceeds(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    ticks++;
    if (halt_target != nullptr) {
      std::exchange(halt_target, nullptr)->haltTree();  // once
    }
    return NodeStatus::SUCCESS;
  }
  BT::Tree* halt_target = nullptr;
  int ticks = 0;
};

/// A coroutine that ticks `*tree` (its own) from its first step.
class TicksItsTree : public BT::CoroActionNode {
 public:
  TicksItsTree(const std::string& name, const BT::NodeConfig& config)
      : BT::CoroActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    tree->tickOnce();
    return NodeStatus::SUCCESS;
  }
  BT::Tree* tree = nullptr;
};

class HaltDuringTick : public ::testing::Test {
 protected:
  HaltDuringTick() {
    factory.registerNodeType<Counted>("Counted");
    factory.registerNodeType<HaltsThenRuns>("HaltsThenRuns");
    factory.registerNodeType<HaltsThenSucceeds>("HaltsThenSucceeds");
    factory.registerNodeType<TicksItsTree>("TicksItsTree");
  }

  BT::Tree create(const std::string& body) {
    return factory.createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">" +
                                      body + "</BehaviorTree></root>");
  }

  template <typename T>
  static T* find(BT::Tree& tree) {
    T* found = nullptr;
    tree.applyVisitor([&found](BT::TreeNode* node) {
      if (auto* typed = dynamic_cast<T*>(node)) {
        found = typed;
      }
    });
    return found;
  }

  /// Makes the first change of the node named `node_name` to RUNNING halt
  /// the whole tree, from the node's status callback; `halted` records it.
  static BT::TreeNode::StatusChangeSubscriber haltOnFirstRunning(
      BT::Tree& tree, const std::string& node_name, bool& halted) {
    BT::TreeNode* node = nullptr;
    tree.applyVisitor([&](BT::TreeNode* each) {
      if (each->name() == node_name) {
        node = each;
      }
    });
    EXPECT_NE(node, nullptr) << node_name;
    if (node == nullptr) {
      return nullptr;
    }
    return node->subscribeToStatusChange(
        [&tree, &halted](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus to) {
          if (to == NodeStatus::RUNNING && !halted) {
            halted = true;
            tree.haltTree();
          }
        });
  }

  BT::BehaviorTreeFactory factory;
};

TEST_F(HaltDuringTick, SequencesAndFallbacksStartAgainFromTheirFirstChild) {
  // The first child completes, the second halts the tree and stays RUNNING:
  // the next tick starts again at the first child (it resumed at the second).
  for (const std::string control : {"Sequence", "AsyncSequence"}) {
    auto tree = create("<" + control + "><Counted/><HaltsThenRuns/></" + control + ">");
    find<HaltsThenRuns>(tree)->halt_target = &tree;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << control;
    if (control == "AsyncSequence") {
      EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << control;  // the yield
    }
    EXPECT_EQ(find<Counted>(tree)->ticks, 1) << control;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << control;
    EXPECT_EQ(find<Counted>(tree)->ticks, 2) << control;
  }
  for (const std::string control : {"Fallback", "AsyncFallback"}) {
    auto tree =
        create("<" + control + "><Inverter><Counted/></Inverter><HaltsThenRuns/></" +
               control + ">");
    find<HaltsThenRuns>(tree)->halt_target = &tree;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << control;
    if (control == "AsyncFallback") {
      EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << control;
    }
    EXPECT_EQ(find<Counted>(tree)->ticks, 1) << control;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << control;
    EXPECT_EQ(find<Counted>(tree)->ticks, 2) << control;
  }
}

TEST_F(HaltDuringTick, AHaltDuringAnEarlierChildLetsTheSequenceResumeAtTheRunningOne) {
  // As 4.x's member index did: the halt set it to 0, the completed child
  // moved it on to the child that returned RUNNING.
  for (const std::string control : {"Sequence", "Fallback"}) {
    const std::string first = control == "Sequence"
                                  ? "<HaltsThenSucceeds/>"
                                  : "<Inverter><HaltsThenSucceeds/></Inverter>";
    auto tree =
        create("<" + control + ">" + first + "<HaltsThenRuns/></" + control + ">");
    auto* halting = find<HaltsThenSucceeds>(tree);
    halting->halt_target = &tree;
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING) << control;
    halting->halt_target = nullptr;
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING) << control;
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING) << control;
    EXPECT_EQ(halting->ticks, 1) << control;
  }
}

TEST_F(HaltDuringTick, TheAsyncFormsYieldAfterTheHaltingChildAndGoOn) {
  // The halting child comes after one that completed: the yield after it
  // kept the halt's 0, and the next tick started again at the first child.
  for (const std::string control : {"AsyncSequence", "AsyncFallback"}) {
    const bool sequence = control == "AsyncSequence";
    const auto child = [sequence](const std::string& leaf) {
      return sequence ? leaf : "<Inverter>" + leaf + "</Inverter>";
    };
    auto tree =
        create("<" + control + ">" + child("<Counted/>") + child("<HaltsThenSucceeds/>") +
               "<HaltsThenRuns/></" + control + ">");
    auto* halting = find<HaltsThenSucceeds>(tree);
    halting->halt_target = &tree;
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << control;
    }
    EXPECT_EQ(find<Counted>(tree)->ticks, 1) << control;
    EXPECT_EQ(halting->ticks, 1) << control;
  }
}

TEST_F(HaltDuringTick, AHaltFromAStatusCallbackRestartsTheSequenceToo) {
  auto tree = create("<Sequence><Counted/><HaltsThenRuns name=\"run\"/></Sequence>");
  bool halted = false;
  auto subscription = haltOnFirstRunning(tree, "run", halted);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(halted);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(find<Counted>(tree)->ticks, 2);
}

TEST_F(HaltDuringTick, AParallelCountsOnlyTheSuccessesAfterTheHalt) {
  // The halt clears the first child's success: one success of two needed.
  auto tree = create(R"(<Parallel success_count="2" failure_count="1">
      <Counted/><HaltsThenRuns/><HaltsThenSucceeds/></Parallel>)");
  find<HaltsThenSucceeds>(tree)->halt_target = &tree;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  // The next tick ticks the first child again (the halt forgot it) and
  // succeeds with the last one.
  find<HaltsThenSucceeds>(tree)->halt_target = nullptr;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(find<Counted>(tree)->ticks, 2);
}

TEST_F(HaltDuringTick, ASleepHaltedByTheCallbackOfItsRunningSleepsItsWholeTime) {
  auto clock = std::make_shared<BT::ManualClock>();
  factory.setClock(clock);
  auto tree = create(R"(<Sequence><Sleep name="nap" msec="500"/></Sequence>)");
  bool halted = false;
  auto subscription = haltOnFirstRunning(tree, "nap", halted);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(halted);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // it returned SUCCESS: no timer
  clock->advance(std::chrono::milliseconds(499));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock->advance(std::chrono::milliseconds(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(HaltDuringTick, ATimeoutAndADelayHaltedByTheCallbackOfTheirRunningStartAgain) {
  // The halt cancelled the timer just armed: the Timeout never timed out,
  // the Delay waited for no timer until a later tick started another.
  auto clock = std::make_shared<BT::ManualClock>();
  factory.setClock(clock);
  for (const std::string node : {"Timeout msec", "Delay delay_msec"}) {
    const std::string id = node.substr(0, node.find(' '));
    auto tree =
        create("<" + node + "=\"100\" name=\"timed\"><HaltsThenRuns/></" + id + ">");
    bool halted = false;
    auto subscription = haltOnFirstRunning(tree, "timed", halted);
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING) << id;
    EXPECT_TRUE(halted) << id;
    clock->advance(std::chrono::milliseconds(100));
    auto* child = find<HaltsThenRuns>(tree);
    EXPECT_EQ(tree.tickOnce(),
              id == "Timeout" ? NodeStatus::FAILURE : NodeStatus::RUNNING)
        << id;
    // The Delay's child was ticked once its time was over.
    EXPECT_EQ(child->status(), id == "Timeout" ? NodeStatus::IDLE : NodeStatus::RUNNING)
        << id;
  }
}

TEST_F(HaltDuringTick, ACoroutineTickingItsOwnTreeIsALogicError) {
  // The nested tick reaches the coroutine while it runs: there is no
  // suspended coroutine to resume (Boost.Context asserted and aborted).
  auto tree = create("<Sequence><TicksItsTree name=\"coro\"/><Counted/></Sequence>");
  find<TicksItsTree>(tree)->tree = &tree;
  try {
    tree.tickOnce();
    ADD_FAILURE() << "no exception";
  } catch (const BT::NodeExecutionError& e) {
    EXPECT_NE(e.originalMessage().find("ticked while its coroutine runs"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
