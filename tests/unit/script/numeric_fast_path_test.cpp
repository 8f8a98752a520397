// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The evaluator's inline paths for numbers (src/script/value_ops.h) must give
// exactly what the general operators give: same values, same entry types,
// same errors, and the general path still taken for everything else.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"

namespace {

BT::Any run(BT::Ast::Environment& env, const std::string& code) {
  auto result = BT::ParseScriptAndExecute(env, code);
  if (!result) {
    throw BT::RuntimeError(result.error());
  }
  return result.value();
}

class NumericFastPath : public ::testing::Test {
 protected:
  BT::Blackboard::Ptr bb = BT::Blackboard::create();
  BT::Ast::Environment env{bb, nullptr};
};

TEST_F(NumericFastPath, IntegerEntryStaysIntegerWhenIncremented) {
  bb->set("a", 41);
  for (int i = 0; i < 3; i++) {
    run(env, "a := a + 1");
  }
  EXPECT_EQ(bb->get<int>("a"), 44);
  EXPECT_EQ(bb->getEntry("a")->value.type(), typeid(int));
}

// `x := x <op> whole number` on an int64 entry is computed on integers
// within +-(2^53-1), where doubles give the same; at and past that bound the
// double code decides, as it did before.
TEST_F(NumericFastPath, IntegerStepsMatchTheDoubleCodeAtTheExactBound) {
  constexpr int64_t kMaxExact = (int64_t(1) << 53) - 1;
  bb->set("a", kMaxExact - 1);
  run(env, "a := a + 1");
  EXPECT_EQ(bb->get<int64_t>("a"), kMaxExact);
  run(env, "a := a + 1");  // 2^53: exact as a double, stored
  EXPECT_EQ(bb->get<int64_t>("a"), kMaxExact + 1);
  bb->set("m", int64_t(1) << 52);
  run(env, "m := m * 4");  // past the bound: the double code, still exact
  EXPECT_EQ(bb->get<int64_t>("m"), int64_t(1) << 54);
  bb->set("n", -5);
  run(env, "n := n - 7");
  EXPECT_EQ(bb->get<int>("n"), -12);
  run(env, "n = n * -3");
  EXPECT_EQ(bb->get<int>("n"), 36);
  EXPECT_EQ(bb->getEntry("n")->value.type(), typeid(int));
  EXPECT_EQ(bb->getEntry("n")->sequence_id, 3u);
  // a whole double step keeps an integer entry an integer, a fraction does not fit
  run(env, "n := n + 2.0");
  EXPECT_EQ(bb->get<int>("n"), 38);
  EXPECT_FALSE(BT::ParseScriptAndExecute(env, "n := n + 2.5"));
  EXPECT_EQ(bb->get<int>("n"), 38);
  // the value of the assignment is the stored value
  EXPECT_EQ(run(env, "n := n - 40").cast<int>(), -2);
}

TEST_F(NumericFastPath, FloatEntryKeepsItsType) {
  bb->set("f", 1.5f);
  run(env, "f = f * 2");
  EXPECT_FLOAT_EQ(bb->get<float>("f"), 3.0f);
  EXPECT_EQ(bb->getEntry("f")->value.type(), typeid(float));
  // the value of the expression is a double, as with the general operator
  const BT::Any product = run(env, "f * 2");
  EXPECT_EQ(product.type(), typeid(double));
  EXPECT_DOUBLE_EQ(product.cast<double>(), 6.0);
}

TEST_F(NumericFastPath, NonIntegralIntoIntegerEntryFailsAndWritesNothing) {
  bb->set("i", 2);
  EXPECT_FALSE(BT::ParseScriptAndExecute(env, "i = i + 0.5"));
  EXPECT_EQ(bb->get<int>("i"), 2);
  EXPECT_EQ(bb->getEntry("i")->sequence_id, 1u);
}

TEST_F(NumericFastPath, ComparisonsUseTheEpsilonOfTheGeneralPath) {
  bb->set("x", 0.1);
  EXPECT_DOUBLE_EQ(run(env, "x + 0.2 == 0.3").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run(env, "1 < x * 20 < 3").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(run(env, "1 < x * 40 < 3").cast<double>(), 0.0);
  EXPECT_DOUBLE_EQ(run(env, "x != 0.1000001").cast<double>(), 0.0);  // within epsilon
}

TEST_F(NumericFastPath, MixedKindsStillTakeTheGeneralPath) {
  bb->set("s", std::string("abc"));
  bb->set("n", 3);
  EXPECT_EQ(run(env, "s .. n").cast<std::string>(), "abc3");
  EXPECT_FALSE(BT::ParseScriptAndExecute(env, "s + 1"));  // 'abc' + 1 is an error
  EXPECT_DOUBLE_EQ(run(env, "n == '3'").cast<double>(), 1.0);
  // 2^60 does not convert to double exactly: the general path decides
  bb->set("big", int64_t(1) << 60);
  const auto big = BT::ParseScriptAndExecute(env, "big + 1");
  const auto general = BT::ParseScriptAndExecute(env, "big .. ''");
  EXPECT_TRUE(general);
  if (big) {
    EXPECT_EQ(big.value().type(), typeid(double));
  }
}

TEST_F(NumericFastPath, DivisionAndNegativeNumbers) {
  bb->set("d", -7.0);
  EXPECT_DOUBLE_EQ(run(env, "d / 2").cast<double>(), -3.5);
  run(env, "d := d - 0.5");
  EXPECT_DOUBLE_EQ(bb->get<double>("d"), -7.5);
  EXPECT_EQ(bb->getEntry("d")->value.type(), typeid(double));
}

// One compiled script run against a blackboard, then none, then the
// blackboard again: the evaluator's cached entries must not outlive the
// blackboard they came from (the fast paths no longer test for a missing
// blackboard themselves), and an enum needs no blackboard at all.
TEST(EvaluatorEnvironment, ANullBlackboardFindsNoEntryAfterARealOne) {
  auto enums = std::make_shared<BT::EnumsTable>(BT::EnumsTable{{"A", 3}});
  auto bb = BT::Blackboard::create();
  for (const std::string code : {"x == 1", "y := A * 2", "x := 1", "x", "x := x + 1"}) {
    bb->set("x", 1);
    bb->set("y", 0);
    auto script = BT::ParseScript(code);
    ASSERT_TRUE(script) << code;
    BT::Ast::Environment with{bb, enums};
    BT::Ast::Environment without{nullptr, enums};
    EXPECT_NO_THROW((*script)(with)) << code;
    try {
      (*script)(without);
      ADD_FAILURE() << code << ": ran without a blackboard";
    } catch (const BT::RuntimeError& error) {
      EXPECT_NE(std::string(error.what()).find("Variable not found"), std::string::npos)
          << code << ": " << error.what();
    }
    EXPECT_NO_THROW((*script)(with)) << code;  // bound to the blackboard again
  }
  EXPECT_EQ(bb->get<int>("x"), 3);  // the last script, run twice with the blackboard
  auto enum_only = BT::ParseScript("A + 1");
  ASSERT_TRUE(enum_only);
  BT::Ast::Environment with{bb, enums};
  BT::Ast::Environment without{nullptr, enums};
  EXPECT_DOUBLE_EQ((*enum_only)(with).cast<double>(), 4.0);
  EXPECT_DOUBLE_EQ((*enum_only)(without).cast<double>(), 4.0);
}

// The enum answers are checked once per run, against the table of that run:
// one evaluator alternating between two tables, on the general path (a
// ternary has no fast form) and on a fast one.
TEST(EvaluatorEnvironment, AlternatingEnumTablesGiveEachTablesAnswer) {
  auto first = std::make_shared<BT::EnumsTable>(BT::EnumsTable{{"C", 2}});
  auto second = std::make_shared<BT::EnumsTable>(BT::EnumsTable{{"C", 5}});
  auto bb = BT::Blackboard::create();
  auto general = BT::ParseScript("C == 2 ? 'two' : 'other'");
  auto fast = BT::ParseScript("C * 10");
  ASSERT_TRUE(general);
  ASSERT_TRUE(fast);
  BT::Ast::Environment in_first{bb, first};
  BT::Ast::Environment in_second{bb, second};
  BT::Ast::Environment in_none{bb, nullptr};
  bb->set("C", 7);  // the entry of the same name, when no table has C
  for (int round = 0; round < 2; round++) {
    EXPECT_EQ((*general)(in_first).cast<std::string>(), "two");
    EXPECT_EQ((*general)(in_second).cast<std::string>(), "other");
    EXPECT_DOUBLE_EQ((*fast)(in_first).cast<double>(), 20.0);
    EXPECT_DOUBLE_EQ((*fast)(in_second).cast<double>(), 50.0);
    EXPECT_DOUBLE_EQ((*fast)(in_none).cast<double>(), 70.0);
  }
}

}  // namespace
