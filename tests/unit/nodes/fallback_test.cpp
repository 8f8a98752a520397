// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of Fallback and AsyncFallback (spec 03 §1.3) and the wake-up
// yield of AsyncFallback (spec 06 §3.1, 07 §4). Sequences: sequence_test.cpp.
#include <gtest/gtest.h>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/controls/fallback_node.h"
#include "node_test_helpers.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::expectNodeError;
using canopy_test::findNode;
using canopy_test::SeqFixture;
using canopy_test::SyncAction;
using canopy_test::TestCondition;

using Fallback = SeqFixture;
using AsyncFallback = SeqFixture;

// ---------------------------------------------------------------- Fallback

constexpr const char* kFallback3 = R"(
  <Fallback name="fb">
    <SyncAction name="A"/><SyncAction name="B"/><SyncAction name="C"/>
  </Fallback>)";

TEST_F(Fallback, ReturnsSuccessWithoutTickingLaterChildren_WhenChildSucceeds) {
  auto tree = create(kFallback3);
  findNode<SyncAction>(tree, "A")->result = NodeStatus::FAILURE;
  // tick | fb      | A       | B       | C
  //  1   | SUCCESS | FAILURE | SUCCESS | -   (children reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "A")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "C")->ticks, 0);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "B"), NodeStatus::IDLE);
}

TEST_F(Fallback, ReturnsFailureAfterTickingAll_WhenAllChildrenFail) {
  auto tree = create(kFallback3);
  for (const char* name : {"A", "B", "C"}) {
    findNode<SyncAction>(tree, name)->result = NodeStatus::FAILURE;
  }
  // tick | fb      | A       | B       | C
  //  1   | FAILURE | FAILURE | FAILURE | FAILURE (no yield in a plain Fallback)
  //  2   | FAILURE | FAILURE | FAILURE | FAILURE (index was reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  for (const char* name : {"A", "B", "C"}) {
    EXPECT_EQ(findNode<SyncAction>(tree, name)->ticks, 2) << name;
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
}

TEST_F(Fallback, ResumesAtTheChildThatThrew_WhenTickedAgainAfterTheException) {
  canopy_test::registerThrowOnce(factory, "ThrowOnce", NodeStatus::SUCCESS);
  auto tree = create(R"(
    <Fallback name="fb"><SyncAction name="A"/><ThrowOnce name="thrower"/></Fallback>)");
  auto* a = findNode<SyncAction>(tree, "A");
  a->result = NodeStatus::FAILURE;
  expectNodeError([&] { tree.tickExactlyOnce(); }, "thrower", "once");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);  // not ticked again: the index stayed at the thrower
}

TEST_F(Fallback, ResumesRunningChildWithoutRetickingEarlier_WhenChildRunning) {
  auto tree = create(R"(
    <Fallback name="fb">
      <SyncAction name="A"/><AsyncAction name="R"/><SyncAction name="C"/>
    </Fallback>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  auto* c = findNode<SyncAction>(tree, "C");
  a->result = NodeStatus::FAILURE;
  // tick | fb      | A       | R       | C
  //  1   | RUNNING | FAILURE | RUNNING | IDLE
  //  2   | RUNNING | FAILURE | RUNNING | IDLE    (A not re-ticked)
  //  3   | SUCCESS | IDLE    | FAILURE | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "A"), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(r->runnings, 1);
  r->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c->ticks, 1);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(status(tree, "R"), NodeStatus::IDLE);
}

TEST_F(Fallback, ReturnsSuccessAndRestarts_WhenRunningChildSucceeds) {
  auto tree = create(R"(
    <Fallback name="fb"><SyncAction name="A"/><AsyncAction name="R"/></Fallback>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  a->result = NodeStatus::FAILURE;
  // tick | fb      | A       | R
  //  1   | RUNNING | FAILURE | RUNNING
  //  2   | SUCCESS | IDLE    | SUCCESS
  //  3   | RUNNING | FAILURE | RUNNING (restart from A)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  r->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  r->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
  EXPECT_EQ(r->starts, 2);
}

TEST_F(Fallback, HaltsRunningChildAndRestarts_WhenTreeHalted) {
  auto tree = create(R"(
    <Fallback name="fb"><SyncAction name="A"/><AsyncAction name="R"/></Fallback>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  a->result = NodeStatus::FAILURE;
  // tick | fb      | A       | R
  //  1   | RUNNING | FAILURE | RUNNING
  // halt | IDLE    | IDLE    | IDLE (halted)
  //  2   | RUNNING | FAILURE | RUNNING (index was reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(r->halts, 1);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "fb"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
}

TEST_F(Fallback, PassesOverSkippedChild_WhenChildSkipped) {
  auto tree = create(R"(
    <Fallback name="fb">
      <SyncAction name="K" _skipIf="true"/><SyncAction name="B"/>
    </Fallback>)");
  auto* b = findNode<SyncAction>(tree, "B");
  b->result = NodeStatus::FAILURE;
  // tick | fb      | K       | B
  //  1   | FAILURE | SKIPPED | FAILURE
  //  2   | SUCCESS | SKIPPED | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  b->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(b->ticks, 2);
}

TEST_F(Fallback, ReturnsSkippedAndGoesBackToIdle_WhenAllChildrenSkipped) {
  auto tree = create(R"(
    <Fallback name="fb">
      <SyncAction name="A" _skipIf="true"/><TestCondition name="B"/>
    </Fallback>)");
  findNode<TestCondition>(tree, "B")->result = NodeStatus::SKIPPED;
  // tick | fb                | A       | B
  //  1   | SKIPPED (-> IDLE) | SKIPPED | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "fb"), NodeStatus::IDLE);
}

TEST_F(Fallback, ThrowsLogicError_WhenChildReturnsIdle) {
  auto tree = create(R"(<Fallback name="fb"><IdleNode/></Fallback>)");
  // tick | fb     | IdleNode
  //  1   | throws | IDLE
  expectNodeError([&] { tree.tickExactlyOnce(); }, "fb",
                  "A children should not return IDLE");
}

// ----------------------------------------------------------- AsyncFallback

constexpr const char* kAsyncFallback3 = R"(
  <AsyncFallback name="fb">
    <SyncAction name="A"/><SyncAction name="B"/><SyncAction name="C"/>
  </AsyncFallback>)";

TEST_F(AsyncFallback, YieldsAfterEachSynchronousFailure_WhenTickedExactlyOnce) {
  auto tree = create(kAsyncFallback3);
  for (const char* name : {"A", "B", "C"}) {
    findNode<SyncAction>(tree, name)->result = NodeStatus::FAILURE;
  }
  // tick | fb      | A       | B       | C
  //  1   | RUNNING | FAILURE | IDLE    | IDLE
  //  2   | RUNNING | FAILURE | FAILURE | IDLE
  //  3   | FAILURE | IDLE    | IDLE    | FAILURE -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 0);
  EXPECT_EQ(status(tree, "A"), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "C")->ticks, 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "A")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "C")->ticks, 1);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
}

TEST_F(AsyncFallback, CompletesInOneLogicalTick_WhenTickOnceSeesWakeUp) {
  auto tree = create(kAsyncFallback3);
  for (const char* name : {"A", "B", "C"}) {
    findNode<SyncAction>(tree, name)->result = NodeStatus::FAILURE;
  }
  // tickOnce | fb      | A, B, C
  //  1       | FAILURE | FAILURE each, ticked once
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  for (const char* name : {"A", "B", "C"}) {
    EXPECT_EQ(findNode<SyncAction>(tree, name)->ticks, 1) << name;
  }
}

TEST_F(AsyncFallback, ReturnsSuccessWithoutYield_WhenChildSucceeds) {
  auto tree = create(kAsyncFallback3);
  findNode<SyncAction>(tree, "A")->result = NodeStatus::FAILURE;
  // tick | fb      | A       | B       | C
  //  1   | RUNNING | FAILURE | IDLE    | IDLE
  //  2   | SUCCESS | IDLE    | SUCCESS | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "C")->ticks, 0);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
}

TEST_F(AsyncFallback, ContinuesInSameTick_WhenAsyncChildFails) {
  auto tree = create(R"(
    <AsyncFallback name="fb">
      <AsyncAction name="R"/><SyncAction name="B"/><SyncAction name="C"/>
    </AsyncFallback>)");
  auto* r = findNode<AsyncAction>(tree, "R");
  auto* b = findNode<SyncAction>(tree, "B");
  auto* c = findNode<SyncAction>(tree, "C");
  b->result = NodeStatus::FAILURE;
  // tick | fb      | R                          | B       | C
  //  1   | RUNNING | RUNNING                    | IDLE    | IDLE
  //  2   | RUNNING | FAILURE (was RUNNING: B is | FAILURE | IDLE (B was IDLE: yield)
  //      |         | ticked in the same tick)   |         |
  //  3   | SUCCESS | IDLE                       | IDLE    | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  r->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(b->ticks, 1);
  EXPECT_EQ(c->ticks, 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c->ticks, 1);
}

TEST_F(AsyncFallback, RestartsFromFirstChild_WhenHalted) {
  auto tree = create(R"(
    <AsyncFallback name="fb"><SyncAction name="A"/><AsyncAction name="R"/>
        </AsyncFallback>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  a->result = NodeStatus::FAILURE;
  // tick | fb      | A       | R
  //  1   | RUNNING | FAILURE | IDLE
  //  2   | RUNNING | FAILURE | RUNNING
  // halt | IDLE    | IDLE    | IDLE (halted)
  //  3   | RUNNING | FAILURE | IDLE (index reset: A again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(r->halts, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
  EXPECT_EQ(r->starts, 1);
}

TEST_F(AsyncFallback, ReturnsSkipped_WhenAllChildrenSkipped) {
  auto tree = create(R"(
    <AsyncFallback name="fb">
      <SyncAction name="A" _skipIf="true"/><SyncAction name="B" _skipIf="true"/>
    </AsyncFallback>)");
  // tick | fb                | A, B
  //  1   | SKIPPED (-> IDLE) | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "fb"), NodeStatus::IDLE);
}

TEST_F(AsyncFallback, DoesNotYield_WhenNotPartOfATree) {
  BT::FallbackNode fb("fb", true);
  SyncAction a("A", BT::NodeConfig{});
  SyncAction b("B", BT::NodeConfig{});
  a.result = NodeStatus::FAILURE;
  b.result = NodeStatus::FAILURE;
  fb.addChild(&a);
  fb.addChild(&b);
  // tick | fb      | A       | B
  //  1   | FAILURE | FAILURE | FAILURE
  EXPECT_EQ(fb.executeTick(), NodeStatus::FAILURE);
  EXPECT_EQ(b.ticks, 1);
}

}  // namespace
