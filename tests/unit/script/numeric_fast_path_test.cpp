// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The evaluator's inline paths for numbers (src/script/value_ops.h) must give
// exactly what the general operators give: same values, same entry types,
// same errors, and the general path still taken for everything else.
#include <gtest/gtest.h>

#include <cstdint>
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

}  // namespace
