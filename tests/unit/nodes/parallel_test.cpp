// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of Parallel and ParallelAll (spec 03 §2), thresholds included
// (negative ones resolved as max(N + v + 1, 0)).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/controls/parallel_all_node.h"
#include "behaviortree_cpp/controls/parallel_node.h"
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

class ParallelFixture : public ::testing::Test {
 protected:
  ParallelFixture() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<IdleNode>("IdleNode");
  }

  BT::Tree create(const std::string& body) {
    return factory.createTreeFromText(mainTree(body));
  }

  /// <`id` name="par" attrs> with three AsyncAction children A1, A2, A3.
  BT::Tree createThree(const std::string& id, const std::string& attrs = "") {
    return create("<" + id + " name=\"par\" " + attrs +
                  "><AsyncAction name=\"A1\"/><AsyncAction name=\"A2\"/>"
                  "<AsyncAction name=\"A3\"/></" +
                  id + ">");
  }

  void bind(BT::Tree& tree) {
    a1 = findNode<AsyncAction>(tree, "A1");
    a2 = findNode<AsyncAction>(tree, "A2");
    a3 = findNode<AsyncAction>(tree, "A3");
    ASSERT_NE(a1, nullptr);
    ASSERT_NE(a2, nullptr);
    ASSERT_NE(a3, nullptr);
  }

  static NodeStatus status(BT::Tree& tree, const std::string& name) {
    auto* node = findNode<BT::TreeNode>(tree, name);
    EXPECT_NE(node, nullptr) << name;
    return node ? node->status() : NodeStatus::IDLE;
  }

  BT::BehaviorTreeFactory factory;
  AsyncAction* a1 = nullptr;
  AsyncAction* a2 = nullptr;
  AsyncAction* a3 = nullptr;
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

using Parallel = ParallelFixture;
using ParallelAll = ParallelFixture;

// ---------------------------------------------------------------- Parallel

TEST_F(Parallel, ReturnsSuccessWithoutRetickingCompleted_WhenAllSucceedWithDefaults) {
  auto tree = createThree("Parallel");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | RUNNING | RUNNING | RUNNING
  //  2   | RUNNING | SUCCESS | RUNNING | RUNNING
  //  3   | SUCCESS | (not ticked) SUCCESS | SUCCESS | SUCCESS  -> all IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a1->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "A1"), NodeStatus::SUCCESS);
  a2->result = NodeStatus::SUCCESS;
  a3->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a1->runnings, 1);
  EXPECT_EQ(a2->runnings, 2);
  for (const char* name : {"A1", "A2", "A3", "par"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
  EXPECT_EQ(a1->halts + a2->halts + a3->halts, 0);
}

TEST_F(Parallel, FailsAndHaltsRunningChildren_WhenFirstFailureWithDefaults) {
  auto tree = createThree("Parallel");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  // tick | par     | A1             | A2      | A3
  //  1   | RUNNING | RUNNING        | RUNNING | RUNNING
  //  2   | FAILURE | RUNNING->halted| FAILURE | not ticked, halted
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a2->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a1->runnings, 1);
  EXPECT_EQ(a1->halts, 1);
  EXPECT_EQ(a2->halts, 0);
  EXPECT_EQ(a3->runnings, 0);
  EXPECT_EQ(a3->halts, 1);
  for (const char* name : {"A1", "A2", "A3"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
}

TEST_F(Parallel, SucceedsAndHaltsOthers_WhenSuccessCountIsOne) {
  auto tree = createThree("Parallel", "success_count=\"1\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  // tick | par     | A1              | A2      | A3
  //  1   | RUNNING | RUNNING         | RUNNING | RUNNING
  //  2   | SUCCESS | RUNNING->halted | SUCCESS | not ticked, halted
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a2->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a1->halts, 1);
  EXPECT_EQ(a3->halts, 1);
  EXPECT_EQ(a3->runnings, 0);
}

TEST_F(Parallel, DoesNotTickLaterChildren_WhenThresholdReachedEarlyInTick) {
  auto tree = create(R"(
    <Parallel name="par" success_count="1">
      <SyncAction name="S"/><AsyncAction name="A2"/>
    </Parallel>)");
  // tick | par     | S       | A2
  //  1   | SUCCESS | SUCCESS | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<AsyncAction>(tree, "A2")->starts, 0);
}

TEST_F(Parallel, NeedsAllButOne_WhenSuccessCountIsMinusTwo) {
  auto tree = createThree("Parallel", "success_count=\"-2\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  // tick | par     | A1      | A2              | A3
  //  1   | RUNNING | RUNNING | RUNNING         | RUNNING
  //  2   | RUNNING | SUCCESS | RUNNING         | RUNNING
  //  3   | SUCCESS | -       | RUNNING->halted | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  auto* par = findNode<BT::ParallelNode>(tree, "par");
  ASSERT_NE(par, nullptr);
  EXPECT_EQ(par->successThreshold(), 2u);
  EXPECT_EQ(par->failureThreshold(), 1u);
  a1->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a3->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a2->halts, 1);
}

TEST_F(Parallel, FailsOnSecondFailure_WhenFailureCountIsTwo) {
  auto tree = createThree("Parallel", "success_count=\"1\" failure_count=\"2\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::FAILURE;
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | FAILURE | RUNNING | RUNNING
  //  2   | FAILURE | -       | FAILURE | not ticked, halted
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "A1"), NodeStatus::FAILURE);
  a2->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a1->starts, 1);
  EXPECT_EQ(a1->runnings, 0);
  EXPECT_EQ(a3->runnings, 0);
  EXPECT_EQ(a3->halts, 1);
}

TEST_F(Parallel, FailsOnlyWhenAllFail_WhenFailureCountIsMinusOne) {
  auto tree = createThree("Parallel", "success_count=\"1\" failure_count=\"-1\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::FAILURE;
  a2->result = NodeStatus::FAILURE;
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | FAILURE | FAILURE | RUNNING
  //  2   | FAILURE | -       | -       | FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(findNode<BT::ParallelNode>(tree, "par")->failureThreshold(), 3u);
  a3->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(Parallel, SucceedsDespiteFailures_WhenFailureCountNotReached) {
  auto tree = createThree("Parallel", "success_count=\"1\" failure_count=\"-1\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::FAILURE;
  a2->result = NodeStatus::FAILURE;
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | FAILURE | FAILURE | RUNNING
  //  2   | SUCCESS | -       | -       | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a3->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Parallel, FailsAtOnce_WhenSuccessBecomesImpossible) {
  auto tree = createThree("Parallel", "failure_count=\"3\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::FAILURE;
  // tick | par     | A1      | A2         | A3
  //  1   | FAILURE | FAILURE | not ticked | not ticked  (S = 3 unreachable)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a2->starts, 0);
  EXPECT_EQ(a3->starts, 0);
}

TEST_F(Parallel, FailsRightAfterFirstChild_WhenFailureCountIsZero) {
  auto tree = createThree("Parallel", "failure_count=\"0\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  // tick | par     | A1              | A2, A3
  //  1   | FAILURE | RUNNING->halted | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a1->starts, 1);
  EXPECT_EQ(a1->halts, 1);
  EXPECT_EQ(a2->starts, 0);
  EXPECT_EQ(a3->starts, 0);
}

TEST_F(Parallel, Succeeds_WhenFailureCountZeroButFirstChildSatisfiesSuccess) {
  auto tree = create(R"(
    <Parallel name="par" success_count="1" failure_count="0">
      <SyncAction name="S"/><AsyncAction name="A2"/>
    </Parallel>)");
  // tick | par     | S       | A2
  //  1   | SUCCESS | SUCCESS | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Parallel, SucceedsAfterFirstChild_WhenNegativeSuccessCountBelowMinusN) {
  auto tree = createThree("Parallel", "success_count=\"-5\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  // S = max(3 - 5 + 1, 0) = 0
  // tick | par     | A1              | A2, A3
  //  1   | SUCCESS | RUNNING->halted | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<BT::ParallelNode>(tree, "par")->successThreshold(), 0u);
  EXPECT_EQ(a1->halts, 1);
  EXPECT_EQ(a2->starts, 0);
}

TEST_F(Parallel, ThrowsAtTickNotAtCreation_WhenSuccessCountExceedsChildren) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree = createThree("Parallel", "success_count=\"4\""));
  // tick | par
  //  1   | throws "Can never succeed."
  expectNodeError([&] { tree.tickExactlyOnce(); }, "par",
                  "Number of children is less than threshold. Can never succeed.");
}

TEST_F(Parallel, ThrowsAtTickNotAtCreation_WhenFailureCountExceedsChildren) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree = createThree("Parallel", "failure_count=\"4\""));
  // tick | par
  //  1   | throws "Can never fail."
  expectNodeError([&] { tree.tickExactlyOnce(); }, "par",
                  "Number of children is less than threshold. Can never fail.");
}

TEST_F(Parallel, CountsSkippedChildrenAsSuccess_WhenSuccessCountNegative) {
  auto tree = create(R"(
    <Parallel name="par">
      <TestCondition name="K"/><AsyncAction name="A1"/><AsyncAction name="A2"/>
    </Parallel>)");
  auto* k = findNode<TestCondition>(tree, "K");
  auto* p1 = findNode<AsyncAction>(tree, "A1");
  auto* p2 = findNode<AsyncAction>(tree, "A2");
  k->result = NodeStatus::SKIPPED;
  // S = 3 (success_count -1); skipped children count towards it.
  // tick | par     | K                   | A1      | A2
  //  1   | RUNNING | SKIPPED             | RUNNING | RUNNING
  //  2   | SUCCESS | SKIPPED (re-ticked) | SUCCESS | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  p1->result = NodeStatus::SUCCESS;
  p2->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(k->ticks, 2);
}

TEST_F(Parallel, ReturnsSuccess_WhenAllChildrenSkippedAndSuccessCountNegative) {
  auto tree = create(R"(
    <Parallel name="par">
      <SyncAction name="K1" _skipIf="true"/><SyncAction name="K2" _skipIf="true"/>
    </Parallel>)");
  // skipped (2) >= S (2) with a negative success_count: SUCCESS, not SKIPPED.
  // tick | par     | K1, K2
  //  1   | SUCCESS | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Parallel, ReturnsSkippedAndGoesBackToIdle_WhenAllSkippedAndSuccessCountPositive) {
  auto tree = create(R"(
    <Parallel name="par" success_count="2">
      <SyncAction name="K1" _skipIf="true"/><SyncAction name="K2" _skipIf="true"/>
    </Parallel>)");
  // tick | par               | K1, K2
  //  1   | SKIPPED (-> IDLE) | SKIPPED
  //  2   | SKIPPED (-> IDLE) | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "par"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "par"), NodeStatus::IDLE);
}

TEST_F(Parallel, StaysRunning_WhenPositiveSuccessCountCanOnlyBeMetBySkippedChild) {
  auto tree = create(R"(
    <Parallel name="par" success_count="3">
      <TestCondition name="K"/><AsyncAction name="A1"/><AsyncAction name="A2"/>
    </Parallel>)");
  auto* k = findNode<TestCondition>(tree, "K");
  auto* p1 = findNode<AsyncAction>(tree, "A1");
  auto* p2 = findNode<AsyncAction>(tree, "A2");
  k->result = NodeStatus::SKIPPED;
  // tick | par     | K       | A1                 | A2
  //  1   | RUNNING | SKIPPED | RUNNING            | RUNNING
  //  2   | RUNNING | SKIPPED | SUCCESS            | SUCCESS  (2 < 3, skip not counted)
  //  3   | RUNNING | SKIPPED | - (completed)      | -
  //  4   | SUCCESS | SUCCESS | -                  | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  p1->result = NodeStatus::SUCCESS;
  p2->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(p1->runnings, 1);
  EXPECT_EQ(status(tree, "A1"), NodeStatus::SUCCESS);
  k->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(k->ticks, 4);
}

TEST_F(Parallel, ReticksCompletedChildren_WhenHaltedAndRestarted) {
  auto tree = createThree("Parallel");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::SUCCESS;
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | SUCCESS | RUNNING | RUNNING
  // halt | IDLE    | IDLE    | halted  | halted
  //  2   | RUNNING | SUCCESS (ticked again: state cleared) | RUNNING | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(a1->halts, 0);
  EXPECT_EQ(a2->halts, 1);
  EXPECT_EQ(a3->halts, 1);
  for (const char* name : {"par", "A1", "A2", "A3"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a1->starts, 2);
  a2->result = NodeStatus::SUCCESS;
  a3->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Parallel, StartsFreshCount_WhenActivatedAfterCompletion) {
  auto tree = createThree("Parallel", "success_count=\"2\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::SUCCESS;
  a2->result = NodeStatus::SUCCESS;
  // tick | par     | A1      | A2      | A3
  //  1   | SUCCESS | SUCCESS | SUCCESS | not ticked
  //  2   | RUNNING | RUNNING | RUNNING | RUNNING  (previous successes forgotten)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a3->starts, 0);
  a1->result = NodeStatus::RUNNING;
  a2->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a3->starts, 1);
}

TEST_F(Parallel, ReadsThresholdsFromBlackboard_WhenPortsRemapped) {
  auto bb = BT::Blackboard::create();
  bb->set("need", 1);
  auto tree =
      factory.createTreeFromText(mainTree(R"(<Parallel name="par" success_count="{need}">
                    <AsyncAction name="A1"/><AsyncAction name="A2"/></Parallel>)"),
                                 bb);
  auto* p1 = findNode<AsyncAction>(tree, "A1");
  p1->result = NodeStatus::SUCCESS;
  // tick | par     | A1      | A2
  //  1   | SUCCESS | SUCCESS | not ticked   (need = 1)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Parallel, SucceedsAtTheFirstIndex_WhenTheThresholdIsLoweredToTheCountMidActivation) {
  // The thresholds are tested after every index, ticked or not (spec 03
  // §2.1): a success count already met when the tick starts ends the
  // activation at index 0, before the running children are ticked again.
  auto bb = BT::Blackboard::create();
  bb->set("need", 3);
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Parallel name="par" success_count="{need}">
      <AsyncAction name="A1"/><AsyncAction name="A2"/><AsyncAction name="A3"/>
    </Parallel>)"),
                                         bb);
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  auto* a2 = findNode<AsyncAction>(tree, "A2");
  a1->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // A1 done, A2 and A3 running
  bb->set("need", 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a2->runnings, 0);  // not ticked again
  EXPECT_EQ(a2->halts, 1);
}

TEST_F(Parallel, FailsAtTheFirstIndex_WhenTheFailureCountIsLoweredToTheCountMidActivation) {
  auto bb = BT::Blackboard::create();
  bb->set("fails", 2);
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Parallel name="par" success_count="1" failure_count="{fails}">
      <AsyncAction name="A1"/><AsyncAction name="A2"/><AsyncAction name="A3"/>
    </Parallel>)"),
                                         bb);
  findNode<AsyncAction>(tree, "A1")->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // one failure of two allowed
  bb->set("fails", 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<AsyncAction>(tree, "A2")->runnings, 0);
}

TEST_F(Parallel, ThrowsLogicError_WhenChildReturnsIdle) {
  auto tree = create(R"(<Parallel name="par"><IdleNode/></Parallel>)");
  // tick | par    | IdleNode
  //  1   | throws | IDLE
  expectNodeError([&] { tree.tickExactlyOnce(); }, "par", "should not return IDLE");
}

// ------------------------------------------------------------- ParallelAll

TEST_F(ParallelAll, ReturnsSuccessWithoutRetickingCompleted_WhenAllSucceed) {
  auto tree = createThree("ParallelAll");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::SUCCESS;
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | SUCCESS | RUNNING | RUNNING
  //  2   | RUNNING | -       | SUCCESS | RUNNING
  //  3   | SUCCESS | -       | -       | SUCCESS  -> all IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a2->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a3->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a1->starts, 1);
  EXPECT_EQ(a1->runnings, 0);
  EXPECT_EQ(a2->runnings, 1);
  EXPECT_EQ(a3->runnings, 2);
  for (const char* name : {"par", "A1", "A2", "A3"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
}

TEST_F(ParallelAll, KeepsTickingOthersAndFailsAtEnd_WhenOneChildFails) {
  auto tree = createThree("ParallelAll");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | RUNNING | RUNNING | RUNNING
  //  2   | RUNNING | FAILURE | RUNNING | RUNNING  (no early exit)
  //  3   | FAILURE | -       | SUCCESS | SUCCESS  (1 failure >= max_failures 1)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a1->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a2->runnings, 1);
  EXPECT_EQ(a3->runnings, 1);
  EXPECT_EQ(a2->halts + a3->halts, 0);
  a2->result = NodeStatus::SUCCESS;
  a3->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a1->runnings, 1);
}

TEST_F(ParallelAll, Succeeds_WhenFailuresStayBelowMaxFailures) {
  auto tree = createThree("ParallelAll", "max_failures=\"2\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::FAILURE;
  a2->result = NodeStatus::SUCCESS;
  a3->result = NodeStatus::SUCCESS;
  // tick | par     | A1      | A2      | A3
  //  1   | SUCCESS | FAILURE | SUCCESS | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(ParallelAll, Fails_WhenFailuresReachMaxFailures) {
  auto tree = createThree("ParallelAll", "max_failures=\"2\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::FAILURE;
  a2->result = NodeStatus::FAILURE;
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | FAILURE | FAILURE | RUNNING
  //  2   | FAILURE | -       | -       | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  a3->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(ParallelAll, AlwaysFails_WhenMaxFailuresIsZero) {
  auto tree = create(R"(
    <ParallelAll name="par" max_failures="0">
      <SyncAction name="S1"/><SyncAction name="S2"/>
    </ParallelAll>)");
  // tick | par     | S1      | S2
  //  1   | FAILURE | SUCCESS | SUCCESS   (0 failures >= 0)
  //  2   | FAILURE | SUCCESS | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "S2")->ticks, 2);
}

TEST_F(ParallelAll, FailsOnlyWhenAllFail_WhenMaxFailuresIsMinusOne) {
  auto tree = createThree("ParallelAll", "max_failures=\"-1\"");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::FAILURE;
  a2->result = NodeStatus::FAILURE;
  a3->result = NodeStatus::SUCCESS;
  // tick | par     | A1      | A2      | A3
  //  1   | SUCCESS | FAILURE | FAILURE | SUCCESS   (2 < T = 3)
  //  2   | FAILURE | FAILURE | FAILURE | FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<BT::ParallelAllNode>(tree, "par")->failureThreshold(), 3u);
  a3->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(ParallelAll, ThrowsAtTick_WhenMaxFailuresExceedsChildren) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree = createThree("ParallelAll", "max_failures=\"4\""));
  // tick | par
  //  1   | throws "Can never fail."
  expectNodeError([&] { tree.tickExactlyOnce(); }, "par",
                  "Number of children is less than threshold. Can never fail.");
}

TEST_F(ParallelAll, CountsSkippedChildrenAsDone_WhenChildSkipped) {
  auto tree = create(R"(
    <ParallelAll name="par"><TestCondition name="K"/><AsyncAction name="A1"/>
        </ParallelAll>)");
  auto* k = findNode<TestCondition>(tree, "K");
  auto* p1 = findNode<AsyncAction>(tree, "A1");
  k->result = NodeStatus::SKIPPED;
  // tick | par     | K                   | A1
  //  1   | RUNNING | SKIPPED             | RUNNING
  //  2   | SUCCESS | SKIPPED (re-ticked) | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  p1->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(k->ticks, 2);
}

TEST_F(ParallelAll, ReturnsSkippedAndGoesBackToIdle_WhenAllChildrenSkipped) {
  auto tree = create(R"(
    <ParallelAll name="par">
      <SyncAction name="K1" _skipIf="true"/><SyncAction name="K2" _skipIf="true"/>
    </ParallelAll>)");
  // tick | par               | K1, K2
  //  1   | SKIPPED (-> IDLE) | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "par"), NodeStatus::IDLE);
}

TEST_F(ParallelAll, ReticksCompletedChildren_WhenHaltedAndRestarted) {
  auto tree = createThree("ParallelAll");
  ASSERT_NO_FATAL_FAILURE(bind(tree));
  a1->result = NodeStatus::FAILURE;
  // tick | par     | A1      | A2      | A3
  //  1   | RUNNING | FAILURE | RUNNING | RUNNING
  // halt | IDLE    | IDLE    | halted  | halted
  //  2   | RUNNING | SUCCESS | RUNNING | RUNNING (A1 ticked again)
  //  3   | SUCCESS | -       | SUCCESS | SUCCESS (old failure forgotten)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(a2->halts, 1);
  EXPECT_EQ(a3->halts, 1);
  EXPECT_EQ(status(tree, "A1"), NodeStatus::IDLE);
  a1->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a1->starts, 2);
  a2->result = NodeStatus::SUCCESS;
  a3->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(ParallelAll, ForgetsFailures_WhenActivatedAfterCompletion) {
  auto tree = create(R"(
    <ParallelAll name="par"><SyncAction name="S1"/><SyncAction name="S2"/>
        </ParallelAll>)");
  auto* s1 = findNode<SyncAction>(tree, "S1");
  s1->result = NodeStatus::FAILURE;
  // tick | par     | S1      | S2
  //  1   | FAILURE | FAILURE | SUCCESS
  //  2   | SUCCESS | SUCCESS | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  s1->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(ParallelAll, ThrowsLogicError_WhenChildReturnsIdle) {
  auto tree = create(R"(<ParallelAll name="par"><IdleNode/></ParallelAll>)");
  // tick | par    | IdleNode
  //  1   | throws | IDLE
  expectNodeError([&] { tree.tickExactlyOnce(); }, "par", "should not return IDLE");
}

}  // namespace
