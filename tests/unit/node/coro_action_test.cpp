// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// CoroActionNode: a coroutine that yields RUNNING and resumes on the next
// tick; halting it unwinds its stack.
#include <gtest/gtest.h>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

int g_live_guards = 0;

struct Guard {
  Guard() { g_live_guards++; }
  ~Guard() { g_live_guards--; }
  Guard(const Guard&) = delete;
  Guard& operator=(const Guard&) = delete;
};

// Yields `steps` times, then succeeds. A Guard lives on the coroutine stack.
class Stepper : public BT::CoroActionNode {
 public:
  Stepper(const std::string& name, const BT::NodeConfig& config)
      : BT::CoroActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("steps", 3, "yields")}; }

  NodeStatus tick() override {
    Guard guard;
    int steps = 0;
    static_cast<void>(getInput("steps", steps));
    for (int i = 0; i < steps; i++) {
      progress = i + 1;
      setStatusRunningAndYield();
    }
    completions++;
    return NodeStatus::SUCCESS;
  }

  int progress = 0;
  int completions = 0;
};

class ThrowsAfterYield : public BT::CoroActionNode {
 public:
  ThrowsAfterYield(const std::string& name, const BT::NodeConfig& config)
      : BT::CoroActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    Guard guard;
    setStatusRunningAndYield();
    throw std::runtime_error("coroutine failure");
  }
};

// Code ported from 4.x, where a halt discarded the stack without unwinding,
// may catch everything around a yield. The halt's unwinding must get through
// whatever the catch block does.
class CatchesEverything : public BT::CoroActionNode {
 public:
  enum class Then { ReturnFailure, YieldAgain, ThrowAnother };
  CatchesEverything(const std::string& name, const BT::NodeConfig& config)
      : BT::CoroActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    Guard guard;
    try {
      setStatusRunningAndYield();
    } catch (...) {
      caught++;
      switch (then) {
        case Then::ReturnFailure:
          return NodeStatus::FAILURE;
        case Then::YieldAgain:
          setStatusRunningAndYield();
          break;
        case Then::ThrowAnother:
          throw std::runtime_error("not the halt");
      }
    }
    after_catch++;
    return NodeStatus::SUCCESS;
  }
  Then then = Then::ReturnFailure;
  int caught = 0;
  int after_catch = 0;
};

BT::BehaviorTreeFactory makeFactory() {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.registerNodeType<Stepper>("Stepper");
  factory.registerNodeType<ThrowsAfterYield>("ThrowsAfterYield");
  factory.registerNodeType<CatchesEverything>("CatchesEverything");
  return factory;
}

}  // namespace

TEST(CoroActionNode, YieldsRunningAndResumesWhereItStopped) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Stepper name="s" steps="3"/>)"));
  auto* node = canopy_test::findNode<Stepper>(tree, "s");
  // tick 1-3: RUNNING after each yield (progress 1, 2, 3); tick 4: SUCCESS
  for (int tick = 1; tick <= 3; tick++) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << tick;
    EXPECT_EQ(node->progress, tick);
    EXPECT_EQ(g_live_guards, 1);  // the stack is alive between ticks
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node->completions, 1);
  EXPECT_EQ(g_live_guards, 0);
  // a new activation starts from the beginning
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->progress, 1);
  tree.haltTree();
}

TEST(CoroActionNode, HaltUnwindsTheCoroutineStack) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Stepper name="s" steps="5"/>)"));
  // tick 1-2: RUNNING; then halt: the Guard on the coroutine stack is destroyed
  tree.tickExactlyOnce();
  tree.tickExactlyOnce();
  EXPECT_EQ(g_live_guards, 1);
  tree.haltTree();
  EXPECT_EQ(g_live_guards, 0);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  // restarting runs from the beginning
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(canopy_test::findNode<Stepper>(tree, "s")->progress, 1);
}

TEST(CoroActionNode, ReactiveParentInterruptsIt) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <ReactiveSequence>
      <TestCondition name="ok"/>
      <Stepper name="s" steps="10"/>
    </ReactiveSequence>)"));
  auto* ok = canopy_test::findNode<canopy_test::TestCondition>(tree, "ok");
  // tick 1: ok SUCCESS, s RUNNING; tick 2: ok FAILURE -> s halted, FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  ok->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(g_live_guards, 0);
  EXPECT_EQ(canopy_test::findNode<Stepper>(tree, "s")->status(), NodeStatus::IDLE);
}

TEST(CoroActionNode, ExceptionInsideTheCoroutine_IsWrappedOnTheTickThread) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<ThrowsAfterYield name="t"/>)"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  try {
    tree.tickExactlyOnce();
    FAIL() << "expected an exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_name, "t");
    EXPECT_EQ(err.originalMessage(), "coroutine failure");
  }
  EXPECT_EQ(g_live_guards, 0);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // usable again
  tree.haltTree();
}

TEST(CoroActionNode, PreConditionsApply) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<Sequence><Script code="skip := true"/><Stepper name="s" _skipIf="skip"/></Sequence>)"));
  // the Script succeeds, the skipped coroutine never starts
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<Stepper>(tree, "s")->progress, 0);
  EXPECT_EQ(g_live_guards, 0);
}

TEST(CoroActionNode, DestroyingARunningTree_ReleasesTheCoroutine) {
  {
    auto factory = makeFactory();
    auto tree = factory.createTreeFromText(mainTree(R"(<Stepper steps="4"/>)"));
    tree.tickExactlyOnce();
    EXPECT_EQ(g_live_guards, 1);
  }
  EXPECT_EQ(g_live_guards, 0);
}

TEST(CoroActionNode, HaltGetsThroughATickThatCatchesEverything) {
  using Then = CatchesEverything::Then;
  for (Then then : {Then::ReturnFailure, Then::YieldAgain, Then::ThrowAnother}) {
    SCOPED_TRACE(static_cast<int>(then));
    auto factory = makeFactory();
    auto tree = factory.createTreeFromText(mainTree(R"(<CatchesEverything name="c"/>)"));
    auto* node = canopy_test::findNode<CatchesEverything>(tree, "c");
    node->then = then;
    std::vector<NodeStatus> seen;
    auto subscriber = node->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
          seen.push_back(status);
        });
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(g_live_guards, 1);
    // Before: the catch block's way out left the fiber nothing to switch back
    // to, and the process crashed.
    tree.haltTree();
    EXPECT_EQ(node->caught, 1);
    EXPECT_EQ(node->after_catch, 0);
    EXPECT_EQ(g_live_guards, 0);
    EXPECT_EQ(node->status(), NodeStatus::IDLE);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back(), NodeStatus::IDLE);
    // The node works again, and completes normally.
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(node->caught, 1);
    EXPECT_EQ(node->after_catch, 1);
    EXPECT_EQ(g_live_guards, 0);
  }
}

TEST(CoroActionNode, DestroyingItWhileATickThatCatchesEverythingIsSuspended) {
  {
    auto factory = makeFactory();
    auto tree = factory.createTreeFromText(mainTree(R"(<CatchesEverything/>)"));
    tree.tickExactlyOnce();
    EXPECT_EQ(g_live_guards, 1);
  }
  EXPECT_EQ(g_live_guards, 0);
}

TEST(CoroActionNode, WhileTurningFalse_HaltsTheSuspendedCoroutine) {
  // Resumed ticks skipped the pre-conditions: `_while` never interrupted it.
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<Stepper name="s" steps="5" _while="go" _onHalted="halted := true"/>)"));
  auto blackboard = tree.rootBlackboard();
  blackboard->set("go", true);
  blackboard->set("halted", false);
  auto* node = canopy_test::findNode<Stepper>(tree, "s");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->progress, 2);
  blackboard->set("go", false);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(node->progress, 2);  // not resumed
  EXPECT_EQ(g_live_guards, 0);   // unwound
  EXPECT_EQ(node->status(), NodeStatus::IDLE);
  EXPECT_TRUE(blackboard->get<bool>("halted"));
  // True again: a new activation from the beginning.
  blackboard->set("go", true);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->progress, 1);
  tree.haltTree();
}

TEST(CoroActionNode, PostTickHookSeesEveryRunningTick_AndItsSubstituteUnwindsTheCoroutine) {
  // 11 §2 step 6: the post-tick callback runs after every tick with its
  // result, as for a StatefulActionNode. It ran inside the coroutine, so
  // only when tick() returned: a suspended tick skipped it.
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Stepper name="s" steps="3"/>)"));
  auto* node = canopy_test::findNode<Stepper>(tree, "s");
  std::vector<NodeStatus> seen;
  NodeStatus substitute = NodeStatus::IDLE;  // IDLE: no substitution
  node->setPostTickFunction([&](BT::TreeNode&, NodeStatus status) {
    seen.push_back(status);
    return substitute;
  });
  // tick | coroutine  | post-tick hook sees | result
  //  1-3 | yields     | RUNNING             | RUNNING
  //  4   | returns    | SUCCESS             | SUCCESS
  for (int tick = 1; tick <= 3; tick++) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << tick;
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(seen, (std::vector<NodeStatus>{NodeStatus::RUNNING, NodeStatus::RUNNING,
                                           NodeStatus::RUNNING, NodeStatus::SUCCESS}));
  // A substitute on a suspended tick ends the run: the stack is unwound.
  seen.clear();
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(g_live_guards, 1);
  substitute = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(g_live_guards, 0);
  EXPECT_EQ(node->completions, 1);
  EXPECT_EQ(seen, (std::vector<NodeStatus>{NodeStatus::RUNNING, NodeStatus::RUNNING}));
}
