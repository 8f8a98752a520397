// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Statements with a fast form (src/script/fast_lowering.cpp) run on plain
// doubles and hand anything else back to the general code. These tests pin
// the places where the two could differ: the value and type of the result,
// what is written (and how often), and the error texts.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"

namespace {

class FastStatement : public ::testing::Test {
 protected:
  BT::Any run(const std::string& code) {
    auto result = BT::ParseScriptAndExecute(env, code);
    if (!result) {
      throw BT::RuntimeError(result.error());
    }
    return result.value();
  }
  std::string errorOf(const std::string& code) {
    auto result = BT::ParseScriptAndExecute(env, code);
    return result ? std::string("no error") : result.error();
  }

  BT::Blackboard::Ptr bb = BT::Blackboard::create();
  BT::Ast::Environment env{bb, nullptr};
};

TEST_F(FastStatement, IncrementWritesOnceAndKeepsTheEntryType) {
  bb->set("a", 0);
  const uint64_t before = bb->getEntry("a")->sequence_id;
  for (int i = 0; i < 5; i++) {
    run("a := a + 1");
  }
  EXPECT_EQ(bb->get<int>("a"), 5);
  EXPECT_EQ(bb->getEntry("a")->value.type(), typeid(int));
  EXPECT_EQ(bb->getEntry("a")->sequence_id, before + 5);
  // the value of an assignment is the entry's new value, with its type
  const BT::Any value = run("a = a * 2");
  EXPECT_EQ(value.type(), typeid(int));
  EXPECT_EQ(value.cast<int>(), 10);
}

TEST_F(FastStatement, ConstantAssignmentKeepsTheEntryType) {
  bb->set("d", 1.5);
  bb->set("i", 7);
  run("d = 2");
  run("i := 3");
  EXPECT_EQ(bb->getEntry("d")->value.type(), typeid(double));
  EXPECT_DOUBLE_EQ(bb->get<double>("d"), 2.0);
  EXPECT_EQ(bb->get<int>("i"), 3);
  // a constant that does not fit the entry goes to the general code
  EXPECT_NE(errorOf("i = 2.5"), "no error");
  EXPECT_EQ(bb->get<int>("i"), 3);
}

TEST_F(FastStatement, StringComparisonsInBothOrders) {
  bb->set("b", std::string("m"));
  EXPECT_DOUBLE_EQ(run("b != 'x'").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run("b == 'm'").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run("b < 'n'").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run("'n' < b").cast<double>(), 0.0);   // mirrored: b > 'n'
  EXPECT_DOUBLE_EQ(run("'a' <= b").cast<double>(), 1.0);  // mirrored: b >= 'a'
  EXPECT_EQ(run("b == 'm'").type(), typeid(double));
}

TEST_F(FastStatement, StringComparisonWithANumberEntryUsesTheGeneralRules) {
  bb->set("n", 3);
  EXPECT_DOUBLE_EQ(run("n == '3'").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run("'4' > n").cast<double>(), 1.0);
}

TEST_F(FastStatement, LogicOperatorsAcceptOnlyZeroAndOneFromIntegers) {
  bb->set("one", 1);
  bb->set("two", 2);
  bb->set("half", 0.5);
  EXPECT_DOUBLE_EQ(run("one && 1").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run("half || 0").cast<double>(), 1.0);  // a double is "!= 0"
  const std::string error = errorOf("two && 1");
  EXPECT_NE(error.find("Logic operators are not allowed"), std::string::npos) << error;
}

TEST_F(FastStatement, UnsignedAndMissingEntriesTakeTheGeneralPath) {
  bb->set("u", uint32_t(5));
  EXPECT_DOUBLE_EQ(run("u + 1").cast<double>(), 6.0);
  EXPECT_NE(errorOf("missing + 1").find("Variable not found: missing"), std::string::npos);
  EXPECT_NE(errorOf("nothere = 1 + 1").find("doesn't exist"), std::string::npos);
  run("created := 1 + 1");  // := creates the entry (general code)
  EXPECT_DOUBLE_EQ(bb->get<double>("created"), 2.0);
}

TEST_F(FastStatement, AStatementFallingBackDoesNotRepeatTheOnesBefore) {
  bb->set("a", 0);
  bb->set("s", std::string("text"));
  // the second statement is not plain numbers: only it runs on the general path
  EXPECT_EQ(run("a := a + 1; s := s .. 'x'").cast<std::string>(), "textx");
  EXPECT_EQ(bb->get<int>("a"), 1);
  // a failing second statement leaves the first one applied exactly once
  EXPECT_NE(errorOf("a := a + 1; s = s + 1"), "no error");
  EXPECT_EQ(bb->get<int>("a"), 2);
}

TEST_F(FastStatement, EnumNamesAreNumbers) {
  auto enums = std::make_shared<BT::EnumsTable>();
  (*enums)["RED"] = 2;
  env.enums = enums;
  bb->set("color", 2);
  EXPECT_DOUBLE_EQ(run("color == RED").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run("RED + 1").cast<double>(), 3.0);
}

// The truth test of conditions (ScriptCondition, _skipIf, ...): same answers
// and same errors as `script(env).cast<bool>()`.
class FastTruth : public ::testing::Test {
 protected:
  BT::NodeStatus tickCondition(const std::string& code) {
    const std::string xml =
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">"
        "<ScriptCondition code=\"" + code + "\"/>"
        "</BehaviorTree></root>";
    auto tree = factory.createTreeFromText(xml, bb);
    return tree.tickExactlyOnce();
  }

  BT::BehaviorTreeFactory factory;
  BT::Blackboard::Ptr bb = BT::Blackboard::create();
};

TEST_F(FastTruth, ConditionsFollowTheirEntries) {
  bb->set("a", 20);
  bb->set("b", std::string("y"));
  EXPECT_EQ(tickCondition("a &gt; 10 &amp;&amp; b != 'x'"), BT::NodeStatus::SUCCESS);
  bb->set("b", std::string("x"));
  EXPECT_EQ(tickCondition("a &gt; 10 &amp;&amp; b != 'x'"), BT::NodeStatus::FAILURE);
  bb->set("flag", true);
  EXPECT_EQ(tickCondition("flag"), BT::NodeStatus::SUCCESS);
  bb->set("flag", false);
  EXPECT_EQ(tickCondition("flag"), BT::NodeStatus::FAILURE);
  bb->set("x", 0.25);
  EXPECT_EQ(tickCondition("x * 2"), BT::NodeStatus::SUCCESS);  // any non-zero double
}

// 10 §6.4: `<`, `>` and `>=` are exact double comparisons, `<=` is "not
// greater": with a NaN only `<=` holds, on every path (a condition's fused
// test of a name with a number, the general code for the others). `>=` was
// "not less", true as well.
TEST_F(FastTruth, ANaNSatisfiesOnlyLessEqual) {
  bb->set("x", std::numeric_limits<double>::quiet_NaN());
  bb->set("one", 1.0);
  const std::pair<const char*, BT::NodeStatus> cases[] = {
      {"x &lt; 1", BT::NodeStatus::FAILURE},
      {"x &gt; 1", BT::NodeStatus::FAILURE},
      {"x &lt;= 1", BT::NodeStatus::SUCCESS},
      {"x &gt;= 1", BT::NodeStatus::FAILURE},
      {"one &gt;= x", BT::NodeStatus::FAILURE},
      {"one &lt;= x", BT::NodeStatus::SUCCESS},
      {"x &gt;= x", BT::NodeStatus::FAILURE},
      {"x + 0 &gt;= 1", BT::NodeStatus::FAILURE},
      {"1 &lt; 2 &amp;&amp; x &gt;= 1", BT::NodeStatus::FAILURE}};
  for (const auto& [code, expected] : cases) {
    EXPECT_EQ(tickCondition(code), expected) << code;
  }
  BT::Ast::Environment env{bb, nullptr};
  EXPECT_FALSE(BT::ParseScript("x >= 1").value()(env).cast<bool>());
  EXPECT_TRUE(BT::ParseScript("x <= 1").value()(env).cast<bool>());
}

TEST_F(FastTruth, AnIntegerOtherThanZeroOrOneIsTheSameErrorAsTheCast) {
  bb->set("count", 2);
  BT::Ast::Environment env{bb, nullptr};
  std::string expected;
  try {
    BT::ParseScript("count").value()(env).cast<bool>();
  } catch (const std::exception& err) {
    expected = err.what();
  }
  ASSERT_FALSE(expected.empty());
  try {
    tickCondition("count");
    FAIL() << "expected an error";
  } catch (const std::exception& err) {
    EXPECT_NE(std::string(err.what()).find(expected), std::string::npos) << err.what();
  }
}

TEST_F(FastTruth, SkipIfOnAnEntry) {
  factory.registerSimpleAction("Count", [this](BT::TreeNode&) {
    bb->set("ticks", bb->get<int>("ticks") + 1);
    return BT::NodeStatus::SUCCESS;
  });
  bb->set("ticks", 0);
  bb->set("skip", false);
  auto tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Sequence>"
      "<Count _skipIf=\"skip\"/><Count _skipIf=\"ticks &gt;= 3\"/>"
      "</Sequence></BehaviorTree></root>",
      bb);
  EXPECT_EQ(tree.tickExactlyOnce(), BT::NodeStatus::SUCCESS);  // both run
  EXPECT_EQ(bb->get<int>("ticks"), 2);
  EXPECT_EQ(tree.tickExactlyOnce(), BT::NodeStatus::SUCCESS);  // the second is skipped
  EXPECT_EQ(bb->get<int>("ticks"), 3);
  bb->set("skip", true);
  EXPECT_EQ(tree.tickExactlyOnce(), BT::NodeStatus::SKIPPED);
  EXPECT_EQ(bb->get<int>("ticks"), 3);
}

}  // namespace

namespace {

// A script text is parsed once per process while in use (compileScript's
// cache); every node still has its own evaluator, with its own entries.
TEST(ScriptProgramCache, TheSameTextOnTwoBlackboardsKeepsThemApart) {
  BT::BehaviorTreeFactory factory;
  auto bb = BT::Blackboard::create();
  bb->set("n", 10);
  auto tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">"
      "<BehaviorTree ID=\"Main\"><Sequence>"
      "<Script code=\"n := n + 1\"/>"
      "<SubTree ID=\"Inner\"/>"
      "<Script code=\"n := n + 1\"/>"
      "</Sequence></BehaviorTree>"
      "<BehaviorTree ID=\"Inner\"><Sequence>"
      "<Script code=\"n := 100\"/><Script code=\"n := n + 1\"/>"
      "</Sequence></BehaviorTree></root>",
      bb);
  ASSERT_EQ(tree.tickExactlyOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("n"), 12);
  ASSERT_EQ(tree.subtrees.size(), 2u);
  EXPECT_DOUBLE_EQ(tree.subtrees[1]->blackboard->get<double>("n"), 101.0);
  // a second tree from the same texts: new evaluators, same results
  auto bb2 = BT::Blackboard::create();
  bb2->set("n", 0);
  auto tree2 = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Other\">"
      "<Script code=\"n := n + 1\"/></BehaviorTree></root>",
      bb2);
  ASSERT_EQ(tree2.tickExactlyOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(bb2->get<int>("n"), 1);
  EXPECT_EQ(bb->get<int>("n"), 12);
}

}  // namespace

// `..` appends to its left operand's stack slot in place, and the slots keep
// their strings between evaluations: every evaluation must start from the
// operands again, never from the previous result.
TEST(Concatenation, GivesTheSameTextOnEveryEvaluationOfOneScript) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="M">
      <Sequence>
        <Script code="a := 'moving to the charging station ' .. target .. ' (' .. n .. ')'"/>
        <Script code="b := n .. ' obstacles seen around the robot'; c := b .. b"/>
      </Sequence></BehaviorTree></root>)");
  auto bb = tree.rootBlackboard();
  bb->set("target", std::string("number 7"));
  bb->set("n", 3);
  for (int tick = 0; tick < 3; tick++) {
    ASSERT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
    EXPECT_EQ(bb->get<std::string>("a"), "moving to the charging station number 7 (3)");
    EXPECT_EQ(bb->get<std::string>("b"), "3 obstacles seen around the robot");
    EXPECT_EQ(bb->get<std::string>("c"),
              "3 obstacles seen around the robot3 obstacles seen around the robot");
  }
  bb->set("target", std::string("A"));
  ASSERT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<std::string>("a"), "moving to the charging station A (3)");
}
