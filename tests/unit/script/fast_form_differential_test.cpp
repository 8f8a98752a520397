// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The fast forms of statements must be invisible: thousands of generated
// scripts, over entries of every kind, run once with fast forms and once
// with the general code only, must give the same result (value and type, or
// error text), the same truth test, and leave the same blackboard.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"
#include "script_internals.h"
#include "script_outcome.h"

namespace {

class ScriptGenerator {
 public:
  explicit ScriptGenerator(uint32_t seed) : rng_(seed) {}

  std::string script() {
    std::string out = statement();
    while (pick(4) == 0) {
      out += "; " + statement();
    }
    return out;
  }

 private:
  size_t pick(size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }
  template <size_t N>
  const char* oneOf(const char* const (&items)[N]) {
    return items[pick(N)];
  }

  std::string statement() {
    static const char* const targets[] = {"i", "d", "s", "b", "u", "one", "fresh", "big"};
    static const char* const assigns[] = {" := ", " = ", " += ", " -= ", " *= "};
    if (pick(3) == 0) {
      return std::string(oneOf(targets)) + oneOf(assigns) + expression(2);
    }
    return expression(3);
  }

  std::string atom() {
    static const char* const atoms[] = {
        "i", "d", "s", "b", "u", "one", "zero", "neg", "big", "missing", "RED", "empty",
        "0", "1", "2", "2.5", "1e300", "'abc'", "'x'", "'3'", "''", "true", "false", "0x10"};
    return oneOf(atoms);
  }

  std::string expression(int depth) {
    if (depth == 0 || pick(3) == 0) {
      return atom();
    }
    static const char* const binary[] = {" + ", " - ", " * ", " / ", " && ", " || ", " == ",
                                         " != ", " < ", " > ", " <= ", " >= ", " & ", " | ",
                                         " ^ ", " .. "};
    switch (pick(5)) {
      case 0:
        return std::string(pick(2) == 0 ? "!" : "-") + expression(depth - 1);
      case 1:
        return "(" + expression(depth - 1) + ")";
      case 2:
        return expression(depth - 1) + " < " + expression(depth - 1) + " < " +
               expression(depth - 1);
      default:
        return expression(depth - 1) + oneOf(binary) + expression(depth - 1);
    }
  }

  std::mt19937 rng_;
};

BT::Blackboard::Ptr freshBlackboard() {
  auto bb = BT::Blackboard::create();
  bb->set("i", 3);
  bb->set("d", 0.5);
  bb->set("s", std::string("abc"));
  bb->set("b", true);
  bb->set("u", uint32_t(5));
  bb->set("one", 1);
  bb->set("zero", 0);
  bb->set("neg", -2.0);
  bb->set("big", int64_t(1) << 60);
  bb->set("empty", std::string());
  bb->set("edge", (int64_t(1) << 53) - 1);  // the last integer every double step holds
  bb->set("imax", std::numeric_limits<int>::max());
  bb->set("u64", uint64_t(5));
  bb->set("huge64", (uint64_t(1) << 63) + 1);
  bb->set("nan", std::numeric_limits<double>::quiet_NaN());
  bb->set("nzero", -0.0);
  return bb;
}

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// One factory for the trees of these tests (it knows the enum RED = 2); the
// fast-form switch acts when a tree compiles its scripts, not on the factory.
BT::BehaviorTreeFactory& scriptFactory() {
  static BT::BehaviorTreeFactory factory = [] {
    BT::BehaviorTreeFactory made;
    made.registerScriptingEnum("RED", 2);
    return made;
  }();
  return factory;
}

struct Outcome {
  std::string result;
  std::string truth;
  std::string blackboard;
};

Outcome runOnce(const std::string& code, bool fast_forms) {
  BT::detail::setScriptFastFormsEnabled(fast_forms);
  auto compiled = BT::ParseScript(code);
  BT::detail::setScriptFastFormsEnabled(true);
  Outcome outcome;
  if (!compiled) {
    outcome.result = "parse error: " + compiled.error();
    return outcome;
  }
  auto enums = std::make_shared<BT::EnumsTable>();
  (*enums)["RED"] = 2;
  // run(): the value
  {
    auto bb = freshBlackboard();
    BT::Ast::Environment env{bb, enums};
    try {
      outcome.result = canopy_test::describeValue(compiled.value()(env));
    } catch (const std::exception& err) {
      outcome.result = std::string("error: ") + err.what();
    }
    outcome.blackboard = canopy_test::describeBlackboard(*bb);
  }
  // the truth test of conditions (ScriptCondition, like the pre-conditions,
  // calls the evaluator's own truth test), on a fresh blackboard
  {
    BT::detail::setScriptFastFormsEnabled(fast_forms);
    try {
      auto tree = scriptFactory().createTreeFromText(
          "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><ScriptCondition code=\"" +
              xmlEscaped(code) + "\"/></BehaviorTree></root>",
          freshBlackboard());
      BT::detail::setScriptFastFormsEnabled(true);
      outcome.truth = BT::toStr(tree.tickExactlyOnce());
      outcome.truth += " then " + BT::toStr(tree.tickExactlyOnce());  // names resolved
    } catch (const std::exception& err) {
      BT::detail::setScriptFastFormsEnabled(true);
      outcome.truth = std::string("error: ") + err.what();
    }
  }
  return outcome;
}

TEST(FastFormDifferential, GeneratedScriptsGiveTheSameOutcomeOnBothPaths) {
  ScriptGenerator generator(20261214);
  int compared = 0;
  for (int n = 0; n < 1500; n++) {
    const std::string code = generator.script();
    const Outcome fast = runOnce(code, true);
    const Outcome general = runOnce(code, false);
    ASSERT_EQ(fast.result, general.result) << "script: " << code;
    ASSERT_EQ(fast.truth, general.truth) << "script: " << code;
    ASSERT_EQ(fast.blackboard, general.blackboard) << "script: " << code;
    compared++;
  }
  EXPECT_EQ(compared, 1500);
}

// A lone name has its own truth test (one entry read, no interpreter loop):
// every kind of entry, an enum and a missing name, also as _skipIf.
TEST(FastFormDifferential, EveryBareNameGivesTheSameTruthOnBothPaths) {
  const char* const names[] = {"i", "d", "s", "b", "u", "one", "zero", "neg",
                               "big", "missing", "RED", "empty"};
  for (const char* name : names) {
    const Outcome fast = runOnce(name, true);
    const Outcome general = runOnce(name, false);
    EXPECT_EQ(fast.truth, general.truth) << "name: " << name;
    EXPECT_EQ(fast.result, general.result) << "name: " << name;
  }
  // the values the shortcut answers itself
  EXPECT_EQ(runOnce("b", true).truth, "SUCCESS then SUCCESS");
  EXPECT_EQ(runOnce("zero", true).truth, "FAILURE then FAILURE");
  EXPECT_EQ(runOnce("d", true).truth, "SUCCESS then SUCCESS");
  EXPECT_NE(runOnce("i", true).truth.find("error"), std::string::npos);  // 3 is no bool
}

}  // namespace

// A Script node runs its code for effects (Evaluator::runForEffects), which
// has shortcuts of its own for `x := x <op> n` and `y := x <op> n`; the
// outcome is the tick's result (or error) and the blackboard left.
std::string runAsScriptNode(const std::string& code, bool fast_forms) {
  BT::detail::setScriptFastFormsEnabled(fast_forms);
  auto bb = freshBlackboard();
  std::string outcome;
  try {
    auto tree = scriptFactory().createTreeFromText(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Script code=\"" +
            xmlEscaped(code) + "\"/></BehaviorTree></root>",
        bb);
    BT::detail::setScriptFastFormsEnabled(true);
    outcome = BT::toStr(tree.tickExactlyOnce());
    outcome += " then " + BT::toStr(tree.tickExactlyOnce());  // the cached entries again
  } catch (const std::exception& err) {
    outcome = std::string("error: ") + err.what();
  }
  BT::detail::setScriptFastFormsEnabled(true);
  return outcome + " | " + canopy_test::describeBlackboard(*bb);
}

// The shapes with a shortcut (one comparison of a name with a number; an
// assignment of a name <op> a number, to itself or to another name), over
// every kind of entry, an enum, a missing name and every operator.
TEST(FastFormDifferential, ShortcutShapesGiveTheSameOutcomeOnBothPaths) {
  const char* const names[] = {"i", "d", "s", "b", "u", "one", "zero", "neg",
                               "big", "missing", "RED", "empty"};
  const char* const compares[] = {" == ", " != ", " < ", " > ", " <= ", " >= "};
  const char* const arithmetic[] = {" + ", " - ", " * ", " / "};
  const char* const numbers[] = {"0", "1", "2.5", "1e300"};
  int compared = 0;
  for (const char* name : names) {
    for (const char* number : numbers) {
      for (const char* op : compares) {
        const std::string code = std::string(name) + op + number;
        const Outcome fast = runOnce(code, true);
        const Outcome general = runOnce(code, false);
        EXPECT_EQ(fast.truth, general.truth) << "script: " << code;
        EXPECT_EQ(fast.result, general.result) << "script: " << code;
        compared++;
      }
      for (const char* op : arithmetic) {
        for (const char* target : {name, "i", "d", "s", "fresh"}) {
          for (const char* assign : {" := ", " = "}) {
            const std::string code = std::string(target) + assign + name + op + number;
            EXPECT_EQ(runAsScriptNode(code, true), runAsScriptNode(code, false))
                << "script: " << code;
            compared++;
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 12 * 4 * (6 + 4 * 5 * 2));
  // the values the shortcuts compute themselves
  EXPECT_EQ(runOnce("i > 2", true).truth, "SUCCESS then SUCCESS");
  EXPECT_EQ(runOnce("d >= 1", true).truth, "FAILURE then FAILURE");
  EXPECT_NE(runAsScriptNode("i := i * 2", true).find("i=i:12 seq 3"), std::string::npos)
      << runAsScriptNode("i := i * 2", true);
  EXPECT_NE(runAsScriptNode("d := i + 1", true).find("d=d:4 seq 3"), std::string::npos)
      << runAsScriptNode("d := i + 1", true);
}

// Fused tests joined by && and || (a name against a number or a string) have
// their own truth test: chains of two and three such tests, over every kind
// of entry, an enum and a missing name, both operators and both orders.
TEST(FastFormDifferential, ChainsOfTestsGiveTheSameOutcomeOnBothPaths) {
  const char* const tests[] = {"i > 2",      "d >= 1",      "s == 'abc'", "'x' != s",
                               "b == 1",     "missing < 3", "RED == 2",   "empty != ''",
                               "s < 'abd'",  "i == 'abc'",  "zero <= neg", "u > 4",
                               "RED == 'x'", "nan < 1",     "nzero == 0", "u64 > 4",
                               "huge64 > 1", "nan != nan"};
  int compared = 0;
  for (const char* first : tests) {
    for (const char* second : tests) {
      for (const char* join : {" && ", " || "}) {
        const std::string pair = std::string(first) + join + second;
        for (const std::string& code : {pair, pair + " && i != 0", pair + " || s == 'q'"}) {
          const Outcome fast = runOnce(code, true);
          const Outcome general = runOnce(code, false);
          EXPECT_EQ(fast.truth, general.truth) << "script: " << code;
          EXPECT_EQ(fast.result, general.result) << "script: " << code;
          compared++;
        }
      }
    }
  }
  EXPECT_EQ(compared, 18 * 18 * 2 * 3);
  // the answers the chain computes itself
  EXPECT_EQ(runOnce("i > 2 && s != 'x'", true).truth, "SUCCESS then SUCCESS");
  EXPECT_EQ(runOnce("i > 5 && s != 'x'", true).truth, "FAILURE then FAILURE");
  EXPECT_EQ(runOnce("i > 5 || s == 'abc'", true).truth, "SUCCESS then SUCCESS");
  EXPECT_EQ(runOnce("i > 2 && s == 'x' || d < 1", true).truth, "SUCCESS then SUCCESS");
  // both sides run, as in the general code: a missing name on the right is an error
  EXPECT_NE(runOnce("i > 5 && missing == 'x'", true).truth.find("error"), std::string::npos);
}

// `x := x <op> whole number` steps an integer entry on integers up to 2^53-1
// and leaves the rest to the double code: the same values and errors there.
TEST(FastFormDifferential, IntegerStepsAtTheExactBoundGiveTheSameOutcomeOnBothPaths) {
  int compared = 0;
  for (const char* name : {"edge", "i", "big", "neg", "u", "imax", "u64", "huge64", "nzero", "nan"}) {
    for (const char* op : {" + ", " - ", " * "}) {
      for (const char* number : {"1", "-1", "2", "0", "3.0", "9007199254740991"}) {
        const std::string code = std::string(name) + " := " + name + op + number;
        EXPECT_EQ(runAsScriptNode(code, true), runAsScriptNode(code, false)) << "script: " << code;
        compared++;
      }
    }
  }
  EXPECT_EQ(compared, 10 * 3 * 6);
}

// String equality in the fast form is decided by the sizes, then the first
// byte, then the rest: each of those steps on both paths, and its answer.
TEST(FastFormDifferential, StringEqualityGivesTheSameOutcomeOnBothPaths) {
  const struct {
    const char* code;
    const char* truth;
  } cases[] = {{"s == 'abc'", "SUCCESS"},  {"s == 'xbc'", "FAILURE"}, {"s == 'abd'", "FAILURE"},
               {"s == 'ab'", "FAILURE"},   {"s == 'abcd'", "FAILURE"}, {"empty == ''", "SUCCESS"},
               {"s != 'abc'", "FAILURE"},  {"s != 'abd'", "SUCCESS"}, {"'' != empty", "FAILURE"},
               {"s == 'abc' && empty == ''", "SUCCESS"}};
  for (const auto& c : cases) {
    const Outcome fast = runOnce(c.code, true);
    EXPECT_EQ(fast.truth, std::string(c.truth) + " then " + c.truth) << "script: " << c.code;
    EXPECT_EQ(fast.truth, runOnce(c.code, false).truth) << "script: " << c.code;
    EXPECT_EQ(fast.result, runOnce(c.code, false).result) << "script: " << c.code;
  }
}
