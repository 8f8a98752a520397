// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of ReactiveSequence and ReactiveFallback (spec 03 §1.4-§1.5),
// including the single-RUNNING-child rule and EnableException().
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/controls/reactive_fallback.h"
#include "behaviortree_cpp/controls/reactive_sequence.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::mainTree;
using canopy_test::SyncAction;
using canopy_test::TestCondition;

class IdleNode : public BT::SyncActionNode {
 public:
  IdleNode(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus executeTick() override { return NodeStatus::IDLE; }
  NodeStatus tick() override { return NodeStatus::IDLE; }
};

class ReactiveFixture : public ::testing::Test {
 protected:
  ReactiveFixture() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<IdleNode>("IdleNode");
  }
  ~ReactiveFixture() override {
    // The flags are process-wide: never leak an enabled flag to other tests.
    BT::ReactiveSequence::EnableException(false);
    BT::ReactiveFallback::EnableException(false);
  }

  BT::Tree create(const std::string& body) {
    return factory.createTreeFromText(mainTree(body), bb);
  }

  static NodeStatus status(BT::Tree& tree, const std::string& name) {
    auto* node = findNode<BT::TreeNode>(tree, name);
    EXPECT_NE(node, nullptr) << name;
    return node ? node->status() : NodeStatus::IDLE;
  }

  BT::BehaviorTreeFactory factory;
  BT::Blackboard::Ptr bb = BT::Blackboard::create();
};

void expectNodeError(const std::function<void()>& fn, const std::string& failed_node,
                     const std::string& text) {
  try {
    fn();
    ADD_FAILURE() << "no exception thrown";
  } catch (const BT::NodeExecutionError& e) {
    EXPECT_EQ(e.failedNode().node_name, failed_node) << e.what();
    EXPECT_NE(e.originalMessage().find(text), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected NodeExecutionError, got: " << e.what();
  }
}

using ReactiveSequence = ReactiveFixture;
using ReactiveFallback = ReactiveFixture;

constexpr const char* kCondThenAction = R"(
  <ReactiveSequence name="rs">
    <TestCondition name="C1"/><TestCondition name="C2"/><AsyncAction name="A"/>
  </ReactiveSequence>)";

// -------------------------------------------------------- ReactiveSequence

TEST_F(ReactiveSequence, ReticksConditionsEveryTick_WhenActionRunning) {
  auto tree = create(kCondThenAction);
  auto* c1 = findNode<TestCondition>(tree, "C1");
  auto* c2 = findNode<TestCondition>(tree, "C2");
  auto* a = findNode<AsyncAction>(tree, "A");
  // tick | rs      | C1      | C2      | A
  //  1   | RUNNING | IDLE    | IDLE    | RUNNING (conditions reset while A runs)
  //  2   | RUNNING | IDLE    | IDLE    | RUNNING (C1, C2 ticked again)
  //  3   | RUNNING | IDLE    | IDLE    | RUNNING
  //  4   | SUCCESS | IDLE    | IDLE    | SUCCESS -> IDLE
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << i;
    EXPECT_EQ(c1->ticks, i);
    EXPECT_EQ(c2->ticks, i);
    EXPECT_EQ(status(tree, "C1"), NodeStatus::IDLE);
    EXPECT_EQ(status(tree, "C2"), NodeStatus::IDLE);
    EXPECT_EQ(status(tree, "A"), NodeStatus::RUNNING);
  }
  EXPECT_EQ(a->starts, 1);
  EXPECT_EQ(a->runnings, 2);
  a->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c1->ticks, 4);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(a->halts, 0);
}

TEST_F(ReactiveSequence, HaltsRunningAction_WhenEarlierConditionFails) {
  auto tree = create(kCondThenAction);
  auto* c2 = findNode<TestCondition>(tree, "C2");
  auto* a = findNode<AsyncAction>(tree, "A");
  // tick | rs      | C1      | C2      | A
  //  1   | RUNNING | SUCCESS | SUCCESS | RUNNING
  //  2   | RUNNING | SUCCESS | SUCCESS | RUNNING
  //  3   | FAILURE | SUCCESS | FAILURE | halted -> IDLE
  //  4   | RUNNING | SUCCESS | SUCCESS | RUNNING (onStart again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c2->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "C2"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "rs"), NodeStatus::IDLE);

  c2->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->starts, 2);
}

TEST_F(ReactiveSequence, ReturnsFailureWithoutTickingLater_WhenFirstChildFails) {
  auto tree = create(kCondThenAction);
  findNode<TestCondition>(tree, "C1")->result = NodeStatus::FAILURE;
  // tick | rs      | C1      | C2 | A
  //  1   | FAILURE | FAILURE | -  | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<TestCondition>(tree, "C2")->ticks, 0);
  EXPECT_EQ(findNode<AsyncAction>(tree, "A")->starts, 0);
  EXPECT_EQ(status(tree, "C1"), NodeStatus::IDLE);
}

TEST_F(ReactiveSequence, ReturnsSuccessAndResetsChildren_WhenAllSucceed) {
  auto tree = create(R"(
    <ReactiveSequence name="rs"><TestCondition name="C1"/><SyncAction name="B"/>
        </ReactiveSequence>)");
  // tick | rs      | C1      | B
  //  1   | SUCCESS | SUCCESS | SUCCESS (all reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "C1"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "B"), NodeStatus::IDLE);
}

TEST_F(ReactiveSequence, PassesOverSkippedChildAndReevaluatesIt_WhenChildSkipped) {
  bb->set("skip", true);
  auto tree = create(R"(
    <ReactiveSequence name="rs">
      <TestCondition name="K" _skipIf="skip"/><AsyncAction name="A"/>
    </ReactiveSequence>)");
  auto* k = findNode<TestCondition>(tree, "K");
  auto* a = findNode<AsyncAction>(tree, "A");
  // tick | rs      | K                 | A
  //  1   | RUNNING | SKIPPED (IDLE)    | RUNNING
  //  2   | RUNNING | SUCCESS (skip off)| RUNNING
  //  3   | FAILURE | FAILURE           | halted
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(k->ticks, 0);
  EXPECT_EQ(status(tree, "K"), NodeStatus::IDLE);
  bb->set("skip", false);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(k->ticks, 1);
  k->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->halts, 1);
}

TEST_F(ReactiveSequence, ReturnsSkippedAndGoesBackToIdle_WhenAllChildrenSkipped) {
  auto tree = create(R"(
    <ReactiveSequence name="rs">
      <TestCondition name="K1" _skipIf="true"/><SyncAction name="K2" _skipIf="true"/>
    </ReactiveSequence>)");
  // tick | rs                | K1, K2
  //  1   | SKIPPED (-> IDLE) | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "rs"), NodeStatus::IDLE);
}

TEST_F(ReactiveSequence, ReturnsSuccess_WhenSomeChildrenSkippedAndOthersSucceed) {
  auto tree = create(R"(
    <ReactiveSequence name="rs">
      <TestCondition name="K" _skipIf="true"/><SyncAction name="B"/>
    </ReactiveSequence>)");
  // tick | rs      | K       | B
  //  1   | SUCCESS | SKIPPED | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(ReactiveSequence,
       ResetsCompletedEarlierChildAndHaltsLaterOne_WhenEarlierChildRuns) {
  auto tree = create(R"(
    <ReactiveSequence name="rs"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveSequence>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  auto* a2 = findNode<AsyncAction>(tree, "A2");
  a1->result = NodeStatus::SUCCESS;
  // tick | rs      | A1                      | A2
  //  1   | RUNNING | SUCCESS -> reset IDLE   | RUNNING
  //  2   | RUNNING | RUNNING (onStart again) | halted -> IDLE
  //  3   | RUNNING | SUCCESS (onRunning)     | RUNNING (onStart again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "A1"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "A2"), NodeStatus::RUNNING);

  a1->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // no throw: flag disabled
  EXPECT_EQ(a1->starts, 2);
  EXPECT_EQ(a2->halts, 1);
  EXPECT_EQ(status(tree, "A2"), NodeStatus::IDLE);

  a1->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a1->runnings, 1);
  EXPECT_EQ(a2->starts, 2);
}

TEST_F(ReactiveSequence, HaltsRunningChildAndChildrenGoIdle_WhenTreeHalted) {
  auto tree = create(kCondThenAction);
  auto* a = findNode<AsyncAction>(tree, "A");
  // tick | rs      | C1, C2  | A
  //  1   | RUNNING | SUCCESS | RUNNING
  // halt | IDLE    | IDLE    | IDLE (halted once)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(status(tree, "rs"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
}

TEST_F(ReactiveSequence, DoesNotThrowByDefault_WhenRunningChildChanges) {
  auto tree = create(R"(
    <ReactiveSequence name="rs"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveSequence>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  // tick | rs      | A1      | A2
  //  1   | RUNNING | RUNNING | IDLE
  //  2   | RUNNING | SUCCESS | RUNNING (hand-over; accepted while the flag is off)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a1->result = NodeStatus::SUCCESS;
  EXPECT_NO_THROW(EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING));
}

TEST_F(ReactiveSequence, ThrowsOnHandOver_WhenExceptionEnabled) {
  BT::ReactiveSequence::EnableException(true);
  auto tree = create(R"(
    <ReactiveSequence name="rs"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveSequence>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  // tick | rs      | A1      | A2
  //  1   | RUNNING | RUNNING | IDLE       (running_child = 0)
  //  2   | throws  | SUCCESS | RUNNING    (index 1 != 0)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a1->result = NodeStatus::SUCCESS;
  expectNodeError(
      [&] { tree.tickExactlyOnce(); }, "rs",
      "[ReactiveSequence]: only a single child can return RUNNING.\n"
      "This throw can be disabled with ReactiveSequence::EnableException(false)");
}

TEST_F(ReactiveSequence, ThrowsWhenEarlierChildRunsAgain_WhenExceptionEnabled) {
  BT::ReactiveSequence::EnableException(true);
  auto tree = create(R"(
    <ReactiveSequence name="rs"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveSequence>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  a1->result = NodeStatus::SUCCESS;
  // tick | rs      | A1      | A2
  //  1   | RUNNING | SUCCESS | RUNNING   (running_child = 1)
  //  2   | throws  | RUNNING | -         (index 0 != 1)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a1->result = NodeStatus::RUNNING;
  expectNodeError([&] { tree.tickExactlyOnce(); }, "rs",
                  "only a single child can return RUNNING");
}

TEST_F(ReactiveSequence, DoesNotThrowForSameRunningChild_WhenExceptionEnabled) {
  BT::ReactiveSequence::EnableException(true);
  auto tree = create(kCondThenAction);
  // tick | rs      | C1, C2  | A
  //  1-3 | RUNNING | SUCCESS | RUNNING (always index 2)
  for (int i = 0; i < 3; ++i) {
    EXPECT_NO_THROW(EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING));
  }
}

TEST_F(ReactiveSequence, ForgetsRunningChild_WhenNewActivationStarts) {
  BT::ReactiveSequence::EnableException(true);
  auto tree = create(R"(
    <ReactiveSequence name="rs"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveSequence>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  auto* a2 = findNode<AsyncAction>(tree, "A2");
  // tick | rs      | A1      | A2
  //  1   | RUNNING | RUNNING | IDLE     (running_child = 0)
  // halt | IDLE    | IDLE    | IDLE     (running_child forgotten)
  //  2   | RUNNING | SUCCESS | RUNNING  (running_child = 1; no throw)
  //  3   | SUCCESS | SUCCESS | SUCCESS
  //  4   | RUNNING | RUNNING | IDLE     (fresh activation: running_child = 0; no throw)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  a1->result = NodeStatus::SUCCESS;
  EXPECT_NO_THROW(EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING));
  a2->result = NodeStatus::SUCCESS;
  EXPECT_NO_THROW(EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS));
  a1->result = NodeStatus::RUNNING;
  EXPECT_NO_THROW(EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING));
}

TEST_F(ReactiveSequence, FlagIsIndependentOfReactiveFallback_WhenOnlyOneEnabled) {
  BT::ReactiveSequence::EnableException(true);
  auto tree = create(R"(
    <ReactiveFallback name="rf"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveFallback>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  // tick | rf      | A1      | A2
  //  1   | RUNNING | RUNNING | IDLE
  //  2   | RUNNING | FAILURE | RUNNING (ReactiveFallback flag still off)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a1->result = NodeStatus::FAILURE;
  EXPECT_NO_THROW(EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING));
}

TEST_F(ReactiveSequence, ThrowsLogicError_WhenChildReturnsIdle) {
  auto tree = create(R"(<ReactiveSequence name="rs"><IdleNode/></ReactiveSequence>)");
  // tick | rs     | IdleNode
  //  1   | throws | IDLE
  expectNodeError([&] { tree.tickExactlyOnce(); }, "rs", "should not return IDLE");
}

TEST_F(ReactiveSequence, ReevaluatesConditionBetweenSteps_WhenChildIsAsyncSequence) {
  auto tree = create(R"(
    <ReactiveSequence name="rs">
      <TestCondition name="C"/>
      <AsyncSequence name="steps">
        <SyncAction name="S1"/><SyncAction name="S2"/><SyncAction name="S3"/>
      </AsyncSequence>
    </ReactiveSequence>)");
  auto* c = findNode<TestCondition>(tree, "C");
  // tick (exactly once) | rs      | C       | steps   | S1..S3
  //  1                  | RUNNING | SUCCESS | RUNNING | S1 done
  //  2                  | RUNNING | SUCCESS | RUNNING | S2 done
  //  3                  | FAILURE | FAILURE | halted  | S3 never ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(c->ticks, 3);
  EXPECT_EQ(findNode<SyncAction>(tree, "S2")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "S3")->ticks, 0);
  EXPECT_EQ(status(tree, "steps"), NodeStatus::IDLE);

  // tickOnce re-ticks the root on each wake-up: C evaluated once per step.
  // tickOnce | rs      | C (ticks +3) | steps: SUCCESS
  c->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c->ticks, 6);
  EXPECT_EQ(findNode<SyncAction>(tree, "S3")->ticks, 1);
}

// -------------------------------------------------------- ReactiveFallback

constexpr const char* kFallbackCondAction = R"(
  <ReactiveFallback name="rf">
    <TestCondition name="C1"/><TestCondition name="C2"/><AsyncAction name="A"/>
  </ReactiveFallback>)";

TEST_F(ReactiveFallback, ReticksConditionsEveryTick_WhenActionRunning) {
  auto tree = create(kFallbackCondAction);
  auto* c1 = findNode<TestCondition>(tree, "C1");
  auto* c2 = findNode<TestCondition>(tree, "C2");
  auto* a = findNode<AsyncAction>(tree, "A");
  c1->result = NodeStatus::FAILURE;
  c2->result = NodeStatus::FAILURE;
  // tick | rf      | C1      | C2      | A
  //  1   | RUNNING | IDLE    | IDLE    | RUNNING (failed conditions reset)
  //  2   | RUNNING | IDLE    | IDLE    | RUNNING (C1, C2 ticked again)
  //  3   | FAILURE | IDLE    | IDLE    | FAILURE -> IDLE
  for (int i = 1; i <= 2; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << i;
    EXPECT_EQ(c1->ticks, i);
    EXPECT_EQ(c2->ticks, i);
    EXPECT_EQ(status(tree, "C1"), NodeStatus::IDLE);
    EXPECT_EQ(status(tree, "A"), NodeStatus::RUNNING);
  }
  EXPECT_EQ(a->starts, 1);
  EXPECT_EQ(a->runnings, 1);
  a->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(a->halts, 0);
}

TEST_F(ReactiveFallback, HaltsRunningAction_WhenEarlierConditionSucceeds) {
  auto tree = create(kFallbackCondAction);
  auto* c1 = findNode<TestCondition>(tree, "C1");
  auto* c2 = findNode<TestCondition>(tree, "C2");
  auto* a = findNode<AsyncAction>(tree, "A");
  c1->result = NodeStatus::FAILURE;
  c2->result = NodeStatus::FAILURE;
  // tick | rf      | C1      | C2      | A
  //  1   | RUNNING | FAILURE | FAILURE | RUNNING
  //  2   | SUCCESS | FAILURE | SUCCESS | halted -> IDLE
  //  3   | RUNNING | FAILURE | FAILURE | RUNNING (onStart again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c2->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "C2"), NodeStatus::IDLE);
  c2->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->starts, 2);
}

TEST_F(ReactiveFallback, ReturnsSuccessWithoutTickingLater_WhenFirstChildSucceeds) {
  auto tree = create(kFallbackCondAction);
  // tick | rf      | C1      | C2 | A
  //  1   | SUCCESS | SUCCESS | -  | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<TestCondition>(tree, "C2")->ticks, 0);
  EXPECT_EQ(findNode<AsyncAction>(tree, "A")->starts, 0);
}

TEST_F(ReactiveFallback, ReturnsFailureAndResetsChildren_WhenAllFail) {
  auto tree = create(R"(
    <ReactiveFallback name="rf"><TestCondition name="C1"/><SyncAction name="B"/>
        </ReactiveFallback>)");
  findNode<TestCondition>(tree, "C1")->result = NodeStatus::FAILURE;
  findNode<SyncAction>(tree, "B")->result = NodeStatus::FAILURE;
  // tick | rf      | C1      | B
  //  1   | FAILURE | FAILURE | FAILURE (all reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "C1"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "B"), NodeStatus::IDLE);
}

TEST_F(ReactiveFallback, PassesOverSkippedChild_WhenChildSkipped) {
  auto tree = create(R"(
    <ReactiveFallback name="rf">
      <TestCondition name="K" _skipIf="true"/><SyncAction name="B"/>
    </ReactiveFallback>)");
  auto* b = findNode<SyncAction>(tree, "B");
  b->result = NodeStatus::FAILURE;
  // tick | rf      | K       | B
  //  1   | FAILURE | SKIPPED | FAILURE
  //  2   | SUCCESS | SKIPPED | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  b->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(ReactiveFallback, ReturnsSkippedAndGoesBackToIdle_WhenAllChildrenSkipped) {
  auto tree = create(R"(
    <ReactiveFallback name="rf">
      <TestCondition name="K1" _skipIf="true"/><SyncAction name="K2" _skipIf="true"/>
    </ReactiveFallback>)");
  // tick | rf                | K1, K2
  //  1   | SKIPPED (-> IDLE) | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "rf"), NodeStatus::IDLE);
}

TEST_F(ReactiveFallback, ResetsFailedEarlierChildAndHaltsLaterOne_WhenEarlierChildRuns) {
  auto tree = create(R"(
    <ReactiveFallback name="rf"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveFallback>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  auto* a2 = findNode<AsyncAction>(tree, "A2");
  a1->result = NodeStatus::FAILURE;
  // tick | rf      | A1                      | A2
  //  1   | RUNNING | FAILURE -> reset IDLE   | RUNNING
  //  2   | RUNNING | RUNNING (onStart again) | halted -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "A1"), NodeStatus::IDLE);
  a1->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a1->starts, 2);
  EXPECT_EQ(a2->halts, 1);
  EXPECT_EQ(status(tree, "A2"), NodeStatus::IDLE);
}

TEST_F(ReactiveFallback, HaltsRunningChild_WhenTreeHalted) {
  auto tree = create(R"(
    <ReactiveFallback name="rf"><TestCondition name="C"/><AsyncAction name="A"/>
        </ReactiveFallback>)");
  findNode<TestCondition>(tree, "C")->result = NodeStatus::FAILURE;
  // tick | rf      | C       | A
  //  1   | RUNNING | FAILURE | RUNNING
  // halt | IDLE    | IDLE    | IDLE (halted)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(findNode<AsyncAction>(tree, "A")->halts, 1);
  EXPECT_EQ(status(tree, "rf"), NodeStatus::IDLE);
}

TEST_F(ReactiveFallback, ThrowsOnHandOver_WhenExceptionEnabled) {
  BT::ReactiveFallback::EnableException(true);
  auto tree = create(R"(
    <ReactiveFallback name="rf"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveFallback>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  // tick | rf      | A1      | A2
  //  1   | RUNNING | RUNNING | IDLE
  //  2   | throws  | FAILURE | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a1->result = NodeStatus::FAILURE;
  expectNodeError(
      [&] { tree.tickExactlyOnce(); }, "rf",
      "[ReactiveFallback]: only a single child can return RUNNING.\n"
      "This throw can be disabled with ReactiveFallback::EnableException(false)");
}

TEST_F(ReactiveFallback, DoesNotThrowByDefault_WhenRunningChildChanges) {
  auto tree = create(R"(
    <ReactiveFallback name="rf"><AsyncAction name="A1"/><AsyncAction name="A2"/>
        </ReactiveFallback>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  // tick | rf      | A1      | A2
  //  1   | RUNNING | RUNNING | IDLE
  //  2   | RUNNING | FAILURE | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a1->result = NodeStatus::FAILURE;
  EXPECT_NO_THROW(EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING));
}

TEST_F(ReactiveFallback, ThrowsLogicError_WhenChildReturnsIdle) {
  auto tree = create(R"(<ReactiveFallback name="rf"><IdleNode/></ReactiveFallback>)");
  // tick | rf     | IdleNode
  //  1   | throws | IDLE
  expectNodeError([&] { tree.tickExactlyOnce(); }, "rf", "should not return IDLE");
}

}  // namespace
