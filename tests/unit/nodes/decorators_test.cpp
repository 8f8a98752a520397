// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of the untimed decorators (spec 03 §4.1, §4.2, §4.5, §4.8,
// §4.9, §4.11, §4.12): Inverter, ForceSuccess, ForceFailure,
// KeepRunningUntilFailure, RunOnce, Precondition, SkipUnlessUpdated,
// WaitValueUpdate and SubTree. Repeat and RetryUntilSuccessful:
// repeat_retry_test.cpp.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "node_test_helpers.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::DecoFixture;
using canopy_test::findNode;
using canopy_test::mainTree;
using canopy_test::SyncAction;

using Inverter = DecoFixture;
using ForceSuccess = DecoFixture;
using ForceFailure = DecoFixture;
using KeepRunningUntilFailure = DecoFixture;
using RunOnce = DecoFixture;
using SubTree = DecoFixture;
using SkipUnlessUpdated = DecoFixture;
using WaitValueUpdate = DecoFixture;
using Precondition = DecoFixture;

// ----------------------------------------------- Inverter / Force* (§4.1-4.2)

// tick | deco    | X
//  1   | (row)   | (row) -> IDLE
TEST_F(Inverter, ReturnsFailure_WhenChildSucceeds) {
  checkSyncRow("Inverter", NodeStatus::SUCCESS, NodeStatus::FAILURE);
}
TEST_F(Inverter, ReturnsSuccess_WhenChildFails) {
  checkSyncRow("Inverter", NodeStatus::FAILURE, NodeStatus::SUCCESS);
}
TEST_F(Inverter, ReturnsSkipped_WhenChildSkipped) {
  checkSyncRow("Inverter", NodeStatus::SKIPPED, NodeStatus::SKIPPED);
}
TEST_F(Inverter, ReturnsRunningAndHaltsChild_WhenChildRunning) {
  checkRunningRow("Inverter");
}

TEST_F(Inverter, InvertsAsyncResult_WhenRunningChildCompletes) {
  auto tree = create(R"(<Inverter name="deco"><AsyncAction name="X"/></Inverter>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | deco    | X
  //  1   | RUNNING | RUNNING
  //  2   | FAILURE | SUCCESS -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
}

TEST_F(ForceSuccess, ReturnsSuccess_WhenChildSucceeds) {
  checkSyncRow("ForceSuccess", NodeStatus::SUCCESS, NodeStatus::SUCCESS);
}
TEST_F(ForceSuccess, ReturnsSuccess_WhenChildFails) {
  checkSyncRow("ForceSuccess", NodeStatus::FAILURE, NodeStatus::SUCCESS);
}
TEST_F(ForceSuccess, ReturnsSkipped_WhenChildSkipped) {
  checkSyncRow("ForceSuccess", NodeStatus::SKIPPED, NodeStatus::SKIPPED);
}
TEST_F(ForceSuccess, ReturnsRunningAndHaltsChild_WhenChildRunning) {
  checkRunningRow("ForceSuccess");
}

TEST_F(ForceFailure, ReturnsFailure_WhenChildSucceeds) {
  checkSyncRow("ForceFailure", NodeStatus::SUCCESS, NodeStatus::FAILURE);
}
TEST_F(ForceFailure, ReturnsFailure_WhenChildFails) {
  checkSyncRow("ForceFailure", NodeStatus::FAILURE, NodeStatus::FAILURE);
}
TEST_F(ForceFailure, ReturnsSkipped_WhenChildSkipped) {
  checkSyncRow("ForceFailure", NodeStatus::SKIPPED, NodeStatus::SKIPPED);
}
TEST_F(ForceFailure, ReturnsRunningAndHaltsChild_WhenChildRunning) {
  checkRunningRow("ForceFailure");
}

// ------------------------------------------- KeepRunningUntilFailure (§4.5)

TEST_F(KeepRunningUntilFailure, ReturnsRunningAndRestartsChild_WhenChildSucceeds) {
  auto tree = create(
      R"(<KeepRunningUntilFailure name="k"><SyncAction name="X"/>
          </KeepRunningUntilFailure>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | k       | X
  //  1-3 | RUNNING | SUCCESS -> IDLE
  //  4   | FAILURE | FAILURE -> IDLE
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(x->ticks, i);
    EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  }
  x->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
}

TEST_F(KeepRunningUntilFailure, ReturnsFailure_WhenChildFails) {
  checkSyncRow("KeepRunningUntilFailure", NodeStatus::FAILURE, NodeStatus::FAILURE);
}

TEST_F(KeepRunningUntilFailure, ReturnsRunningAndHaltsChild_WhenChildRunning) {
  checkRunningRow("KeepRunningUntilFailure");
}

TEST_F(KeepRunningUntilFailure, ReturnsRunning_WhenChildSkipped) {
  auto tree = create(
      R"(<KeepRunningUntilFailure name="k"><SyncAction name="X" _skipIf="true"/>
          </KeepRunningUntilFailure>)");
  // tick | k       | X
  //  1   | RUNNING | SKIPPED   (its own RUNNING status, kept for compatibility)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
}

// ----------------------------------------------------------- RunOnce (§4.8)

TEST_F(RunOnce, ReturnsSkippedAfterFirstCompletion_WhenThenSkipDefault) {
  auto tree = create(R"(<RunOnce name="once"><SyncAction name="X"/></RunOnce>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | once    | X
  //  1   | SUCCESS | SUCCESS -> IDLE
  //  2   | SKIPPED | not ticked
  //  3   | SKIPPED | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(x->ticks, 1);
}

TEST_F(RunOnce, ReturnsRememberedResult_WhenThenSkipFalse) {
  for (NodeStatus result : {NodeStatus::SUCCESS, NodeStatus::FAILURE}) {
    auto tree = create(
        R"(<RunOnce name="once" then_skip="false"><SyncAction name="X"/></RunOnce>)");
    auto* x = findNode<SyncAction>(tree, "X");
    x->result = result;
    // tick | once   | X
    //  1   | result | result
    //  2   | result | not ticked (remembered)
    EXPECT_EQ(tree.tickExactlyOnce(), result);
    x->result = result == NodeStatus::SUCCESS ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
    EXPECT_EQ(tree.tickExactlyOnce(), result);
    EXPECT_EQ(x->ticks, 1);
  }
}

TEST_F(RunOnce, WaitsForAsyncChild_WhenChildRunning) {
  auto tree = create(R"(<RunOnce name="once"><AsyncAction name="X"/></RunOnce>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | once    | X
  //  1-2 | RUNNING | RUNNING
  //  3   | FAILURE | FAILURE -> IDLE
  //  4   | SKIPPED | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(x->starts, 1);
  EXPECT_EQ(x->runnings, 2);
}

TEST_F(RunOnce, KeepsMemory_WhenTreeHaltedAfterCompletion) {
  auto tree = create(R"(<RunOnce name="once"><SyncAction name="X"/></RunOnce>)");
  // tick | once    | X
  //  1   | SUCCESS | SUCCESS
  // halt | IDLE    | IDLE
  //  2   | SKIPPED | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  tree.haltTree();
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(RunOnce, RestartsChild_WhenHaltedBeforeCompletion) {
  auto tree = create(R"(<RunOnce name="once"><AsyncAction name="X"/></RunOnce>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | once    | X
  //  1   | RUNNING | RUNNING
  // halt | IDLE    | halted
  //  2   | RUNNING | RUNNING (started again: never completed)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(x->halts, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->starts, 2);
}

TEST_F(RunOnce, TicksChildAgain_WhenChildWasSkipped) {
  bb->set("skip", true);
  auto tree =
      create(R"(<RunOnce name="once"><SyncAction name="X" _skipIf="skip"/></RunOnce>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | skip  | once    | X
  //  1   | true  | SKIPPED | SKIPPED (not a completion)
  //  2   | false | SUCCESS | SUCCESS
  //  3   | false | SKIPPED | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  bb->set("skip", false);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(x->ticks, 1);
}

// ----------------------------------------------------------- SubTree (§4.12)

constexpr const char* kSubDef = R"(
<BehaviorTree ID="Sub">
  <AsyncAction name="Inner"/>
</BehaviorTree>
)";

TEST_F(SubTree, PassesThroughChildResults_WhenSubtreeRootCompletes) {
  auto tree = create(R"(<SubTree ID="Sub" name="sub"/>)", kSubDef);
  auto* inner = findNode<AsyncAction>(tree, "Inner");
  ASSERT_NE(inner, nullptr);
  // tick | sub     | Inner
  //  1   | RUNNING | RUNNING
  //  2   | RUNNING | RUNNING
  //  3   | SUCCESS | SUCCESS -> IDLE
  //  4   | FAILURE | FAILURE -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "sub"), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  inner->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "Inner"), NodeStatus::IDLE);
  inner->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "Inner"), NodeStatus::IDLE);
  EXPECT_EQ(inner->starts, 2);
}

TEST_F(SubTree, HaltsSubtreeNodes_WhenTreeHalted) {
  auto tree = create(R"(<Sequence><SubTree ID="Sub" name="sub"/></Sequence>)", kSubDef);
  auto* inner = findNode<AsyncAction>(tree, "Inner");
  // tick | sub     | Inner
  //  1   | RUNNING | RUNNING
  // halt | IDLE    | halted -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(inner->halts, 1);
  EXPECT_EQ(status(tree, "sub"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "Inner"), NodeStatus::IDLE);
}

TEST_F(SubTree, PassesSkipped_WhenSubtreeRootSkipped) {
  auto tree = create(
      R"(
    <Sequence name="seq"><SubTree ID="Sub" name="sub"/><SyncAction name="B"/>
        </Sequence>)",
      R"(<BehaviorTree ID="Sub"><SyncAction name="Inner" _skipIf="true"/>
          </BehaviorTree>)");
  // tick | seq     | sub               | Inner   | B
  //  1   | SUCCESS | SKIPPED (-> IDLE) | SKIPPED | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "sub"), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "Inner")->ticks, 0);
}

// --------------------------------------------- SkipUnlessUpdated (§4.11)

TEST_F(SkipUnlessUpdated, ReturnsSkippedWithoutTicking_WhenEntryMissing) {
  auto tree = create(
      R"(<SkipUnlessUpdated name="s" entry="{k}"><SyncAction name="X"/>
          </SkipUnlessUpdated>)");
  // tick | s       | X
  //  1   | SKIPPED | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0);
}

TEST_F(SkipUnlessUpdated, TicksChildOncePerWrite_WhenEntryUpdated) {
  for (const char* entry : {"{k}", "k"}) {
    auto bb2 = BT::Blackboard::create();
    bb2->set("k", 1);
    auto tree = factory.createTreeFromText(
        mainTree(std::string("<SkipUnlessUpdated name=\"s\" entry=\"") + entry +
                 "\"><SyncAction name=\"X\"/></SkipUnlessUpdated>"),
        bb2);
    auto* x = findNode<SyncAction>(tree, "X");
    // tick | write | s       | X
    //  1   | (k=1) | SUCCESS | SUCCESS   (first check after a write: updated)
    //  2   | -     | SKIPPED | -
    //  3   | k=2   | SUCCESS | SUCCESS
    //  4   | -     | SKIPPED | -
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS) << entry;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED) << entry;
    bb2->set("k", 2);
    x->result = NodeStatus::FAILURE;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE) << entry;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED) << entry;
    EXPECT_EQ(x->ticks, 2) << entry;
  }
}

TEST_F(SkipUnlessUpdated, TicksRunningChildWithoutCheck_WhenChildRunning) {
  bb->set("k", 1);
  auto tree = create(
      R"(<SkipUnlessUpdated name="s" entry="{k}"><AsyncAction name="X"/>
          </SkipUnlessUpdated>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | s       | X
  //  1   | RUNNING | RUNNING (updated)
  //  2   | RUNNING | RUNNING (no write, but child running: no check)
  //  3   | SUCCESS | SUCCESS
  //  4   | SKIPPED | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->runnings, 1);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(x->starts, 1);
}

TEST_F(SkipUnlessUpdated, ForgetsRunningChild_WhenHalted) {
  bb->set("k", 1);
  auto tree = create(
      R"(<SkipUnlessUpdated name="s" entry="{k}"><AsyncAction name="X"/>
          </SkipUnlessUpdated>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | s       | X
  //  1   | RUNNING | RUNNING
  // halt | IDLE    | halted
  //  2   | SKIPPED | not ticked (no new write)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(x->halts, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(x->starts, 1);
}

TEST_F(SkipUnlessUpdated, CountsWriteAfterCreation_WhenEntryWrittenLater) {
  auto tree = create(
      R"(<SkipUnlessUpdated name="s" entry="k"><SyncAction name="X"/>
          </SkipUnlessUpdated>)");
  // tick | s       | X
  //  1   | SKIPPED | -        (no entry)
  //  2   | SUCCESS | SUCCESS  (k written between the ticks)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  bb->set("k", std::string("v"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(SkipUnlessUpdated, ThrowsLogicErrorAtCreation_WhenEntryPortMissing) {
  try {
    auto tree =
        create(R"(<SkipUnlessUpdated name="s"><SyncAction/></SkipUnlessUpdated>)");
    ADD_FAILURE() << "tree created";
  } catch (const BT::LogicError& e) {
    EXPECT_NE(std::string(e.what()).find("Missing port 'entry' in"), std::string::npos)
        << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected LogicError, got: " << e.what();
  }
}

// ------------------------------------------------ WaitValueUpdate (§4.11)

TEST_F(WaitValueUpdate, ReturnsRunningUntilWrite_WhenEntryNotUpdated) {
  auto tree = create(
      R"(<WaitValueUpdate name="w" entry="{k}"><SyncAction name="X"/>
          </WaitValueUpdate>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | write | w       | X
  //  1   | -     | RUNNING | -  (entry missing)
  //  2   | k=1   | SUCCESS | SUCCESS
  //  3   | -     | RUNNING | -  (not updated since)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 0);
  bb->set("k", 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 1);
}

TEST_F(WaitValueUpdate, ForgetsRunningChild_WhenHalted) {
  bb->set("k", 1);
  auto tree = create(
      R"(<WaitValueUpdate name="w" entry="{k}"><AsyncAction name="X"/>
          </WaitValueUpdate>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | w       | X
  //  1   | RUNNING | RUNNING
  // halt | IDLE    | halted
  //  2   | RUNNING | not ticked (waiting for a new write)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->starts, 1);
  EXPECT_EQ(x->runnings, 0);
}

// ------------------------------------------------------ Precondition (§4.9)

TEST_F(Precondition, TicksChildAndReturnsItsResult_WhenConditionTrue) {
  bb->set("x", 2);
  auto tree = create(
      R"(<Precondition name="pre" if="x > 1"><SyncAction name="X"/></Precondition>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | pre     | X
  //  1   | SUCCESS | SUCCESS -> IDLE
  //  2   | FAILURE | FAILURE -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  x->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->ticks, 2);
}

TEST_F(Precondition, TestsTheConditionAgain_AfterARunWhoseChildWasSkipped) {
  bb->set("ok", true);
  bb->set("skip", true);
  auto tree = create(
      R"(<Precondition if="ok" else="FAILURE"><SyncAction name="X" _skipIf="skip"/></Precondition>)");
  // tick | ok    | skip  | result
  //  1   | true  | true  | SKIPPED (X skipped)
  //  2   | false | false | FAILURE: `if` is false (it ticked X without testing it)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  bb->set("ok", false);
  bb->set("skip", false);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0);
}

TEST_F(Precondition, ReturnsElseStatusWithoutTicking_WhenConditionFalse) {
  struct Row {
    std::string else_attr;
    NodeStatus expected;
  };
  const std::vector<Row> rows = {{"", NodeStatus::FAILURE},
                                 {" else=\"SUCCESS\"", NodeStatus::SUCCESS},
                                 {" else=\"FAILURE\"", NodeStatus::FAILURE},
                                 {" else=\"RUNNING\"", NodeStatus::RUNNING},
                                 {" else=\"SKIPPED\"", NodeStatus::SKIPPED}};
  for (const auto& row : rows) {
    auto bb2 = BT::Blackboard::create();
    bb2->set("x", 0);
    auto tree = factory.createTreeFromText(
        mainTree("<Precondition name=\"pre\" if=\"x > 1\"" + row.else_attr +
                 "><SyncAction name=\"X\"/></Precondition>"),
        bb2);
    // tick | pre          | X
    //  1   | else status  | not ticked
    EXPECT_EQ(tree.tickExactlyOnce(), row.expected) << row.else_attr;
    EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0) << row.else_attr;
  }
}

TEST_F(Precondition, EvaluatesConditionOncePerChildExecution_WhenChildRunning) {
  bb->set("x", 2);
  auto tree = create(
      R"(<Precondition name="pre" if="x > 1"><AsyncAction name="X"/></Precondition>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | x | pre     | X
  //  1   | 2 | RUNNING | RUNNING
  //  2   | 0 | RUNNING | RUNNING (condition not re-evaluated)
  //  3   | 0 | SUCCESS | SUCCESS
  //  4   | 0 | FAILURE | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  bb->set("x", 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->starts, 1);
  EXPECT_EQ(x->runnings, 2);
}

TEST_F(Precondition, ReevaluatesCondition_WhenHaltedWhileChildRunning) {
  bb->set("x", 2);
  auto tree = create(
      R"(<Precondition name="pre" if="x > 1"><AsyncAction name="X"/></Precondition>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | x | pre     | X
  //  1   | 2 | RUNNING | RUNNING
  // halt |   | IDLE    | halted  (Canopy forgets "child running")
  //  2   | 0 | FAILURE | not started
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(x->halts, 1);
  bb->set("x", 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->starts, 1);
}

TEST_F(Precondition, WaitsForCondition_WhenElseIsRunning) {
  bb->set("go", false);
  auto tree = create(
      R"(<Precondition name="pre" if="go" else="RUNNING"><SyncAction name="X"/>
          </Precondition>)");
  // tick | go    | pre     | X
  //  1   | false | RUNNING | -
  //  2   | true  | SUCCESS | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  bb->set("go", true);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(Precondition, DoesNotSetRunningItself_WhenConditionFalse) {
  bb->set("x", 0);
  auto tree = create(
      R"(<Precondition name="pre" if="x > 1"><SyncAction name="X"/></Precondition>)");
  canopy_test::TransitionRecorder recorder(tree);
  // tick | pre                         | X
  //  1   | IDLE -> FAILURE (no RUNNING) | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  ASSERT_FALSE(recorder.transitions.empty());
  EXPECT_EQ(recorder.transitions.front(), "pre:IDLE->FAILURE");
}

TEST_F(Precondition, ElseThatIsNotAStatus_IsReportedWithItsText) {
  auto tree = create(
      R"(<Precondition name="pre" if="false" else="bogus"><SyncAction/></Precondition>)");
  // tick | pre
  //  1   | throws RuntimeError (wrapped): "else" is there but is not a status
  try {
    tree.tickExactlyOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& error) {
    const std::string message = error.originalMessage();
    EXPECT_EQ(message.rfind("Missing parameter [else] in Precondition: ", 0), 0u) << message;
    EXPECT_NE(message.find("bogus"), std::string::npos) << message;
  }
}

TEST_F(Precondition, ThrowsAtCreation_WhenIfMissing) {
  try {
    auto tree = create(R"(<Precondition name="pre"><SyncAction/></Precondition>)");
    ADD_FAILURE() << "tree created";
  } catch (const BT::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("Missing parameter [if] in Precondition"),
              std::string::npos)
        << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected RuntimeError, got: " << e.what();
  }
}

}  // namespace
