// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of Sequence, AsyncSequence and SequenceWithMemory (spec 03
// §1.1, §1.2), the wake-up yield of the interruptible sequences (spec 06
// §3.1, 07 §4) and Tree::haltTree() (spec 06 §3.2). Fallbacks: fallback_test.cpp.
#include <gtest/gtest.h>

#include <chrono>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/controls/sequence_node.h"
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

using Sequence = SeqFixture;
using AsyncSequence = SeqFixture;
using SequenceWithMemory = SeqFixture;
using HaltTree = SeqFixture;

constexpr const char* kSyncSeq3 = R"(
  <Sequence name="seq">
    <SyncAction name="A"/><SyncAction name="B"/><SyncAction name="C"/>
  </Sequence>)";

// ---------------------------------------------------------------- Sequence

TEST_F(Sequence, ReturnsSuccessAndResetsChildren_WhenAllChildrenSucceed) {
  auto tree = create(kSyncSeq3);
  // tick | seq     | A       | B       | C
  //  1   | SUCCESS | SUCCESS | SUCCESS | SUCCESS   (all reset to IDLE afterwards)
  // A plain Sequence does not yield, even under tickExactlyOnce().
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  for (const char* name : {"A", "B", "C"}) {
    EXPECT_EQ(findNode<SyncAction>(tree, name)->ticks, 1) << name;
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
  EXPECT_EQ(status(tree, "seq"), NodeStatus::IDLE);
}

TEST_F(Sequence, ReturnsFailureWithoutTickingLaterChildren_WhenChildFails) {
  auto tree = create(kSyncSeq3);
  auto* a = findNode<SyncAction>(tree, "A");
  auto* b = findNode<SyncAction>(tree, "B");
  auto* c = findNode<SyncAction>(tree, "C");
  b->result = NodeStatus::FAILURE;
  // tick | seq     | A       | B       | C
  //  1   | FAILURE | SUCCESS | FAILURE | -        (children reset, index back to 0)
  //  2   | SUCCESS | SUCCESS | SUCCESS | SUCCESS  (B now succeeds; A ticked again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(b->ticks, 1);
  EXPECT_EQ(c->ticks, 0);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "B"), NodeStatus::IDLE);

  b->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 2);
  EXPECT_EQ(b->ticks, 2);
  EXPECT_EQ(c->ticks, 1);
}

TEST_F(Sequence, ResumesRunningChildWithoutRetickingEarlier_WhenChildRunning) {
  auto tree = create(R"(
    <Sequence name="seq">
      <SyncAction name="A"/><AsyncAction name="R"/><SyncAction name="C"/>
    </Sequence>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  auto* c = findNode<SyncAction>(tree, "C");
  // tick | seq     | A       | R       | C
  //  1   | RUNNING | SUCCESS | RUNNING | IDLE
  //  2   | RUNNING | SUCCESS | RUNNING | IDLE   (A not re-ticked)
  //  3   | SUCCESS | IDLE    | SUCCESS | SUCCESS (R finishes; everything reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "seq"), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "A"), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "R"), NodeStatus::RUNNING);
  EXPECT_EQ(c->ticks, 0);

  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(r->starts, 1);
  EXPECT_EQ(r->runnings, 1);
  EXPECT_EQ(c->ticks, 0);

  r->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(r->runnings, 2);
  EXPECT_EQ(c->ticks, 1);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "R"), NodeStatus::IDLE);
  EXPECT_EQ(r->halts, 0);
}

TEST_F(Sequence, ReturnsFailureAndRestartsFromFirst_WhenRunningChildFails) {
  auto tree = create(R"(
    <Sequence name="seq"><SyncAction name="A"/><AsyncAction name="R"/></Sequence>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  // tick | seq     | A       | R
  //  1   | RUNNING | SUCCESS | RUNNING
  //  2   | FAILURE | IDLE    | FAILURE (reset, not halted)
  //  3   | RUNNING | SUCCESS | RUNNING (restart from A, R started again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  r->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "R"), NodeStatus::IDLE);
  EXPECT_EQ(r->halts, 0);

  r->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
  EXPECT_EQ(r->starts, 2);
}

TEST_F(Sequence, HaltsRunningChildAndRestarts_WhenTreeHalted) {
  auto tree = create(R"(
    <Sequence name="seq"><SyncAction name="A"/><AsyncAction name="R"/></Sequence>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  // tick | seq     | A       | R
  //  1   | RUNNING | SUCCESS | RUNNING
  // halt | IDLE    | IDLE    | IDLE (onHalted once)
  //  2   | RUNNING | SUCCESS | RUNNING (index was reset by the halt)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(r->halts, 1);
  EXPECT_EQ(status(tree, "seq"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "R"), NodeStatus::IDLE);

  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
  EXPECT_EQ(r->starts, 2);
}

TEST_F(Sequence, PassesOverSkippedChild_WhenChildSkipped) {
  auto tree = create(R"(
    <Sequence name="seq">
      <TestCondition name="K"/><SyncAction name="B" _skipIf="true"/><SyncAction name="C"/>
    </Sequence>)");
  findNode<TestCondition>(tree, "K")->result = NodeStatus::SKIPPED;
  // tick | seq     | K       | B                  | C
  //  1   | SUCCESS | SKIPPED | SKIPPED (_skipIf) | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<TestCondition>(tree, "K")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "C")->ticks, 1);
}

TEST_F(Sequence, ReturnsSkippedAndGoesBackToIdle_WhenAllChildrenSkipped) {
  auto tree = create(R"(
    <Sequence name="seq">
      <SyncAction name="A" _skipIf="true"/><SyncAction name="B" _skipIf="true"/>
    </Sequence>)");
  // tick | seq               | A       | B
  //  1   | SKIPPED (-> IDLE) | SKIPPED | SKIPPED
  //  2   | SKIPPED (-> IDLE) | SKIPPED | SKIPPED
  // Canopy: a node whose tick returns SKIPPED goes back to IDLE (4.10 left RUNNING).
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "seq"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "seq"), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "A")->ticks, 0);
}

TEST_F(Sequence, CountsSkipsAcrossTicks_WhenRunningChildEndsSkipped) {
  auto tree = create(R"(
    <Sequence name="seq"><SyncAction name="K" _skipIf="true"/><AsyncAction name="R"/>
        </Sequence>)");
  auto* r = findNode<AsyncAction>(tree, "R");
  // tick | seq               | K       | R
  //  1   | RUNNING           | SKIPPED | RUNNING   (skipped_count 1)
  //  2   | SKIPPED (-> IDLE) | -       | SKIPPED   (skipped_count 2 == N)
  //  3   | RUNNING           | SKIPPED | RUNNING   (fresh activation, count reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  r->result = NodeStatus::SKIPPED;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  r->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(r->starts, 2);
  r->result = NodeStatus::SUCCESS;
  // tick | seq     | K       | R
  //  4   | SUCCESS | -       | SUCCESS   (1 skip of 2: SUCCESS)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Sequence, DoesNotHaltSkippedInnerSequence_WhenParentCompletes) {
  auto tree = create(R"(
    <Sequence name="outer">
      <Sequence name="inner" _onHalted="inner_halted := true">
        <SyncAction name="A" _skipIf="true"/>
      </Sequence>
      <SyncAction name="B"/>
    </Sequence>)");
  // tick | outer   | inner             | A       | B
  //  1   | SUCCESS | SKIPPED (-> IDLE) | SKIPPED | SUCCESS
  // The inner sequence is IDLE after returning SKIPPED, so resetting it at the
  // end of the outer sequence must not call haltNode() (no _onHalted).
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "inner"), NodeStatus::IDLE);
  EXPECT_FALSE(bb->getEntry("inner_halted")) << "inner_halted exists";
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 1);
}

TEST_F(Sequence, ThrowsLogicError_WhenChildReturnsIdle) {
  auto tree = create(R"(<Sequence name="seq"><IdleNode name="idle"/></Sequence>)");
  // tick | seq            | idle
  //  1   | throws (wrapped) | IDLE
  expectNodeError([&] { tree.tickExactlyOnce(); }, "seq",
                  "A children should not return IDLE");
}

TEST_F(Sequence, PropagatesNodeExecutionErrorOfChild_WhenChildThrows) {
  factory.registerSimpleAction(
      "Thrower", [](BT::TreeNode&) -> NodeStatus { throw std::runtime_error("boom"); });
  auto tree = create(R"(
    <Sequence name="seq"><SyncAction name="A"/><Thrower name="thrower"/></Sequence>)");
  // tick | seq     | A       | thrower
  //  1   | throws  | SUCCESS | throws -> NodeExecutionError naming "thrower"
  expectNodeError([&] { tree.tickExactlyOnce(); }, "thrower", "boom");
}

TEST_F(Sequence, ResumesAtTheChildThatThrew_WhenTickedAgainAfterTheException) {
  // 4.x keeps its child index in a member, so the index stays at the child
  // that threw; the children that completed before it do not run again.
  canopy_test::registerThrowOnce(factory, "ThrowOnce", NodeStatus::SUCCESS);
  auto tree = create(R"(
    <Sequence name="seq">
      <SyncAction name="A"/><ThrowOnce name="thrower"/><SyncAction name="B"/>
    </Sequence>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* b = findNode<SyncAction>(tree, "B");
  expectNodeError([&] { tree.tickExactlyOnce(); }, "thrower", "once");
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(b->ticks, 1);
  // Completed: the next tick starts from the first child again.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 2);
}

TEST_F(Sequence, KeepsTheSkipCountOfATickThatThrew_WhenTickedAgain) {
  // 4.x's skip count is a member too: a child skipped before the exception
  // still counts when the activation goes on, so that the Sequence reports
  // SKIPPED once every child was skipped. The yield variant of the loop
  // (AsyncSequence) keeps the index and the skip count too.
  for (const std::string tag : {"Sequence", "AsyncSequence"}) {
    const std::string thrower_id = "ThrowThenSkip" + tag;
    canopy_test::registerThrowOnce(factory, thrower_id, NodeStatus::SKIPPED);
    auto tree = create("<" + tag + R"( name="seq"><SyncAction name="A" _skipIf="true"/><)" +
                       thrower_id + R"( name="thrower"/></)" + tag + ">");
    expectNodeError([&] { tree.tickExactlyOnce(); }, "thrower", "once");
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED) << tag;
    EXPECT_EQ(findNode<SyncAction>(tree, "A")->ticks, 0) << tag;
  }
}

// ----------------------------------------------------------- AsyncSequence

constexpr const char* kAsyncSeq3 = R"(
  <AsyncSequence name="seq">
    <SyncAction name="A"/><SyncAction name="B"/><SyncAction name="C"/>
  </AsyncSequence>)";

TEST_F(AsyncSequence, YieldsAfterEachSynchronousChild_WhenTickedExactlyOnce) {
  auto tree = create(kAsyncSeq3);
  auto* a = findNode<SyncAction>(tree, "A");
  auto* b = findNode<SyncAction>(tree, "B");
  auto* c = findNode<SyncAction>(tree, "C");
  // tick | seq     | A       | B       | C
  //  1   | RUNNING | SUCCESS | IDLE    | IDLE    (yield, wake-up emitted)
  //  2   | RUNNING | SUCCESS | SUCCESS | IDLE    (yield)
  //  3   | SUCCESS | IDLE    | IDLE    | SUCCESS (last child: no yield)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(b->ticks, 0);
  EXPECT_EQ(status(tree, "A"), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(b->ticks, 1);
  EXPECT_EQ(c->ticks, 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c->ticks, 1);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "B"), NodeStatus::IDLE);
}

TEST_F(AsyncSequence, EmitsWakeUpSignal_WhenYielding) {
  auto tree = create(kAsyncSeq3);
  // tick | seq     | A
  //  1   | RUNNING | SUCCESS  -> a wake-up signal is pending afterwards
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(std::chrono::milliseconds(0)));
  // The signal was consumed by the sleep above.
  EXPECT_FALSE(tree.sleep(std::chrono::milliseconds(0)));
}

TEST_F(AsyncSequence, CompletesInOneLogicalTick_WhenTickOnceSeesWakeUp) {
  auto tree = create(kAsyncSeq3);
  // tickOnce | seq     | A, B, C
  //  1       | SUCCESS | SUCCESS each, ticked once (root re-ticked on wake-up)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  for (const char* name : {"A", "B", "C"}) {
    EXPECT_EQ(findNode<SyncAction>(tree, name)->ticks, 1) << name;
  }
}

TEST_F(AsyncSequence, ContinuesInSameTick_WhenAsyncChildCompletes) {
  auto tree = create(R"(
    <AsyncSequence name="seq">
      <AsyncAction name="R"/><SyncAction name="B"/><SyncAction name="C"/>
    </AsyncSequence>)");
  auto* r = findNode<AsyncAction>(tree, "R");
  auto* b = findNode<SyncAction>(tree, "B");
  auto* c = findNode<SyncAction>(tree, "C");
  // tick | seq     | R                         | B       | C
  //  1   | RUNNING | RUNNING                   | IDLE    | IDLE
  //  2   | RUNNING | SUCCESS (was RUNNING: no  | SUCCESS | IDLE  (B was IDLE: yield)
  //      |         | yield, B ticked this tick)|         |
  //  3   | SUCCESS | IDLE                      | IDLE    | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  r->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(b->ticks, 1);
  EXPECT_EQ(c->ticks, 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c->ticks, 1);
  EXPECT_EQ(r->starts, 1);
}

TEST_F(AsyncSequence, DoesNotYield_AfterSkippedChildOrLastChild) {
  auto tree = create(R"(
    <AsyncSequence name="seq">
      <SyncAction name="K" _skipIf="true"/><SyncAction name="B"/>
    </AsyncSequence>)");
  // tick | seq     | K       | B
  //  1   | SUCCESS | SKIPPED | SUCCESS (no yield after a skip, none after the last child)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 1);
}

TEST_F(AsyncSequence, ReturnsFailureAndRestarts_WhenChildFails) {
  auto tree = create(R"(
    <AsyncSequence name="seq"><SyncAction name="A"/><SyncAction name="B"/>
        </AsyncSequence>)");
  auto* a = findNode<SyncAction>(tree, "A");
  findNode<SyncAction>(tree, "B")->result = NodeStatus::FAILURE;
  // tick | seq     | A       | B
  //  1   | RUNNING | SUCCESS | IDLE
  //  2   | FAILURE | IDLE    | FAILURE -> IDLE
  //  3   | RUNNING | SUCCESS | IDLE    (restart from A)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
}

TEST_F(AsyncSequence, ReturnsSkipped_WhenAllChildrenSkipped) {
  auto tree = create(R"(
    <AsyncSequence name="seq">
      <SyncAction name="A" _skipIf="true"/><SyncAction name="B" _skipIf="true"/>
    </AsyncSequence>)");
  // tick | seq               | A, B
  //  1   | SKIPPED (-> IDLE) | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "seq"), NodeStatus::IDLE);
}

TEST_F(AsyncSequence, RestartsFromFirstChild_WhenHalted) {
  auto tree = create(R"(
    <AsyncSequence name="seq"><SyncAction name="A"/><AsyncAction name="R"/>
        </AsyncSequence>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  // tick | seq     | A       | R
  //  1   | RUNNING | SUCCESS | IDLE
  //  2   | RUNNING | SUCCESS | RUNNING
  // halt | IDLE    | IDLE    | IDLE (halted)
  //  3   | RUNNING | SUCCESS | IDLE  (index reset: A again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(r->starts, 1);
  tree.haltTree();
  EXPECT_EQ(r->halts, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
  EXPECT_EQ(r->starts, 1);
}

TEST_F(AsyncSequence, DoesNotYield_WhenNotPartOfATree) {
  BT::SequenceNode seq("seq", true);
  SyncAction a("A", BT::NodeConfig{});
  SyncAction b("B", BT::NodeConfig{});
  seq.addChild(&a);
  seq.addChild(&b);
  // tick | seq     | A       | B
  //  1   | SUCCESS | SUCCESS | SUCCESS (no wake-up instance: no yield)
  EXPECT_FALSE(seq.requiresWakeUp());
  EXPECT_EQ(seq.executeTick(), NodeStatus::SUCCESS);
  EXPECT_EQ(a.ticks, 1);
  EXPECT_EQ(b.ticks, 1);
}

// ------------------------------------------------------ SequenceWithMemory

TEST_F(SequenceWithMemory, YieldsAfterEachSynchronousChild_WhenTickedExactlyOnce) {
  auto tree = create(R"(
    <SequenceWithMemory name="seq">
      <AlwaysSuccess name="A"/><AlwaysSuccess name="B"/><AlwaysSuccess name="C"/>
    </SequenceWithMemory>)");
  // tick | seq     | A       | B       | C
  //  1   | RUNNING | SUCCESS | IDLE    | IDLE
  //  2   | RUNNING | SUCCESS | SUCCESS | IDLE
  //  3   | SUCCESS | IDLE    | IDLE    | SUCCESS -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "A"), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "B"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "B"), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "C"), NodeStatus::IDLE);
}

TEST_F(SequenceWithMemory, CompletesInOneLogicalTick_WhenTickOnceSeesWakeUp) {
  auto tree = create(R"(
    <SequenceWithMemory name="seq">
      <SyncAction name="A"/><SyncAction name="B"/><SyncAction name="C"/>
    </SequenceWithMemory>)");
  // tickOnce | seq     | A, B, C
  //  1       | SUCCESS | SUCCESS, each ticked once
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  for (const char* name : {"A", "B", "C"}) {
    EXPECT_EQ(findNode<SyncAction>(tree, name)->ticks, 1) << name;
  }
}

TEST_F(SequenceWithMemory, ResumesFromFailedChild_WhenTickedAgain) {
  auto tree = create(R"(
    <SequenceWithMemory name="seq">
      <SyncAction name="A"/><SyncAction name="B"/><SyncAction name="C"/>
    </SequenceWithMemory>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* b = findNode<SyncAction>(tree, "B");
  auto* c = findNode<SyncAction>(tree, "C");
  b->result = NodeStatus::FAILURE;
  // tick | seq     | A                   | B              | C
  //  1   | RUNNING | SUCCESS             | IDLE           | IDLE
  //  2   | FAILURE | SUCCESS (not reset) | FAILURE ->IDLE | IDLE
  //  3   | RUNNING | SUCCESS (not ticked)| SUCCESS        | IDLE   (B now succeeds)
  //  4   | SUCCESS | IDLE                | IDLE           | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "B"), NodeStatus::IDLE);
  EXPECT_EQ(c->ticks, 0);

  b->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(b->ticks, 2);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(c->ticks, 1);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
}

TEST_F(SequenceWithMemory, ExecutesEarlierChildrenOnce_WhenConditionFailsRepeatedly) {
  bb->set("runs", 0);
  bb->set("attempts", 0);
  auto tree = create(R"(
    <SequenceWithMemory name="seq">
      <Script code="runs := runs + 1"/>
      <SyncAction name="TestA"/>
      <ScriptCondition code="attempts := attempts + 1; attempts > 4"/>
      <SyncAction name="TestB"/>
      <SyncAction name="TestC"/>
    </SequenceWithMemory>)");
  // tickOnce | seq     | Script | TestA | condition       | TestB, TestC
  //  1..4    | FAILURE | once   | once  | FAILURE         | -
  //  5       | SUCCESS | -      | -     | SUCCESS         | SUCCESS
  for (int i = 1; i <= 4; ++i) {
    EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE) << "tick " << i;
  }
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("runs"), 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "TestA")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "TestB")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "TestC")->ticks, 1);
}

TEST_F(SequenceWithMemory, KeepsItsIndex_WhenHalted) {
  auto tree = create(R"(
    <SequenceWithMemory name="seq">
      <SyncAction name="A"/><AsyncAction name="R"/><SyncAction name="C"/>
    </SequenceWithMemory>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  auto* c = findNode<SyncAction>(tree, "C");
  // tick | seq     | A       | R                      | C
  //  1   | RUNNING | SUCCESS | IDLE                   | IDLE
  //  2   | RUNNING | SUCCESS | RUNNING                | IDLE
  // halt | IDLE    | IDLE    | IDLE (halted once)     | IDLE
  //  3   | RUNNING | IDLE    | RUNNING (started again)| IDLE   (A not re-ticked)
  //  4   | SUCCESS | IDLE    | SUCCESS (was RUNNING)  | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(r->halts, 1);
  EXPECT_EQ(status(tree, "seq"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);

  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(r->starts, 2);
  r->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c->ticks, 1);
  EXPECT_EQ(a->ticks, 1);
}

TEST_F(SequenceWithMemory, ResumesFailedAsyncChild_WhenItFailedWhileRunning) {
  auto tree = create(R"(
    <SequenceWithMemory name="seq"><SyncAction name="A"/><AsyncAction name="R"/>
        </SequenceWithMemory>)");
  auto* a = findNode<SyncAction>(tree, "A");
  auto* r = findNode<AsyncAction>(tree, "R");
  // tick | seq     | A       | R
  //  1   | RUNNING | SUCCESS | IDLE
  //  2   | RUNNING | SUCCESS | RUNNING
  //  3   | FAILURE | SUCCESS | FAILURE -> IDLE
  //  4   | RUNNING | SUCCESS | RUNNING (restarted; A not re-ticked)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  r->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "A"), NodeStatus::SUCCESS);
  r->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(r->starts, 2);
}

TEST_F(SequenceWithMemory, RestartsFromFirstChild_WhenCompleted) {
  auto tree = create(R"(
    <SequenceWithMemory name="seq"><SyncAction name="A"/><SyncAction name="B"/>
        </SequenceWithMemory>)");
  auto* a = findNode<SyncAction>(tree, "A");
  // tickOnce | seq     | A       | B
  //  1       | SUCCESS | SUCCESS | SUCCESS
  //  2       | SUCCESS | SUCCESS | SUCCESS (index was reset on completion)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 2);
}

TEST_F(SequenceWithMemory, PassesOverSkippedChildWithoutYield_WhenChildSkipped) {
  auto tree = create(R"(
    <SequenceWithMemory name="seq">
      <SyncAction name="K" _skipIf="true"/><SyncAction name="B"/>
    </SequenceWithMemory>)");
  // tick | seq     | K       | B
  //  1   | SUCCESS | SKIPPED | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 1);
}

TEST_F(SequenceWithMemory, ReturnsSkippedAndGoesBackToIdle_WhenAllChildrenSkipped) {
  auto tree = create(R"(
    <SequenceWithMemory name="seq">
      <SyncAction name="A" _skipIf="true"/><SyncAction name="B" _skipIf="true"/>
    </SequenceWithMemory>)");
  // tick | seq               | A, B
  //  1   | SKIPPED (-> IDLE) | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "seq"), NodeStatus::IDLE);
}

TEST_F(SequenceWithMemory, ThrowsLogicError_WhenChildReturnsIdle) {
  auto tree =
      create(R"(<SequenceWithMemory name="seq"><IdleNode/></SequenceWithMemory>)");
  // tick | seq    | IdleNode
  //  1   | throws | IDLE
  expectNodeError([&] { tree.tickExactlyOnce(); }, "seq",
                  "A children should not return IDLE");
}

// ---------------------------------------------------------------- haltTree

TEST_F(HaltTree, HaltsOnlyRunningNodesAndLeavesAllIdle_WhenCalled) {
  bb->set("seq_halts", 0);
  auto tree = create(R"(
    <Sequence name="seq" _onHalted="seq_halts := seq_halts + 1">
      <SyncAction name="A" _onHalted="a_halted := true"/>
      <AsyncAction name="R" _onHalted="r_halted := true"/>
      <AsyncAction name="N" _onHalted="n_halted := true"/>
    </Sequence>)");
  auto* r = findNode<AsyncAction>(tree, "R");
  auto* n = findNode<AsyncAction>(tree, "N");
  // tick | seq     | A       | R       | N
  //  1   | RUNNING | SUCCESS | RUNNING | IDLE
  // halt | IDLE    | IDLE    | IDLE    | IDLE   (only seq and R run _onHalted)
  // halt | IDLE    | IDLE    | IDLE    | IDLE   (nothing RUNNING: no _onHalted)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  for (const char* name : {"seq", "A", "R", "N"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
  EXPECT_EQ(bb->get<int>("seq_halts"), 1);
  EXPECT_TRUE(bb->getEntry("r_halted")) << "r_halted missing";
  EXPECT_FALSE(bb->getEntry("a_halted")) << "a_halted exists";
  EXPECT_FALSE(bb->getEntry("n_halted")) << "n_halted exists";
  EXPECT_EQ(r->halts, 1);
  EXPECT_EQ(n->halts, 0);

  tree.haltTree();
  EXPECT_EQ(bb->get<int>("seq_halts"), 1);
  EXPECT_EQ(r->halts, 1);
}

}  // namespace
