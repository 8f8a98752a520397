// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of Repeat and RetryUntilSuccessful (spec 03 §4.3, §4.4),
// including their wake-up yield between synchronous iterations.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "node_test_helpers.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::DecoFixture;
using canopy_test::expectNodeError;
using canopy_test::findNode;
using canopy_test::SyncAction;

using Repeat = DecoFixture;
using RetryUntilSuccessful = DecoFixture;

// ------------------------------------------------------------ Repeat (§4.3)

TEST_F(Repeat, YieldsBetweenSynchronousIterations_WhenTickedExactlyOnce) {
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="3"><SyncAction name="X"/></Repeat>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | rep     | X
  //  1   | RUNNING | SUCCESS -> IDLE (count 1, wake-up)
  //  2   | RUNNING | SUCCESS -> IDLE (count 2, wake-up)
  //  3   | SUCCESS | SUCCESS -> IDLE (count 3: done)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 1);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  EXPECT_TRUE(tree.sleep(std::chrono::milliseconds(0)));  // wake-up pending
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 2);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 3);
}

TEST_F(Repeat, CompletesInOneLogicalTick_WhenTickOnceSeesWakeUp) {
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="3"><SyncAction name="X"/></Repeat>)");
  // tickOnce | rep     | X
  //  1       | SUCCESS | ticked 3 times
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 3);
}

TEST_F(Repeat, ContinuesInSameTick_WhenAsyncChildSucceeds) {
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="3"><AsyncAction name="X"/></Repeat>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | rep     | X
  //  1   | RUNNING | RUNNING (onStart)
  //  2   | RUNNING | SUCCESS (onRunning, was RUNNING: loop on), SUCCESS (onStart,
  //      |         | was IDLE: yield)                                 count 2
  //  3   | SUCCESS | SUCCESS (onStart)                                count 3
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->runnings, 1);
  EXPECT_EQ(x->starts, 2);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->starts, 3);
}

TEST_F(Repeat, ReturnsRunningAndHaltsChild_WhenChildRunning) {
  auto tree =
      create(R"(<Repeat name="deco" num_cycles="2"><AsyncAction name="X"/></Repeat>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | deco    | X
  //  1-3 | RUNNING | RUNNING
  // halt | IDLE    | halted
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  }
  EXPECT_EQ(x->starts, 1);
  tree.haltTree();
  EXPECT_EQ(x->halts, 1);
}

TEST_F(Repeat, ReturnsFailureAndRestartsCount_WhenChildFails) {
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="3"><SyncAction name="X"/></Repeat>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | rep     | X
  //  1   | RUNNING | SUCCESS (count 1)
  //  2   | FAILURE | FAILURE (count 0)
  //  3-4 | RUNNING | SUCCESS (count 1, 2)
  //  5   | SUCCESS | SUCCESS (count 3)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 5);
}

TEST_F(Repeat, ReturnsSkippedAndKeepsCount_WhenChildSkipped) {
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="2"><SyncAction name="X"/></Repeat>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | rep     | X
  //  1   | RUNNING | SUCCESS (count 1)
  //  2   | SKIPPED | SKIPPED (count kept)
  //  3   | SUCCESS | SUCCESS (count 2)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::SKIPPED;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 3);
}

TEST_F(Repeat, GoesBackToIdle_WhenChildSkippedMidLoop) {
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="2"><SyncAction name="X"/></Repeat>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | rep               | X
  //  1   | RUNNING           | SUCCESS
  //  2   | SKIPPED (-> IDLE) | SKIPPED  (a node returning SKIPPED is not left RUNNING)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::SKIPPED;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "rep"), NodeStatus::IDLE);
}

TEST_F(Repeat, ReturnsSuccessWithoutTicking_WhenNumCyclesZeroOrNegative) {
  for (const char* n : {"0", "-2"}) {
    auto tree = create(std::string("<Repeat name=\"rep\" num_cycles=\"") + n +
                       "\"><SyncAction name=\"X\"/></Repeat>");
    // tick | rep     | X
    //  1   | SUCCESS | not ticked
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS) << n;
    EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0) << n;
  }
}

TEST_F(Repeat, RepeatsForever_WhenNumCyclesMinusOne) {
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="-1"><SyncAction name="X"/></Repeat>)");
  // tick | rep     | X
  //  1-5 | RUNNING | SUCCESS
  for (int i = 1; i <= 5; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  }
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 5);
}

TEST_F(Repeat, ResetsCount_WhenHalted) {
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="3"><SyncAction name="X"/></Repeat>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | rep     | X
  //  1   | RUNNING | SUCCESS (count 1)
  // halt | IDLE    | IDLE    (count 0)
  //  2-3 | RUNNING | SUCCESS (count 1, 2)
  //  4   | SUCCESS | SUCCESS (count 3)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(status(tree, "rep"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 4);
}

TEST_F(Repeat, ResetsCount_WhenHaltedAfterASkippedTick) {
  bb->set("skip", false);
  auto tree = create(
      R"(<Repeat name="rep" num_cycles="3"><SyncAction name="X" _skipIf="skip"/></Repeat>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | rep               | X
  //  1   | RUNNING           | SUCCESS (count 1)
  //  2   | SKIPPED (-> IDLE) | SKIPPED (count kept for the next run)
  // halt | IDLE              | IDLE    (count 0: 4.x halted the idle Repeat too)
  //  3-4 | RUNNING           | SUCCESS (count 1, 2)
  //  5   | SUCCESS           | SUCCESS (count 3)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  bb->set("skip", true);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  tree.haltTree();
  bb->set("skip", false);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 4);
}

TEST_F(Repeat, ReadsNumCyclesEveryTick_WhenPortRemapped) {
  bb->set("n", 5);
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="{n}"><SyncAction name="X"/></Repeat>)");
  // tick | n | rep     | X
  //  1   | 5 | RUNNING | SUCCESS (count 1)
  //  2   | 2 | SUCCESS | SUCCESS (count 2 reaches the new limit)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  bb->set("n", 2);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

// The limit lowered to the count while the child runs: the Repeat succeeds
// without ticking it again, and halts it (4.x left it RUNNING, and a
// Sequence above went on to its next child beside it).
TEST_F(Repeat, HaltsItsRunningChild_WhenTheLimitIsLoweredToTheCount) {
  bb->set("n", 3);
  auto tree = create(R"(
    <Sequence>
      <Repeat name="rep" num_cycles="{n}"><AsyncAction name="A"/></Repeat>
      <AsyncAction name="B"/>
    </Sequence>)");
  auto* a = findNode<AsyncAction>(tree, "A");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "A"), NodeStatus::RUNNING);
  bb->set("n", 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // now B runs
  EXPECT_EQ(status(tree, "rep"), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->runnings, 0);
  EXPECT_EQ(status(tree, "B"), NodeStatus::RUNNING);
}

// A value that is there but cannot be read is reported with getInput's
// reason after the spec's text (which says "Missing" in either case).
TEST_F(Repeat, SaysWhyTheValueCannotBeRead_WhenNumCyclesIsNotANumber) {
  bb->set("n", std::string("abc"));
  auto tree =
      create(R"(<Repeat name="rep" num_cycles="{n}"><SyncAction name="X"/></Repeat>)");
  try {
    tree.tickExactlyOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& error) {
    const std::string message = error.originalMessage();
    EXPECT_EQ(message.rfind("Missing parameter [num_cycles] in RepeatNode: ", 0), 0u) << message;
    EXPECT_NE(message.find("abc"), std::string::npos) << message;
  }
}

TEST_F(Repeat, ThrowsAtTick_WhenNumCyclesMissing) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree = create(R"(<Repeat name="rep"><SyncAction/></Repeat>)"));
  // tick | rep
  //  1   | throws RuntimeError (wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "rep",
                  "Missing parameter [num_cycles] in RepeatNode");
}

TEST_F(Repeat, ThrowsLogicError_WhenChildReturnsIdle) {
  auto tree = create(R"(<Repeat name="rep" num_cycles="2"><IdleNode/></Repeat>)");
  // tick | rep    | IdleNode
  //  1   | throws | IDLE
  expectNodeError([&] { tree.tickExactlyOnce(); }, "rep", "should not return IDLE");
}

// ------------------------------------------------ RetryUntilSuccessful (§4.4)

TEST_F(RetryUntilSuccessful, YieldsBetweenFailedAttempts_WhenTickedExactlyOnce) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="3"><SyncAction name="X"/>
          </RetryUntilSuccessful>)");
  auto* x = findNode<SyncAction>(tree, "X");
  x->result = NodeStatus::FAILURE;
  // tick | retry   | X
  //  1   | RUNNING | FAILURE -> IDLE (attempt 1, wake-up)
  //  2   | RUNNING | FAILURE         (attempt 2)
  //  3   | FAILURE | FAILURE         (attempt 3: give up)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  EXPECT_TRUE(tree.sleep(std::chrono::milliseconds(0)));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->ticks, 3);
}

TEST_F(RetryUntilSuccessful, CompletesInOneLogicalTick_WhenTickOnceSeesWakeUp) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="3"><SyncAction name="X"/>
          </RetryUntilSuccessful>)");
  findNode<SyncAction>(tree, "X")->result = NodeStatus::FAILURE;
  // tickOnce | retry   | X
  //  1       | FAILURE | ticked 3 times
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 3);
}

TEST_F(RetryUntilSuccessful, ReturnsSuccessAndResetsAttempts_WhenChildSucceeds) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="2"><SyncAction name="X"/>
          </RetryUntilSuccessful>)");
  auto* x = findNode<SyncAction>(tree, "X");
  x->result = NodeStatus::FAILURE;
  // tick | retry   | X
  //  1   | RUNNING | FAILURE (attempt 1)
  //  2   | SUCCESS | SUCCESS (attempts reset)
  //  3   | RUNNING | FAILURE (attempt 1 again)
  //  4   | FAILURE | FAILURE (attempt 2)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  x->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(RetryUntilSuccessful, ContinuesInSameTick_WhenAsyncChildFails) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="2"><AsyncAction name="X"/>
          </RetryUntilSuccessful>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | retry   | X
  //  1   | RUNNING | RUNNING
  //  2   | FAILURE | FAILURE (was RUNNING: retried in the same tick), FAILURE (attempt 2)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->starts, 2);
  EXPECT_EQ(x->runnings, 1);
}

TEST_F(RetryUntilSuccessful, ReturnsRunningAndHaltsChild_WhenChildRunning) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="deco" num_attempts="2"><AsyncAction name="X"/>
          </RetryUntilSuccessful>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | deco    | X
  //  1-3 | RUNNING | RUNNING
  // halt | IDLE    | halted
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  }
  tree.haltTree();
  EXPECT_EQ(x->halts, 1);
}

TEST_F(RetryUntilSuccessful, ReturnsSkipped_WhenChildSkipped) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="2">
          <SyncAction name="X" _skipIf="true"/></RetryUntilSuccessful>)");
  // tick | retry   | X
  //  1   | SKIPPED | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "retry"), NodeStatus::IDLE);
}

TEST_F(RetryUntilSuccessful, FailsWithoutTicking_WhenNumAttemptsZero) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="0"><SyncAction name="X"/>
          </RetryUntilSuccessful>)");
  // tick | retry   | X
  //  1   | FAILURE | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0);
}

TEST_F(RetryUntilSuccessful, RetriesForever_WhenNumAttemptsMinusOne) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="-1"><SyncAction name="X"/>
          </RetryUntilSuccessful>)");
  findNode<SyncAction>(tree, "X")->result = NodeStatus::FAILURE;
  // tick | retry   | X
  //  1-5 | RUNNING | FAILURE
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  }
}

TEST_F(RetryUntilSuccessful, RereadsNumAttempts_WhenChildFails) {
  bb->set("n", 5);
  auto tree = create(R"(
    <RetryUntilSuccessful name="retry" num_attempts="{n}">
      <Sequence><Script code="n := 1"/><AlwaysFailure/></Sequence>
    </RetryUntilSuccessful>)");
  // tick | retry   | child
  //  1   | FAILURE | FAILURE (the child set n = 1: re-read after the failure)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

// As in Repeat: the limit lowered to the attempts made while the child
// runs fails the Retry and halts the child (4.x left it RUNNING under an
// IDLE Retry once its parent reset it).
TEST_F(RetryUntilSuccessful, HaltsItsRunningChild_WhenTheLimitIsLoweredToTheAttempts) {
  bb->set("n", 3);
  auto tree = create(R"(
    <RetryUntilSuccessful name="retry" num_attempts="{n}">
      <AsyncAction name="A"/>
    </RetryUntilSuccessful>)");
  auto* a = findNode<AsyncAction>(tree, "A");
  a->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // attempt 1 failed: yield
  a->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // attempt 2 runs
  EXPECT_EQ(status(tree, "A"), NodeStatus::RUNNING);
  bb->set("n", 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(a->halts, 1);
}

TEST_F(RetryUntilSuccessful, ResetsAttempts_WhenHalted) {
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="2"><SyncAction name="X"/>
          </RetryUntilSuccessful>)");
  auto* x = findNode<SyncAction>(tree, "X");
  x->result = NodeStatus::FAILURE;
  // tick | retry   | X
  //  1   | RUNNING | FAILURE (attempt 1)
  // halt | IDLE    | IDLE    (attempts 0)
  //  2   | RUNNING | FAILURE (attempt 1)
  //  3   | FAILURE | FAILURE (attempt 2)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->ticks, 3);
}

TEST_F(RetryUntilSuccessful, ResetsAttempts_WhenHaltedAfterASkippedTick) {
  bb->set("skip", false);
  auto tree = create(
      R"(<RetryUntilSuccessful name="retry" num_attempts="3">
          <SyncAction name="X" _skipIf="skip"/></RetryUntilSuccessful>)");
  auto* x = findNode<SyncAction>(tree, "X");
  x->result = NodeStatus::FAILURE;
  // tick | retry             | X
  //  1   | RUNNING           | FAILURE (attempt 1)
  //  2   | SKIPPED (-> IDLE) | SKIPPED (attempts kept for the next run)
  // halt | IDLE              | IDLE    (attempts 0)
  //  3-4 | RUNNING           | FAILURE (attempts 1, 2)
  //  5   | FAILURE           | FAILURE (attempt 3)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  bb->set("skip", true);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  tree.haltTree();
  bb->set("skip", false);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->ticks, 4);
}

TEST_F(RetryUntilSuccessful, ThrowsAtTick_WhenNumAttemptsMissing) {
  BT::Tree tree;
  ASSERT_NO_THROW(
      tree = create(
          R"(<RetryUntilSuccessful name="retry"><SyncAction/></RetryUntilSuccessful>)"));
  // tick | retry
  //  1   | throws RuntimeError (wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "retry",
                  "Missing parameter [num_attempts] in RetryNode");
}

}  // namespace
