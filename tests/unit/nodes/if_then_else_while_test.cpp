// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of IfThenElse and WhileDoElse (spec 03 §3.1, §3.2).
// Switch2..Switch6 and TryCatch: switch_try_catch_test.cpp.
#include <gtest/gtest.h>

#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "node_test_helpers.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::CondFixture;
using canopy_test::expectNodeError;
using canopy_test::findNode;
using canopy_test::SyncAction;
using canopy_test::TestCondition;

using IfThenElse = CondFixture;
using WhileDoElse = CondFixture;

// -------------------------------------------------------------- IfThenElse

constexpr const char* kIte3 = R"(
  <IfThenElse name="ite">
    <TestCondition name="C"/><AsyncAction name="T"/><AsyncAction name="E"/>
  </IfThenElse>)";

TEST_F(IfThenElse, RunsThenBranchWithoutReevaluating_WhenConditionSucceeds) {
  auto tree = create(kIte3);
  auto* c = findNode<TestCondition>(tree, "C");
  auto* t = findNode<AsyncAction>(tree, "T");
  auto* e = findNode<AsyncAction>(tree, "E");
  // tick | ite     | C                 | T       | E
  //  1   | RUNNING | SUCCESS           | RUNNING | IDLE
  //  2   | RUNNING | SUCCESS (no tick) | RUNNING | IDLE
  //  3   | SUCCESS | IDLE              | SUCCESS | IDLE   (all reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "C"), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "T"), NodeStatus::RUNNING);
  c->result = NodeStatus::FAILURE;  // ignored: not re-evaluated while T runs
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(c->ticks, 1);
  EXPECT_EQ(t->runnings, 1);
  t->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(e->starts, 0);
  for (const char* name : {"ite", "C", "T", "E"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
}

TEST_F(IfThenElse, RunsElseBranch_WhenConditionFails) {
  auto tree = create(kIte3);
  auto* c = findNode<TestCondition>(tree, "C");
  auto* t = findNode<AsyncAction>(tree, "T");
  auto* e = findNode<AsyncAction>(tree, "E");
  c->result = NodeStatus::FAILURE;
  // tick | ite     | C       | T    | E
  //  1   | RUNNING | FAILURE | IDLE | RUNNING
  //  2   | RUNNING | -       | IDLE | RUNNING
  //  3   | FAILURE | IDLE    | IDLE | FAILURE -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(c->ticks, 1);
  e->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(t->starts, 0);
  EXPECT_EQ(e->runnings, 2);
  EXPECT_EQ(status(tree, "C"), NodeStatus::IDLE);
}

TEST_F(IfThenElse, ReturnsBranchResult_WhenBranchCompletesSynchronously) {
  auto tree = create(R"(
    <IfThenElse name="ite">
      <TestCondition name="C"/><SyncAction name="T"/><SyncAction name="E"/>
    </IfThenElse>)");
  auto* c = findNode<TestCondition>(tree, "C");
  auto* t = findNode<SyncAction>(tree, "T");
  auto* e = findNode<SyncAction>(tree, "E");
  t->result = NodeStatus::FAILURE;
  e->result = NodeStatus::SUCCESS;
  // tick | ite     | C       | T       | E
  //  1   | FAILURE | SUCCESS | FAILURE | -
  //  2   | SUCCESS | FAILURE | -       | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  c->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t->ticks, 1);
  EXPECT_EQ(e->ticks, 1);
}

TEST_F(IfThenElse, ReturnsSkippedAndResets_WhenBranchSkipped) {
  auto tree = create(R"(
    <IfThenElse name="ite">
      <TestCondition name="C"/><SyncAction name="T" _skipIf="true"/><SyncAction name="E"/>
    </IfThenElse>)");
  // tick | ite               | C              | T       | E
  //  1   | SKIPPED (-> IDLE) | SUCCESS ->IDLE | SKIPPED | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "C"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "ite"), NodeStatus::IDLE);
  // tick 2 evaluates the condition again (child_idx back to 0)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(findNode<TestCondition>(tree, "C")->ticks, 2);
}

TEST_F(IfThenElse, ReturnsRunningAndWaits_WhenConditionRunning) {
  auto tree = create(R"(
    <IfThenElse name="ite">
      <AsyncAction name="C"/><SyncAction name="T"/><SyncAction name="E"/>
    </IfThenElse>)");
  auto* c = findNode<AsyncAction>(tree, "C");
  auto* t = findNode<SyncAction>(tree, "T");
  // tick | ite     | C       | T       | E
  //  1   | RUNNING | RUNNING | -       | -
  //  2   | RUNNING | RUNNING | -       | -
  //  3   | SUCCESS | SUCCESS | SUCCESS | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(t->ticks, 0);
  c->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c->runnings, 2);
  EXPECT_EQ(t->ticks, 1);
}

TEST_F(IfThenElse, ResetsConditionBeforeFailing_WhenTwoChildrenAndConditionFails) {
  auto tree = create(R"(
    <IfThenElse name="ite"><AsyncAction name="C"/><SyncAction name="T"/></IfThenElse>)");
  auto* c = findNode<AsyncAction>(tree, "C");
  c->result = NodeStatus::FAILURE;
  // tick | ite     | C                              | T
  //  1   | FAILURE | FAILURE -> IDLE (Canopy reset) | -
  //  2   | FAILURE | FAILURE (onStart called again) | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "C"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(c->starts, 2);
  EXPECT_EQ(findNode<SyncAction>(tree, "T")->ticks, 0);
}

TEST_F(IfThenElse, ReevaluatesPreconditionOfCondition_WhenTwoChildrenAndConditionFailed) {
  bb->set("flip", false);
  auto tree = create(R"(
    <IfThenElse name="ite">
      <TestCondition name="C" _successIf="flip"/><SyncAction name="T"/>
    </IfThenElse>)");
  findNode<TestCondition>(tree, "C")->result = NodeStatus::FAILURE;
  // tick | ite     | C                         | T
  //  1   | FAILURE | FAILURE -> IDLE           | -
  //  2   | SUCCESS | SUCCESS (_successIf true) | SUCCESS
  // Only a reset condition (IDLE) evaluates its pre-conditions again.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  bb->set("flip", true);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<TestCondition>(tree, "C")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "T")->ticks, 1);
}

TEST_F(IfThenElse, ThrowsLogicErrorNamingNode_WhenConditionSkipped) {
  auto tree = create(R"(
    <IfThenElse name="my_ite">
      <TestCondition name="C" _skipIf="true"/><SyncAction name="T"/><SyncAction name="E"/>
    </IfThenElse>)");
  // tick | my_ite | C       | T, E
  //  1   | throws | SKIPPED | -
  try {
    tree.tickExactlyOnce();
    ADD_FAILURE() << "no exception thrown";
  } catch (const BT::NodeExecutionError& e) {
    EXPECT_EQ(e.failedNode().node_name, "my_ite");
    EXPECT_NE(e.originalMessage().find("my_ite"), std::string::npos) << e.what();
    ASSERT_TRUE(e.originalException() != nullptr);
    EXPECT_THROW(std::rethrow_exception(e.originalException()), std::logic_error);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected NodeExecutionError, got: " << e.what();
  }
  EXPECT_EQ(findNode<SyncAction>(tree, "T")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "E")->ticks, 0);
}

// A condition that returns IDLE is the error every parent gives; it was
// reported as a skipped condition (IfThenElse) and taken for SKIPPED
// (WhileDoElse, which let its parent carry on).
TEST_F(IfThenElse, ThrowsTheIdleError_WhenConditionReturnsIdle) {
  auto tree = create(R"(<IfThenElse name="ite"><IdleNode/><SyncAction name="T"/></IfThenElse>)");
  // tick | ite    | IdleNode | T
  //  1   | throws | IDLE     | -
  expectNodeError([&] { tree.tickExactlyOnce(); }, "ite", "A children should not return IDLE");
  EXPECT_EQ(findNode<SyncAction>(tree, "T")->ticks, 0);
}

TEST_F(IfThenElse, WhileDoElseThrowsTheIdleError_WhenConditionReturnsIdle) {
  auto tree = create(R"(<Sequence><WhileDoElse name="wde"><IdleNode/><SyncAction name="T"/>
                        <SyncAction name="E"/></WhileDoElse><SyncAction name="after"/></Sequence>)");
  // tick | wde    | IdleNode | T, E | after
  //  1   | throws | IDLE     | -    | -
  expectNodeError([&] { tree.tickExactlyOnce(); }, "wde", "A children should not return IDLE");
  EXPECT_EQ(findNode<SyncAction>(tree, "after")->ticks, 0);
}

TEST_F(IfThenElse, ThrowsAtTick_WhenChildCountIsNotTwoOrThree) {
  for (const char* body :
       {R"(<IfThenElse name="ite"><SyncAction/></IfThenElse>)",
        R"(<IfThenElse name="ite"><SyncAction/><SyncAction/><SyncAction/><SyncAction/>
           </IfThenElse>)"}) {
    BT::Tree tree;
    ASSERT_NO_THROW(tree = create(body)) << body;
    // tick | ite
    //  1   | throws std::logic_error (wrapped)
    expectNodeError([&] { tree.tickExactlyOnce(); }, "ite",
                    "IfThenElseNode must have either 2 or 3 children");
  }
}

TEST_F(IfThenElse, ReevaluatesCondition_WhenHaltedWhileBranchRunning) {
  auto tree = create(kIte3);
  auto* c = findNode<TestCondition>(tree, "C");
  auto* t = findNode<AsyncAction>(tree, "T");
  auto* e = findNode<AsyncAction>(tree, "E");
  // tick | ite     | C       | T              | E
  //  1   | RUNNING | SUCCESS | RUNNING        | IDLE
  // halt | IDLE    | IDLE    | halted -> IDLE | IDLE
  //  2   | RUNNING | FAILURE | IDLE           | RUNNING (condition ticked again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(t->halts, 1);
  EXPECT_EQ(status(tree, "C"), NodeStatus::IDLE);
  c->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(c->ticks, 2);
  EXPECT_EQ(e->starts, 1);
}

// ------------------------------------------------------------- WhileDoElse

constexpr const char* kWde3 = R"(
  <WhileDoElse name="wde">
    <TestCondition name="C"/><AsyncAction name="D"/><AsyncAction name="E"/>
  </WhileDoElse>)";

TEST_F(WhileDoElse, ReevaluatesConditionEveryTick_WhenDoBranchRunning) {
  auto tree = create(kWde3);
  auto* c = findNode<TestCondition>(tree, "C");
  auto* d = findNode<AsyncAction>(tree, "D");
  // tick | wde     | C       | D       | E
  //  1   | RUNNING | SUCCESS | RUNNING | IDLE
  //  2   | RUNNING | SUCCESS | RUNNING | IDLE
  //  3   | SUCCESS | SUCCESS | SUCCESS | IDLE  (all reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(c->ticks, 2);
  EXPECT_EQ(d->runnings, 1);
  d->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c->ticks, 3);
  for (const char* name : {"wde", "C", "D", "E"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
}

TEST_F(WhileDoElse, SwitchesBranchesAndHaltsTheOtherOne_WhenConditionChanges) {
  auto tree = create(kWde3);
  auto* c = findNode<TestCondition>(tree, "C");
  auto* d = findNode<AsyncAction>(tree, "D");
  auto* e = findNode<AsyncAction>(tree, "E");
  // tick | wde     | C       | D                 | E
  //  1   | RUNNING | SUCCESS | RUNNING           | IDLE
  //  2   | RUNNING | FAILURE | halted -> IDLE    | RUNNING
  //  3   | RUNNING | FAILURE | IDLE              | RUNNING
  //  4   | RUNNING | SUCCESS | RUNNING (restart) | halted -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(d->halts, 1);
  EXPECT_EQ(e->starts, 1);
  EXPECT_EQ(status(tree, "D"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(e->runnings, 1);
  c->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(e->halts, 1);
  EXPECT_EQ(d->starts, 2);
  EXPECT_EQ(status(tree, "E"), NodeStatus::IDLE);
}

TEST_F(WhileDoElse, ReturnsElseResult_WhenElseCompletes) {
  auto tree = create(kWde3);
  findNode<TestCondition>(tree, "C")->result = NodeStatus::FAILURE;
  auto* e = findNode<AsyncAction>(tree, "E");
  e->result = NodeStatus::FAILURE;
  // tick | wde     | C       | D    | E
  //  1   | FAILURE | FAILURE | IDLE | FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<AsyncAction>(tree, "D")->starts, 0);
  EXPECT_EQ(status(tree, "C"), NodeStatus::IDLE);
}

TEST_F(WhileDoElse, ReturnsFailureAndHaltsDoBranch_WhenTwoChildrenAndConditionFails) {
  auto tree = create(R"(
    <WhileDoElse name="wde"><TestCondition name="C"/><AsyncAction name="D"/>
        </WhileDoElse>)");
  auto* c = findNode<TestCondition>(tree, "C");
  auto* d = findNode<AsyncAction>(tree, "D");
  // tick | wde     | C       | D
  //  1   | RUNNING | SUCCESS | RUNNING
  //  2   | FAILURE | FAILURE | halted -> IDLE
  //  3   | FAILURE | FAILURE | IDLE (not ticked)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(d->halts, 1);
  EXPECT_EQ(status(tree, "D"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(d->starts, 1);
}

TEST_F(WhileDoElse, NeitherTicksNorHaltsBranch_WhenConditionRunning) {
  auto tree = create(kWde3);
  auto* c = findNode<TestCondition>(tree, "C");
  auto* d = findNode<AsyncAction>(tree, "D");
  // tick | wde     | C       | D                    | E
  //  1   | RUNNING | SUCCESS | RUNNING              | IDLE
  //  2   | RUNNING | RUNNING | RUNNING (not ticked) | IDLE
  //  3   | RUNNING | SUCCESS | RUNNING (ticked)     | IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(d->runnings, 0);
  EXPECT_EQ(d->halts, 0);
  EXPECT_EQ(status(tree, "D"), NodeStatus::RUNNING);
  c->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(d->runnings, 1);
}

TEST_F(WhileDoElse, ReturnsSkippedAndGoesBackToIdle_WhenConditionSkipped) {
  auto tree = create(R"(
    <WhileDoElse name="wde">
      <TestCondition name="C" _skipIf="true"/><SyncAction name="D"/><SyncAction name="E"/>
    </WhileDoElse>)");
  // tick | wde               | C       | D, E
  //  1   | SKIPPED (-> IDLE) | SKIPPED | not ticked   (Canopy: 4.10 threw)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "wde"), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "D")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "E")->ticks, 0);
}

TEST_F(WhileDoElse, ReturnsSkippedAndHaltsRunningBranch_WhenConditionBecomesSkipped) {
  auto tree = create(kWde3);
  auto* c = findNode<TestCondition>(tree, "C");
  auto* d = findNode<AsyncAction>(tree, "D");
  // tick | wde     | C       | D              | E
  //  1   | RUNNING | SUCCESS | RUNNING        | IDLE
  //  2   | SKIPPED | SKIPPED | halted -> IDLE | IDLE (result is not RUNNING: reset all)
  // (C is not reset while D runs, so a _skipIf would not be re-evaluated; the
  // condition itself returns SKIPPED here.)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c->result = NodeStatus::SKIPPED;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(d->halts, 1);
  EXPECT_EQ(status(tree, "D"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "wde"), NodeStatus::IDLE);
}

TEST_F(WhileDoElse, IsNotHaltedByParent_WhenItReturnedSkippedWhileRunning) {
  auto tree = create(R"(
    <Sequence name="seq">
      <WhileDoElse name="wde" _onHalted="wde_halted := true">
        <TestCondition name="C"/><AsyncAction name="D"/>
      </WhileDoElse>
      <SyncAction name="B"/>
    </Sequence>)");
  auto* c = findNode<TestCondition>(tree, "C");
  // tick | seq     | wde               | C       | D       | B
  //  1   | RUNNING | RUNNING           | SUCCESS | RUNNING | -
  //  2   | SUCCESS | SKIPPED (-> IDLE) | SKIPPED | halted  | SUCCESS
  // A node that returned SKIPPED is not RUNNING any more, so the Sequence's
  // final reset must not halt it again (no _onHalted).
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c->result = NodeStatus::SKIPPED;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 1);
  EXPECT_FALSE(bb->getEntry("wde_halted")) << "wde_halted exists";
}

TEST_F(WhileDoElse, KeepsConditionStatus_WhenBranchRunning) {
  bb->set("skip", false);
  auto tree = create(R"(
    <WhileDoElse name="wde">
      <TestCondition name="C" _skipIf="skip"/><AsyncAction name="D"/>
          <AsyncAction name="E"/>
    </WhileDoElse>)");
  // tick | wde     | C                                   | D
  //  1   | RUNNING | SUCCESS (kept: not reset)           | RUNNING
  //  2   | RUNNING | SUCCESS (_skipIf not re-evaluated)  | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "C"), NodeStatus::SUCCESS);
  bb->set("skip", true);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(findNode<TestCondition>(tree, "C")->ticks, 2);
}

TEST_F(WhileDoElse, ReturnsSkipped_WhenBranchSkipped) {
  auto tree = create(R"(
    <WhileDoElse name="wde">
      <TestCondition name="C"/><SyncAction name="D" _skipIf="true"/>
    </WhileDoElse>)");
  // tick | wde     | C       | D
  //  1   | SKIPPED | SUCCESS | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "C"), NodeStatus::IDLE);
}

TEST_F(WhileDoElse, ThrowsAtTick_WhenChildCountIsNotTwoOrThree) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree =
                      create(R"(<WhileDoElse name="wde"><SyncAction/></WhileDoElse>)"));
  // tick | wde
  //  1   | throws std::logic_error (wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "wde",
                  "WhileDoElseNode must have either 2 or 3 children");
}

TEST_F(WhileDoElse, HaltsRunningBranch_WhenTreeHalted) {
  auto tree = create(kWde3);
  // tick | wde     | C       | D       | E
  //  1   | RUNNING | SUCCESS | RUNNING | IDLE
  // halt | IDLE    | IDLE    | halted  | IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(findNode<AsyncAction>(tree, "D")->halts, 1);
  EXPECT_EQ(status(tree, "wde"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "C"), NodeStatus::IDLE);
}

}  // namespace
