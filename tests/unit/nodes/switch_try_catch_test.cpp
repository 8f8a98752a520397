// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick tables of Switch2..Switch6 and TryCatch (spec 03 §3.3, §3.4).
// IfThenElse and WhileDoElse: if_then_else_while_test.cpp.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "node_test_helpers.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::CondFixture;
using canopy_test::expectNodeError;
using canopy_test::findNode;
using canopy_test::mainTree;
using canopy_test::SyncAction;
using canopy_test::TestCondition;

using Switch = CondFixture;
using TryCatch = CondFixture;

// ------------------------------------------------------------------ Switch

enum class SwitchColor { Red = 0, Blue = 1, Green = 2, Undefined };

// The 4.x pattern: a script assigns a registered enum to the entry that the
// Switch's `variable` port (a std::string port) declared; the number is read
// as text ("1.000000") and matches the case "Blue" through its enum value.
TEST(SwitchEnum, ScriptAssignedEnumSelectsItsCase) {
  BT::BehaviorTreeFactory factory;
  factory.registerScriptingEnums<SwitchColor>();
  auto tree = factory.createTreeFromText(mainTree(
      "<Sequence>\n  <Script code=\" my_color := Blue \"/>\n"
      "  <Switch4 variable=\"{my_color}\" case_1=\"Red\" case_2=\"Blue\""
      " case_3=\"Green\" case_4=\"Undefined\">\n"
      "    <AlwaysFailure/><AlwaysSuccess/><AlwaysFailure/><AlwaysFailure/><AlwaysFailure/>\n"
      "  </Switch4>\n</Sequence>"));
  // tick 1: Sequence -> SUCCESS; Script -> SUCCESS; Switch4 -> case_2 (AlwaysSuccess)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("my_color"), 1);
}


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
