// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of IfThenElse, WhileDoElse, Switch2..Switch6 and TryCatch
// (spec 03 §3).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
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

class CondFixture : public ::testing::Test {
 protected:
  CondFixture() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<IdleNode>("IdleNode");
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

using IfThenElse = CondFixture;
using WhileDoElse = CondFixture;
using Switch = CondFixture;
using TryCatch = CondFixture;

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

// ------------------------------------------------------------------ Switch

/// <SwitchN name="sw" variable="{var}" case_i="c<i>">B1..BN, D</SwitchN>
std::string switchXml(int n) {
  std::string xml = "<Switch" + std::to_string(n) + " name=\"sw\" variable=\"{var}\"";
  for (int i = 1; i <= n; ++i) {
    xml += " case_" + std::to_string(i) + "=\"c" + std::to_string(i) + "\"";
  }
  xml += ">";
  for (int i = 1; i <= n; ++i) {
    xml += "<SyncAction name=\"B" + std::to_string(i) + "\"/>";
  }
  xml += "<SyncAction name=\"D\"/></Switch" + std::to_string(n) + ">";
  return xml;
}

/// Ticks every case of a SwitchN, then the default, checking the right child runs.
void checkEveryCase(BT::BehaviorTreeFactory& factory, int n) {
  auto bb = BT::Blackboard::create();
  auto tree = factory.createTreeFromText(mainTree(switchXml(n)), bb);
  std::vector<SyncAction*> children;
  for (int i = 1; i <= n; ++i) {
    children.push_back(findNode<SyncAction>(tree, "B" + std::to_string(i)));
  }
  children.push_back(findNode<SyncAction>(tree, "D"));
  // tick i (1..N) | sw: SUCCESS | B<i>: SUCCESS, others not ticked
  // tick N+1      | sw: SUCCESS | D: SUCCESS (no case matches)
  for (int i = 1; i <= n + 1; ++i) {
    bb->set("var", i <= n ? "c" + std::to_string(i) : std::string("none"));
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS)
        << "Switch" << n << " tick " << i;
    for (int j = 1; j <= n + 1; ++j) {
      EXPECT_EQ(children[j - 1]->ticks, j <= i ? 1 : 0)
          << "Switch" << n << " tick " << i << " child " << j;
    }
  }
}

using Switch2 = CondFixture;
using Switch3 = CondFixture;
using Switch4 = CondFixture;
using Switch5 = CondFixture;
using Switch6 = CondFixture;

TEST_F(Switch2, TicksMatchingChildOrDefault_WhenVariableSelectsEachCase) {
  checkEveryCase(factory, 2);
}
TEST_F(Switch3, TicksMatchingChildOrDefault_WhenVariableSelectsEachCase) {
  checkEveryCase(factory, 3);
}
TEST_F(Switch4, TicksMatchingChildOrDefault_WhenVariableSelectsEachCase) {
  checkEveryCase(factory, 4);
}
TEST_F(Switch5, TicksMatchingChildOrDefault_WhenVariableSelectsEachCase) {
  checkEveryCase(factory, 5);
}
TEST_F(Switch6, TicksMatchingChildOrDefault_WhenVariableSelectsEachCase) {
  checkEveryCase(factory, 6);
}

TEST_F(Switch, TicksDefault_WhenVariableMissing) {
  auto tree = create(switchXml(2));
  // tick | sw      | B1, B2 | D
  //  1   | SUCCESS | -      | SUCCESS   ({var} does not exist)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "D")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "B1")->ticks, 0);
}

TEST_F(Switch, ReturnsChildFailure_WhenSelectedChildFails) {
  bb->set("var", std::string("c1"));
  auto tree = create(switchXml(2));
  findNode<SyncAction>(tree, "B1")->result = NodeStatus::FAILURE;
  // tick | sw      | B1      | B2 | D
  //  1   | FAILURE | FAILURE | -  | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "D")->ticks, 0);
}

TEST_F(Switch, HaltsPreviousRunningChild_WhenVariableChanges) {
  bb->set("var", std::string("c1"));
  auto tree = create(R"(
    <Switch2 name="sw" variable="{var}" case_1="c1" case_2="c2">
      <AsyncAction name="B1"/><AsyncAction name="B2"/><AsyncAction name="D"/>
    </Switch2>)");
  auto* b1 = findNode<AsyncAction>(tree, "B1");
  auto* b2 = findNode<AsyncAction>(tree, "B2");
  // tick | var | sw      | B1             | B2      | D
  //  1   | c1  | RUNNING | RUNNING        | IDLE    | IDLE
  //  2   | c1  | RUNNING | RUNNING        | IDLE    | IDLE
  //  3   | c2  | RUNNING | halted -> IDLE | RUNNING | IDLE
  //  4   | c2  | SUCCESS | IDLE           | SUCCESS | IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "sw"), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(b1->runnings, 1);
  bb->set("var", std::string("c2"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(b1->halts, 1);
  EXPECT_EQ(b2->starts, 1);
  EXPECT_EQ(status(tree, "B1"), NodeStatus::IDLE);
  b2->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  for (const char* name : {"sw", "B1", "B2", "D"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
}

TEST_F(Switch, ReturnsSkippedWithoutFallingBackToDefault_WhenSelectedChildSkipped) {
  bb->set("var", std::string("c1"));
  auto tree = create(R"(
    <Switch2 name="sw" variable="{var}" case_1="c1" case_2="c2">
      <SyncAction name="B1" _skipIf="true"/><SyncAction name="B2"/><SyncAction name="D"/>
    </Switch2>)");
  // tick | sw      | B1      | B2 | D
  //  1   | SKIPPED | SKIPPED | -  | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(findNode<SyncAction>(tree, "D")->ticks, 0);
  EXPECT_EQ(status(tree, "sw"), NodeStatus::IDLE);
}

TEST_F(Switch, DoesNotSetRunningItself_WhenChildCompletesSynchronously) {
  bb->set("var", std::string("c1"));
  auto tree = create(switchXml(2));
  canopy_test::TransitionRecorder recorder(tree);
  // tick | sw                        | B1
  //  1   | IDLE -> SUCCESS (no RUNNING) | IDLE -> SUCCESS -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  std::vector<std::string> sw;
  for (const auto& t : recorder.transitions) {
    if (t.rfind("sw:", 0) == 0) {
      sw.push_back(t);
    }
  }
  EXPECT_EQ(sw, (std::vector<std::string>{"sw:IDLE->SUCCESS", "sw:SUCCESS->IDLE"}));
}

TEST_F(Switch, ComparesNumerically_WhenTextsDiffer) {
  factory.registerScriptingEnum("RED", 7);
  struct Case {
    std::string variable;
    std::string case_value;
    bool match;
  };
  const std::vector<Case> cases = {
      {"1", "01", true},            // integers
      {"1abc", "1", false},         // trailing characters: no number
      {"42.0", "42", true},         // doubles
      {"0.1", "0.10000001", true},  // within FLT_EPSILON
      {"0.1", "0.1001", false},     // beyond FLT_EPSILON
      {"7", "RED", true},           // enum name counts as its value
      {"abc", "ABC", false},        // plain strings are case-sensitive
  };
  for (const auto& c : cases) {
    auto bb2 = BT::Blackboard::create();
    bb2->set("var", c.variable);
    auto tree = factory.createTreeFromText(
        mainTree("<Switch2 name=\"sw\" variable=\"{var}\" case_1=\"" + c.case_value +
                 "\" case_2=\"zzz\"><SyncAction name=\"B1\"/><SyncAction name=\"B2\"/>"
                 "<SyncAction name=\"D\"/></Switch2>"),
        bb2);
    // tick | sw      | B1 (match) or D (no match)
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(findNode<SyncAction>(tree, "B1")->ticks, c.match ? 1 : 0)
        << c.variable << " vs " << c.case_value;
    EXPECT_EQ(findNode<SyncAction>(tree, "D")->ticks, c.match ? 0 : 1)
        << c.variable << " vs " << c.case_value;
  }
}

TEST_F(Switch, MatchesNumericBlackboardEntries_WhenVariableIsNotAString) {
  for (int kind = 0; kind < 2; ++kind) {
    // An untyped entry accepts the Switch's std::string port at creation and
    // becomes numeric with the first set<T>() (spec 04 §6.4, §8).
    auto bb2 = BT::Blackboard::create();
    bb2->createEntry("var", BT::TypeInfo());
    auto tree = factory.createTreeFromText(
        mainTree(R"(<Switch2 name="sw" variable="{var}" case_1="42" case_2="43">
                      <SyncAction name="B1"/><SyncAction name="B2"/><SyncAction name="D"/>
                    </Switch2>)"),
        bb2);
    if (kind == 0) {
      bb2->set("var", 42);
    } else {
      bb2->set("var", 42.0);  // read as "42.000000", equal to "42" as a double
    }
    // tick | sw      | B1      | D
    //  1   | SUCCESS | SUCCESS | -
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(findNode<SyncAction>(tree, "B1")->ticks, 1)
        << (kind == 0 ? "int" : "double");
    EXPECT_EQ(findNode<SyncAction>(tree, "D")->ticks, 0)
        << (kind == 0 ? "int" : "double");
  }
}

TEST_F(Switch, IgnoresMissingCasePorts_WhenSomeCasesAbsent) {
  bb->set("var", std::string("x"));
  auto tree = create(R"(
    <Switch3 name="sw" variable="{var}" case_1="a" case_3="x">
      <SyncAction name="B1"/><SyncAction name="B2"/><SyncAction name="B3"/>
          <SyncAction name="D"/>
    </Switch3>)");
  // tick | sw      | B1, B2 | B3      | D
  //  1   | SUCCESS | -      | SUCCESS | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "B3")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "D")->ticks, 0);
}

TEST_F(Switch, ReadsVariableEveryTick_WhenBlackboardChanges) {
  bb->set("var", std::string("c2"));
  auto tree = create(switchXml(2));
  // tick | var | sw      | B1      | B2      | D
  //  1   | c2  | SUCCESS | -       | SUCCESS | -
  //  2   | c1  | SUCCESS | SUCCESS | -       | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  bb->set("var", std::string("c1"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "B1")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "B2")->ticks, 1);
}

TEST_F(Switch, ThrowsAtTick_WhenChildCountIsWrong) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree = create(R"(
    <Switch2 name="sw" variable="a" case_1="a" case_2="b">
      <SyncAction/><SyncAction/>
    </Switch2>)"));
  // tick | sw
  //  1   | throws LogicError (wrapped)
  expectNodeError(
      [&] { tree.tickExactlyOnce(); }, "sw",
      "Wrong number of children in SwitchNode; must be (num_cases + default)");
}

TEST_F(Switch, HaltsRunningChild_WhenTreeHalted) {
  bb->set("var", std::string("c1"));
  auto tree = create(R"(
    <Switch2 name="sw" variable="{var}" case_1="c1" case_2="c2">
      <AsyncAction name="B1"/><AsyncAction name="B2"/><AsyncAction name="D"/>
    </Switch2>)");
  // tick | sw      | B1
  //  1   | RUNNING | RUNNING
  // halt | IDLE    | halted -> IDLE
  //  2   | RUNNING | RUNNING (started again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  auto* b1 = findNode<AsyncAction>(tree, "B1");
  EXPECT_EQ(b1->halts, 1);
  EXPECT_EQ(status(tree, "sw"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(b1->starts, 2);
}

// ---------------------------------------------------------------- TryCatch

TEST_F(TryCatch, ReturnsSuccessWithoutCatch_WhenTryBlockSucceeds) {
  auto tree = create(R"(
    <TryCatch name="tc"><SyncAction name="T1"/><SyncAction name="T2"/>
        <SyncAction name="X"/></TryCatch>)");
  // tick | tc      | T1      | T2      | X (catch)
  //  1   | SUCCESS | SUCCESS | SUCCESS | not ticked   (all reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "T2")->ticks, 1);
  EXPECT_EQ(status(tree, "T1"), NodeStatus::IDLE);
}

TEST_F(TryCatch, TicksCatchInSameTickAndFails_WhenTryChildFails) {
  auto tree = create(R"(
    <TryCatch name="tc"><SyncAction name="T1"/><SyncAction name="T2"/>
        <SyncAction name="X"/></TryCatch>)");
  findNode<SyncAction>(tree, "T1")->result = NodeStatus::FAILURE;
  // tick | tc      | T1      | T2 | X
  //  1   | FAILURE | FAILURE | -  | SUCCESS (catch result ignored: FAILURE)
  //  2   | FAILURE | FAILURE | -  | FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "T2")->ticks, 0);
  findNode<SyncAction>(tree, "X")->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 2);
  for (const char* name : {"tc", "T1", "T2", "X"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
}

TEST_F(TryCatch, KeepsTickingCatchOnly_WhenCatchRunning) {
  auto tree = create(R"(
    <TryCatch name="tc"><SyncAction name="T1"/><AsyncAction name="X"/></TryCatch>)");
  auto* t1 = findNode<SyncAction>(tree, "T1");
  auto* x = findNode<AsyncAction>(tree, "X");
  t1->result = NodeStatus::FAILURE;
  // tick | tc      | T1                  | X
  //  1   | RUNNING | FAILURE -> IDLE     | RUNNING
  //  2   | RUNNING | -                   | RUNNING
  //  3   | FAILURE | -                   | SUCCESS (-> FAILURE)
  //  4   | SUCCESS | SUCCESS (fresh run) | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(t1->ticks, 1);
  EXPECT_EQ(x->runnings, 1);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(t1->ticks, 1);
  t1->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t1->ticks, 2);
  EXPECT_EQ(x->starts, 1);
}

TEST_F(TryCatch, ReturnsFailure_WhenCatchSkipped) {
  auto tree = create(R"(
    <TryCatch name="tc"><SyncAction name="T1"/><SyncAction name="X" _skipIf="true"/>
        </TryCatch>)");
  findNode<SyncAction>(tree, "T1")->result = NodeStatus::FAILURE;
  // tick | tc      | T1      | X
  //  1   | FAILURE | FAILURE | SKIPPED (whatever the catch returns: FAILURE)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(status(tree, "tc"), NodeStatus::IDLE);
}

TEST_F(TryCatch, ResumesRunningTryChild_WhenTryChildRunning) {
  auto tree = create(R"(
    <TryCatch name="tc">
      <SyncAction name="T1"/><AsyncAction name="T2"/><SyncAction name="X"/>
    </TryCatch>)");
  auto* t1 = findNode<SyncAction>(tree, "T1");
  auto* t2 = findNode<AsyncAction>(tree, "T2");
  // tick | tc      | T1      | T2      | X
  //  1   | RUNNING | SUCCESS | RUNNING | -
  //  2   | RUNNING | -       | RUNNING | -
  //  3   | FAILURE | -       | FAILURE | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(t1->ticks, 1);
  t2->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(TryCatch, ReturnsSkipped_WhenAllTryChildrenSkipped) {
  auto tree = create(R"(
    <TryCatch name="tc">
      <SyncAction name="T1" _skipIf="true"/><SyncAction name="T2" _skipIf="true"/>
      <SyncAction name="X"/>
    </TryCatch>)");
  // tick | tc                | T1, T2  | X
  //  1   | SKIPPED (-> IDLE) | SKIPPED | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(status(tree, "tc"), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0);
}

TEST_F(TryCatch, ReturnsSuccess_WhenSomeTryChildrenSkipped) {
  auto tree = create(R"(
    <TryCatch name="tc">
      <SyncAction name="T1" _skipIf="true"/><SyncAction name="T2"/><SyncAction name="X"/>
    </TryCatch>)");
  // tick | tc      | T1      | T2      | X
  //  1   | SUCCESS | SKIPPED | SUCCESS | -
  //  2   | SUCCESS | SKIPPED | SUCCESS | -   (skipped counter reset)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(TryCatch, RejectsTree_WhenFewerThanTwoChildren) {
  // XML verification: "The node 'TryCatch' must have at least 2 children".
  try {
    auto tree = create(R"(<TryCatch name="tc"><SyncAction/></TryCatch>)");
    ADD_FAILURE() << "tree created";
  } catch (const BT::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("must have at least 2 children"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(TryCatch, HaltsTryChildWithoutCatch_WhenHaltedAndCatchOnHaltFalse) {
  auto tree = create(R"(
    <TryCatch name="tc"><AsyncAction name="T1"/><SyncAction name="X"/></TryCatch>)");
  // tick | tc      | T1      | X
  //  1   | RUNNING | RUNNING | -
  // halt | IDLE    | halted  | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(findNode<AsyncAction>(tree, "T1")->halts, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0);
  EXPECT_EQ(status(tree, "tc"), NodeStatus::IDLE);
}

TEST_F(TryCatch, TicksCatchOnce_WhenHaltedWithCatchOnHalt) {
  auto tree = create(R"(
    <TryCatch name="tc" catch_on_halt="true"><AsyncAction name="T1"/>
        <SyncAction name="X"/></TryCatch>)");
  // tick | tc      | T1      | X
  //  1   | RUNNING | RUNNING | -
  // halt | IDLE    | halted  | SUCCESS (ticked once) -> IDLE
  //  2   | RUNNING | RUNNING | -   (fresh start)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(findNode<AsyncAction>(tree, "T1")->halts, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
  for (const char* name : {"tc", "T1", "X"}) {
    EXPECT_EQ(status(tree, name), NodeStatus::IDLE) << name;
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(findNode<AsyncAction>(tree, "T1")->starts, 2);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(TryCatch, ResetsRunningCatch_WhenCatchOnHaltReturnsRunning) {
  auto tree = create(R"(
    <TryCatch name="tc" catch_on_halt="true"><AsyncAction name="T1"/>
        <AsyncAction name="X"/></TryCatch>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | tc      | T1      | X
  //  1   | RUNNING | RUNNING | -
  // halt | IDLE    | halted  | RUNNING (started) then halted -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(x->starts, 1);
  EXPECT_EQ(x->halts, 1);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
}

TEST_F(TryCatch, HaltsCatchWithoutRetick_WhenHaltedInCatchMode) {
  auto tree = create(R"(
    <TryCatch name="tc" catch_on_halt="true"><SyncAction name="T1"/>
        <AsyncAction name="X"/></TryCatch>)");
  auto* t1 = findNode<SyncAction>(tree, "T1");
  auto* x = findNode<AsyncAction>(tree, "X");
  t1->result = NodeStatus::FAILURE;
  // tick | tc      | T1      | X
  //  1   | RUNNING | FAILURE | RUNNING      (catch mode)
  // halt | IDLE    | IDLE    | halted, not re-ticked
  //  2   | RUNNING | FAILURE | RUNNING      (in_catch forgotten: try block first)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(x->starts, 1);
  EXPECT_EQ(x->runnings, 0);
  EXPECT_EQ(x->halts, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(t1->ticks, 2);
}

TEST_F(TryCatch, DoesNotTickCatch_WhenHaltedWhileIdle) {
  auto tree = create(R"(
    <TryCatch name="tc" catch_on_halt="true"><AsyncAction name="T1"/>
        <SyncAction name="X"/></TryCatch>)");
  // halt (never ticked) | tc IDLE | X not ticked
  tree.haltTree();
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0);
}

TEST_F(TryCatch, TicksCatch_WhenReactiveParentHaltsIt) {
  auto tree = create(R"(
    <ReactiveSequence name="rs">
      <TestCondition name="C"/>
      <TryCatch name="tc" catch_on_halt="true"><AsyncAction name="T1"/>
          <SyncAction name="X"/></TryCatch>
    </ReactiveSequence>)");
  auto* c = findNode<TestCondition>(tree, "C");
  // tick | rs      | C       | tc      | T1      | X
  //  1   | RUNNING | SUCCESS | RUNNING | RUNNING | -
  //  2   | FAILURE | FAILURE | halted  | halted  | SUCCESS (catch on halt)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  c->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<AsyncAction>(tree, "T1")->halts, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(TryCatch, ThrowsLogicError_WhenTryChildReturnsIdle) {
  auto tree =
      create(R"(<TryCatch name="tc"><IdleNode/><SyncAction name="X"/></TryCatch>)");
  // tick | tc     | IdleNode | X
  //  1   | throws | IDLE     | -
  expectNodeError([&] { tree.tickExactlyOnce(); }, "tc",
                  "A child should not return IDLE");
}

}  // namespace
