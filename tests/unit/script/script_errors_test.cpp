// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Script errors (spec 10 §5, §6, §8; spec 11 §1.1, §6-§8): exact messages and
// positions, syntax errors in scripts attached to XML nodes (node, file/line,
// script text and a caret under the offending byte), run-time errors inside
// Script nodes, re-use and copies of compiled scripts, and scripting enums.
#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"
#include "test_nodes.h"

namespace script_errors_test {

/// A custom type without any scripting support.
struct Point {
  int x = 0;
  int y = 0;
};

enum class Gear { NEUTRAL = 0, FIRST = 1, SECOND = 2, REVERSE = 7 };
enum class Color { Red, Green = 5, Blue };

/// Reads a Gear and an int port on every tick.
class GearReader : public BT::SyncActionNode {
 public:
  GearReader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<Gear>("gear"), BT::InputPort<int>("limit")};
  }
  BT::NodeStatus tick() override {
    auto g = getInput<Gear>("gear");
    auto l = getInput<int>("limit");
    gear_error = g ? "" : g.error();
    limit_error = l ? "" : l.error();
    if (g) gear = g.value();
    if (l) limit = l.value();
    return BT::NodeStatus::SUCCESS;
  }
  Gear gear = Gear::NEUTRAL;
  int limit = -1;
  std::string gear_error;
  std::string limit_error;
};

BT::EnumsTablePtr noEnums() { return nullptr; }

/// Runs `script` on `bb`; the error text, or "" when it succeeded.
std::string runError(const BT::Blackboard::Ptr& bb, const std::string& script) {
  BT::Ast::Environment env{bb, noEnums()};
  auto result = BT::ParseScriptAndExecute(env, script);
  return result ? std::string() : result.error();
}

std::string prefixed(const std::string& script, const std::string& reason) {
  return "Error in script [" + script + "]\n" + reason;
}

// ---------------------------------------------------------------------------
// Parse errors: exact messages and byte positions (spec 10 §3, §5).

struct ParseCase {
  const char* name;
  std::string script;
  std::string message;
};

void PrintTo(const ParseCase& c, std::ostream* os) { *os << c.name; }

class ScriptParseErrors : public ::testing::TestWithParam<ParseCase> {};

TEST_P(ScriptParseErrors, ReportsExactMessage_WhenScriptIsInvalid) {
  const ParseCase& c = GetParam();
  const auto valid = BT::ValidateScript(c.script);
  ASSERT_FALSE(valid);
  EXPECT_EQ(valid.error(), c.message);
  const auto parsed = BT::ParseScript(c.script);
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error(), c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Spec10, ScriptParseErrors,
    ::testing::Values(
        // Positions are byte offsets that count newlines and tabs.
        ParseCase{"InvalidTokenOnSecondLine", "a := 1;\nb := %",
                  "Invalid token '%' at position 13"},
        ParseCase{"MissingOperandAtEndOfSecondLine", "a := 1\nb := 2 +\n",
                  "Expected operand at position 16 (got '')"},
        ParseCase{"TabCountsAsOneByte", "\tx := #", "Invalid token '#' at position 6"},
        ParseCase{"ClosingParenWhereOperandExpected", "x := )",
                  "Expected operand at position 5 (got ')')"},
        ParseCase{"MissingParenGotSemicolon", "x := (1 + 2; y",
                  "Parse error at position 11: expected ')' (got ';')"},
        ParseCase{"TernaryMissingColonGotName", "a ? b c",
                  "Parse error at position 6: expected ':' in ternary expression (got 'c')"},
        ParseCase{"BracketIsInvalid", "x := [1]", "Invalid token '[' at position 5"},
        ParseCase{"DollarIsInvalid", "$x", "Invalid token '$' at position 0"},
        ParseCase{"NonAsciiIsInvalid", "x := \xC3\xA9", "Invalid token '\xC3' at position 5"},
        ParseCase{"HexFollowedByLetter", "0X100g", "Invalid token '0X100g' at position 0"},
        ParseCase{"HexFollowedByNonHexLetter", "0xG", "Invalid token '0xG' at position 0"},
        ParseCase{"RealFollowedByLetters", "65.43foo", "Invalid token '65.43foo' at position 0"},
        ParseCase{"ExponentWithoutDigit", "x := 3e", "Invalid token '3e' at position 5"},
        ParseCase{"TrailingDotBeforeName", "65.x", "Invalid token '65.x' at position 0"},
        ParseCase{"OperatorAfterSemicolon", "a := 1; * 2",
                  "Expected operand at position 8 (got '*')"},
        ParseCase{"AssignAfterTernaryElse", "c ? 1 : y = 5",
                  "Expected operand at position 10 (got '=')"},
        ParseCase{"DoubleOperator", "1 + * 2", "Expected operand at position 4 (got '*')"},
        ParseCase{"OnlySemicolons", ";;", "Expected operand at position 0 (got ';')"},
        ParseCase{"OnlyNewlinesAndTabs", "\n\t\r\n ", "Empty Script"},
        ParseCase{"OverflowLiteralInsideExpression", "x := 1 + 18446744073709551616",
                  "Invalid token '18446744073709551616' at position 9 (integer literal out of "
                  "range)"},
        // It silently became 0.
        ParseCase{"OverflowRealLiteral", "x := 1e400 > 1",
                  "Invalid token '1e400' at position 5 (real literal out of range)"}),
    [](const ::testing::TestParamInfo<ParseCase>& info) { return std::string(info.param.name); });

TEST(ScriptParse, AcceptsUnknownNames_WhenOnlyParsing) {
  EXPECT_TRUE(BT::ValidateScript("foo"));
  EXPECT_TRUE(BT::ValidateScript("foo := bar + UNKNOWN_ENUM"));
  EXPECT_TRUE(BT::ParseScript("a:=1 b:=2"));
}

TEST(ScriptParse, AcceptsLargestInt64_WhenLiteralIsAtLimit) {
  auto bb = BT::Blackboard::create();
  BT::Ast::Environment env{bb, nullptr};
  auto result = BT::ParseScriptAndExecute(env, "9223372036854775807");
  ASSERT_TRUE(result) << result.error();
  EXPECT_EQ(result.value().cast<int64_t>(), INT64_MAX);
  EXPECT_FALSE(BT::ValidateScript("9223372036854775808"));
}

// ---------------------------------------------------------------------------
// Run-time errors not covered by the conformance table (spec 10 §6).

TEST(ScriptRuntimeErrors, ReportsMixedComparison_WhenComparingCustomType) {
  auto bb = BT::Blackboard::create();
  bb->set("p", Point{1, 2});
  EXPECT_EQ(runError(bb, "p == 1"),
            prefixed("p == 1", "Can't mix different types in Comparison. Left operand [" +
                                   BT::demangle(typeid(Point)) + "] right operand [long]"));
}

TEST(ScriptRuntimeErrors, ReportsOperationNotPermitted_WhenAddingToCustomType) {
  auto bb = BT::Blackboard::create();
  bb->set("p", Point{1, 2});
  EXPECT_EQ(runError(bb, "p + 1"), prefixed("p + 1", "Operation not permitted"));
}

TEST(ScriptRuntimeErrors, ReportsUnaryUndefined_WhenNegatingCustomOrEmptyValue) {
  auto bb = BT::Blackboard::create();
  bb->set("p", Point{1, 2});
  bb->createEntry("e", BT::TypeInfo::Create<int>());
  EXPECT_EQ(runError(bb, "-p"), prefixed("-p", "ExprUnaryArithmetic: undefined"));
  EXPECT_EQ(runError(bb, "!e"), prefixed("!e", "ExprUnaryArithmetic: undefined"));
}

TEST(ScriptRuntimeErrors, NamesTheOperator_WhenAnOperandIsNotInitialized) {
  auto bb = BT::Blackboard::create();
  bb->createEntry("e", BT::TypeInfo::Create<int>());
  EXPECT_EQ(runError(bb, "e + 1"),
            prefixed("e + 1", "The left operand of the operator [+] is not initialized"));
  EXPECT_EQ(runError(bb, "1 + e"),
            prefixed("1 + e", "The right operand of the operator [+] is not initialized"));
  EXPECT_EQ(runError(bb, "'a' .. e"),
            prefixed("'a' .. e", "The right operand of the operator [..] is not initialized"));
  EXPECT_EQ(runError(bb, "e && true"),
            prefixed("e && true", "The left operand of the operator [&&] is not initialized"));
  EXPECT_EQ(runError(bb, "1 >= e"),
            prefixed("1 >= e", "The right operand of the operator [>=] is not initialized"));
}

TEST(ScriptRuntimeErrors, ReportsEmptyCast_WhenTernaryConditionIsEmpty) {
  auto bb = BT::Blackboard::create();
  bb->createEntry("e", BT::TypeInfo::Create<int>());
  EXPECT_EQ(runError(bb, "e ? 1 : 2"),
            prefixed("e ? 1 : 2", "Any::cast failed because it is empty"));
}

TEST(ScriptRuntimeErrors, ReportsStringToNumber_WhenTernaryConditionIsEmptyString) {
  auto bb = BT::Blackboard::create();
  EXPECT_EQ(runError(bb, "'' ? 1 : 2"),
            prefixed("'' ? 1 : 2", "Any failed string to number conversion"));
}

TEST(ScriptRuntimeErrors, CompoundAssignmentMentionsEqualsOperator_WhenEntryIsMissing) {
  auto bb = BT::Blackboard::create();
  EXPECT_EQ(runError(bb, "y += 1"),
            prefixed("y += 1",
                     "The blackboard entry [y] doesn't exist, yet.\n"
                     "If you want to create a new one, use the operator [:=] instead of [=]"));
  EXPECT_EQ(bb->getEntry("y"), nullptr);
}

// A double too large for the entry is quoted in its shortest exact text:
// std::to_string's "%f" wrote 1e300 with about 300 digits.
TEST(ScriptRuntimeErrors, QuotesAnOutOfRangeResultShortly_WhenItCannotBeWrittenBack) {
  auto bb = BT::Blackboard::create();
  bb->set<int64_t>("x", 5);
  const std::string what = runError(bb, "x *= 1e300");
  EXPECT_NE(
      what.find("Value outside the max numerical limit: 5e+300 does not fit in [long]"),
      std::string::npos)
      << what;
  EXPECT_LT(what.size(), 120u) << what;
  EXPECT_EQ(bb->get<int64_t>("x"), 5);
}

TEST(ScriptRuntimeErrors, NamesCompoundOperator_WhenRightSideIsEmpty) {
  auto bb = BT::Blackboard::create();
  bb->set<int>("x", 1);
  bb->createEntry("e", BT::TypeInfo::Create<int>());
  EXPECT_EQ(runError(bb, "x -= e"),
            prefixed("x -= e", "The right operand of the operator [-=] is not initialized"));
  EXPECT_EQ(bb->get<int>("x"), 1);
}

TEST(ScriptRuntimeErrors, RejectsNonNameLeftSide_WhenAssigningToString) {
  auto bb = BT::Blackboard::create();
  EXPECT_EQ(runError(bb, "'a' = 'b'"),
            prefixed("'a' = 'b'", "Assignment left operand not a blackboard entry"));
  EXPECT_EQ(runError(bb, "(1 + 2) := 3"),
            prefixed("(1 + 2) := 3", "Assignment left operand not a blackboard entry"));
  EXPECT_EQ(runError(bb, "1 += 1"),
            prefixed("1 += 1", "Assignment left operand not a blackboard entry"));
}

TEST(ScriptRuntimeErrors, KeepsEarlierSideEffects_WhenALaterStatementFails) {
  auto bb = BT::Blackboard::create();
  const std::string script = "a := 1; b = 2; c := 3";
  EXPECT_EQ(runError(bb, script),
            prefixed(script,
                     "The blackboard entry [b] doesn't exist, yet.\n"
                     "If you want to create a new one, use the operator [:=] instead of [=]"));
  ASSERT_NE(bb->getEntry("a"), nullptr);
  EXPECT_EQ(bb->get<int64_t>("a"), 1);
  EXPECT_EQ(bb->getEntry("c"), nullptr) << "statements after the failing one ran";
}

TEST(ScriptRuntimeErrors, ReportsNonNumericType_WhenMultiplyAssigningString) {
  auto bb = BT::Blackboard::create();
  EXPECT_EQ(runError(bb, "x := 'a'; x *= 2"),
            prefixed("x := 'a'; x *= 2",
                     "This Assignment operator can't be used with a non-numeric type"));
  EXPECT_EQ(bb->get<std::string>("x"), "a");
}

TEST(ScriptRuntimeErrors, ReportsStringsNotSupported_WhenSubtractingStringFromNumber) {
  auto bb = BT::Blackboard::create();
  EXPECT_EQ(runError(bb, "x := 1; x -= 'a'"),
            prefixed("x := 1; x -= 'a'", "Operator not supported for strings"));
  EXPECT_EQ(bb->get<int64_t>("x"), 1);
}

TEST(ScriptRuntimeErrors, ReportsUnsignedConversion_WhenNegativeIntoUint64Entry) {
  auto bb = BT::Blackboard::create();
  bb->set<uint64_t>("u", 5);
  EXPECT_EQ(runError(bb, "u = -1"),
            prefixed("u = -1", "Error assigning a value to entry [u] with type [" +
                                   BT::demangle(typeid(uint64_t)) +
                                   "]. \nThe right operand has type [double] and can't be "
                                   "converted to [" +
                                   BT::demangle(typeid(uint64_t)) + "]"));
  EXPECT_EQ(bb->get<uint64_t>("u"), 5u);
}

TEST(ScriptRuntimeErrors, ReportsVariableNotFound_WhenRootEntryIsMissing) {
  auto root = BT::Blackboard::create();
  auto child = BT::Blackboard::create(root);
  child->set<int>("x", 1);
  EXPECT_EQ(runError(child, "@x"), prefixed("@x", "Variable not found: @x"));
}

TEST(ScriptRuntimeErrors, ThrowsRuntimeErrorFromCompiledScript_WhenEvaluationFails) {
  auto fn = BT::ParseScript("a := 1; missing + a");
  ASSERT_TRUE(fn) << fn.error();
  BT::Ast::Environment env{BT::Blackboard::create(), nullptr};
  try {
    fn.value()(env);
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(), "Error in script [a := 1; missing + a]\nVariable not found: missing");
  }
}

// ---------------------------------------------------------------------------
// Syntax errors in scripts attached to XML nodes (spec 10 §8, spec 11 §1.1, §7-§9).

enum class Expect { RUNTIME_ERROR, LOGIC_ERROR };

struct XmlCase {
  const char* name;
  std::string body;     // tree body, the first line of it is XML line 3
  int line;             // line of the offending element
  std::string node;     // instance name that must be mentioned
  std::string script;   // text as the parser sees it
  std::string message;  // parser message
  std::string caret;    // "\n    <script line>\n    <spaces>^"
  Expect type;
};

void PrintTo(const XmlCase& c, std::ostream* os) { *os << c.name; }

class XmlScriptSyntaxErrors : public ::testing::TestWithParam<XmlCase> {};

TEST_P(XmlScriptSyntaxErrors, ThrowsWithLocationAndCaret_WhenScriptDoesNotParse) {
  const XmlCase& c = GetParam();
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  const std::string xml = canopy_test::mainTree(c.body, "<BehaviorTree ID=\"Sub\">\n"
                                                        "  <AlwaysSuccess/>\n"
                                                        "</BehaviorTree>\n");
  std::string what;
  bool right_type = false;
  try {
    auto tree = factory.createTreeFromText(xml);
    FAIL() << "tree created";
  } catch (const BT::LogicError& err) {
    what = err.what();
    right_type = c.type == Expect::LOGIC_ERROR;
  } catch (const BT::RuntimeError& err) {
    what = err.what();
    right_type = c.type == Expect::RUNTIME_ERROR;
  } catch (const std::exception& err) {
    what = err.what();
  }
  EXPECT_TRUE(right_type) << "wrong exception type; message: " << what;
  EXPECT_NE(what.find(c.node), std::string::npos) << "node missing: " << what;
  EXPECT_NE(what.find("(xml text):" + std::to_string(c.line)), std::string::npos)
      << "file/line missing: " << what;
  EXPECT_NE(what.find(c.script), std::string::npos) << "script missing: " << what;
  EXPECT_NE(what.find(c.message), std::string::npos) << "parser message missing: " << what;
  EXPECT_NE(what.find(c.caret), std::string::npos) << "caret line missing: " << what;
}

INSTANTIATE_TEST_SUITE_P(
    Spec11, XmlScriptSyntaxErrors,
    ::testing::Values(
        XmlCase{"ScriptCode",
                "<Sequence>\n  <Script name=\"bad_script\" code=\"a := %\"/>\n</Sequence>", 4,
                "bad_script", "a := %", "Invalid token '%' at position 5",
                "\n    a := %\n         ^", Expect::RUNTIME_ERROR},
        XmlCase{"ScriptCodeAtEndOfInput", "<Script name=\"eoi\" code=\"1 +\"/>", 3, "eoi", "1 +",
                "Expected operand at position 3 (got '')", "\n    1 +\n       ^",
                Expect::RUNTIME_ERROR},
        XmlCase{"ScriptCodeSecondLine",
                "<Sequence>\n  <Script name=\"two_lines\" code=\"a := 1;&#10;b := %\"/>\n"
                "</Sequence>",
                4, "two_lines", "a := 1;\nb := %", "Invalid token '%' at position 13",
                "\n    b := %\n         ^", Expect::RUNTIME_ERROR},
        XmlCase{"ScriptConditionCode",
                "<Sequence>\n\n  <ScriptCondition name=\"bad_cond\" code=\"x == (1\"/>\n"
                "</Sequence>",
                5, "bad_cond", "x == (1", "Parse error at position 7: expected ')' (got '')",
                "\n    x == (1\n           ^", Expect::RUNTIME_ERROR},
        XmlCase{"PreconditionIf",
                "<Precondition name=\"bad_pre\" if=\"a ? b\" else=\"FAILURE\">\n"
                "  <AlwaysSuccess/>\n</Precondition>",
                3, "bad_pre", "a ? b",
                "Parse error at position 5: expected ':' in ternary expression (got '')",
                "\n    a ? b\n         ^", Expect::RUNTIME_ERROR},
        XmlCase{"FailureIfAttribute",
                "<Sequence>\n  <SyncAction name=\"guarded_action\" _failureIf=\"x ?? 1\"/>\n</Sequence>",
                4, "guarded_action", "x ?? 1", "Expected operand at position 3 (got '?')",
                "\n    x ?? 1\n       ^", Expect::LOGIC_ERROR},
        XmlCase{"SuccessIfAttribute",
                "<Sequence>\n  <SyncAction name=\"guarded_action\" _successIf=\"'open\"/>\n</Sequence>",
                4, "guarded_action", "'open", "Invalid token ''open' at position 0",
                "\n    'open\n    ^", Expect::LOGIC_ERROR},
        XmlCase{"SkipIfAttribute",
                "<Sequence>\n  <SyncAction name=\"guarded_action\" _skipIf=\"x ? 1\"/>\n</Sequence>", 4,
                "guarded_action", "x ? 1",
                "Parse error at position 5: expected ':' in ternary expression (got '')",
                "\n    x ? 1\n         ^", Expect::LOGIC_ERROR},
        XmlCase{"WhileAttribute",
                "<Sequence>\n  <SyncAction name=\"guarded_action\" _while=\"a &lt; %\"/>\n</Sequence>",
                4, "guarded_action", "a < %", "Invalid token '%' at position 4",
                "\n    a < %\n        ^", Expect::LOGIC_ERROR},
        XmlCase{"OnSuccessAttribute",
                "<Sequence>\n  <SyncAction name=\"guarded_action\" _onSuccess=\"done := \"/>\n"
                "</Sequence>",
                4, "guarded_action", "done := ", "Expected operand at position 8 (got '')",
                "\n    done := \n            ^", Expect::LOGIC_ERROR},
        XmlCase{"OnFailureAttribute",
                "<Sequence>\n  <SyncAction name=\"guarded_action\" _onFailure=\"n := 3foo\"/>\n"
                "</Sequence>",
                4, "guarded_action", "n := 3foo", "Invalid token '3foo' at position 5",
                "\n    n := 3foo\n         ^", Expect::LOGIC_ERROR},
        XmlCase{"OnHaltedAttribute",
                "<Sequence>\n  <AsyncAction name=\"guarded_action\" _onHalted=\"; h := 1\"/>\n"
                "</Sequence>",
                4, "guarded_action", "; h := 1", "Expected operand at position 0 (got ';')",
                "\n    ; h := 1\n    ^", Expect::LOGIC_ERROR},
        XmlCase{"PostAttribute",
                "<Sequence>\n  <SyncAction name=\"guarded_action\" _post=\"p := (1))\"/>\n</Sequence>",
                4, "guarded_action", "p := (1))", "Expected operand at position 8 (got ')')",
                "\n    p := (1))\n            ^", Expect::LOGIC_ERROR},
        XmlCase{"AttributeOnControlNode",
                "<Sequence name=\"seq_node\" _skipIf=\"a .\">\n  <AlwaysSuccess/>\n</Sequence>", 3,
                "seq_node", "a .", "Invalid token '.' at position 2", "\n    a .\n      ^",
                Expect::LOGIC_ERROR},
        XmlCase{"AttributeOnSubTree",
                "<Sequence>\n  <AlwaysSuccess/>\n  <SubTree ID=\"Sub\" name=\"sub_node\" "
                "_skipIf=\"1 +\"/>\n</Sequence>",
                5, "sub_node", "1 +", "Expected operand at position 3 (got '')", "\n    1 +\n       ^",
                Expect::LOGIC_ERROR}),
    [](const ::testing::TestParamInfo<XmlCase>& info) { return std::string(info.param.name); });

TEST(XmlScriptErrors, ThrowsEmptyScript_WhenScriptCodeIsBlank) {
  BT::BehaviorTreeFactory factory;
  try {
    auto tree = factory.createTreeFromText(canopy_test::mainTree("<Script code=\"  \"/>"));
    FAIL() << "tree created";
  } catch (const BT::RuntimeError& err) {
    EXPECT_NE(std::string(err.what()).find("Empty Script"), std::string::npos) << err.what();
  }
}

TEST(XmlScriptErrors, ThrowsMissingPort_WhenScriptHasNoCode) {
  BT::BehaviorTreeFactory factory;
  try {
    auto tree = factory.createTreeFromText(canopy_test::mainTree("<Script/>"));
    FAIL() << "tree created";
  } catch (const BT::RuntimeError& err) {
    EXPECT_NE(std::string(err.what()).find("Missing port [code] in Script"), std::string::npos)
        << err.what();
  }
}

namespace {
/// "x := 1+1+...+1" with `terms` ones joined by `op`.
std::string chainScript(size_t terms, const std::string& op) {
  std::string code = "x := 1";
  for (size_t i = 1; i < terms; i++) {
    code += op;
    code += "1";
  }
  return code;
}
}  // namespace

// A left-associative chain is built by the parser's loop, not its
// recursion: the height limit is what keeps the compiler (which recurses)
// from exhausting the stack (30,000 terms crashed before the limit; 5,000
// were accepted).
TEST(ScriptParse, RejectsOperatorChain_WhenItIsDeeperThanTheLimit) {
  for (const std::string op : {"+", "*", "&&", "..", "|"}) {
    auto parsed = BT::ParseScript(chainScript(5000, op));
    ASSERT_FALSE(parsed.has_value()) << op;
    EXPECT_NE(parsed.error().find("Expression too deeply nested"), std::string::npos)
        << parsed.error();
    EXPECT_NE(parsed.error().find("more than 1024 levels"), std::string::npos)
        << parsed.error();
  }
}

TEST(ScriptParse, RunsOperatorChain_WhenItIsWithinTheLimit) {
  auto parsed = BT::ParseScript(chainScript(1000, "+"));
  ASSERT_TRUE(parsed.has_value()) << parsed.error();
  BT::Ast::Environment env{BT::Blackboard::create(), nullptr};
  auto result = parsed.value()(env);
  EXPECT_EQ(result.cast<int64_t>(), 1000);
  // The tree of "x := " and n ones has n + 1 levels (the ones, the n - 1
  // additions, the assignment): 1,024 levels are allowed, 1,025 are not.
  EXPECT_TRUE(BT::ParseScript(chainScript(1023, "+")).has_value());
  EXPECT_FALSE(BT::ParseScript(chainScript(1024, "+")).has_value());
}

// A long script is quoted by its start and its length, and the error's line
// by a window around the caret: the message stays readable.
TEST(XmlScriptErrors, QuotesTheStartOfALongScript_WhenItHasAnError) {
  BT::BehaviorTreeFactory factory;
  const std::string code = chainScript(3000, "+");
  try {
    auto tree =
        factory.createTreeFromText(canopy_test::mainTree("<Script code=\"" + code + "\"/>"));
    FAIL() << "tree created";
  } catch (const BT::RuntimeError& err) {
    const std::string message = err.what();
    EXPECT_LT(message.size(), 1000u) << message.size();
    EXPECT_NE(message.find("...\" (" + std::to_string(code.size()) + " characters)"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("\n    ...+1+1"), std::string::npos) << message;
    EXPECT_NE(message.find("node 'Script"), std::string::npos) << message;
  }
}

namespace {
std::string scriptCreationError(const std::string& code) {
  BT::BehaviorTreeFactory factory;
  try {
    auto tree =
        factory.createTreeFromText(canopy_test::mainTree("<Script code=\"" + code + "\"/>"));
  } catch (const BT::RuntimeError& err) {
    return err.what();
  }
  return "tree created";
}

// Whether every multi-byte sequence of `text` is complete (lead byte, then
// as many continuation bytes as it announces).
bool wholeUtf8Characters(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const size_t length = lead < 0x80 ? 1 : lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
    if (length == 0 || i + length > text.size()) {
      return false;
    }
    for (size_t k = 1; k < length; k++) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) {
        return false;
      }
    }
    i += length;
  }
  return true;
}
}  // namespace

// The caret, the window around it and the quoted script count characters,
// not bytes: a script's string may hold any UTF-8 text. The caret sat five
// columns past a line of five 'é', and a window or quote cut inside a
// character made the message invalid UTF-8.
TEST(XmlScriptErrors, CaretWindowAndQuoteCountCharacters_NotBytes) {
  const std::string e5 = "\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9";  // ééééé
  const std::string short_error = scriptCreationError("msg := '" + e5 + "' +");
  EXPECT_NE(short_error.find("\n    msg := '" + e5 + "' +\n    " + std::string(16, ' ') + "^"),
            std::string::npos)
      << short_error;
  // A tab before the error stays a tab in the caret line.
  const std::string tab_error = scriptCreationError("a := 1;&#9;b := +");
  EXPECT_NE(tab_error.find("\n    a := 1;\tb := +\n    " + std::string(7, ' ') + "\t" +
                           std::string(5, ' ') + "^"),
            std::string::npos)
      << tab_error;
  std::string many;
  for (int i = 0; i < 250; i++) {
    many += "\xC3\xA9";
  }
  const std::string code = "msg := 'x" + many + "' +";  // 262 characters, 512 bytes
  const std::string long_error = scriptCreationError(code);
  EXPECT_TRUE(wholeUtf8Characters(long_error)) << long_error;
  EXPECT_NE(long_error.find("...\" (262 characters)"), std::string::npos) << long_error;
  EXPECT_NE(long_error.find("\n    ...\xC3\xA9"), std::string::npos) << long_error;
  EXPECT_NE(long_error.find("\n    " + std::string(63, ' ') + "^"), std::string::npos)
      << long_error;
  // A character outside a string: its first byte is the invalid token (10
  // §2, 4.10's text); the caret stands under the character, shown whole.
  const std::string token_error = scriptCreationError("x := \xC3\xA9;");
  EXPECT_NE(token_error.find("Invalid token '\xC3' at position 5"), std::string::npos)
      << token_error;
  EXPECT_NE(token_error.find("\n    x := \xC3\xA9;\n         ^"), std::string::npos) << token_error;
  // Bytes that are no UTF-8 count one each: the window still bounds the line.
  const std::string bytes_error =
      BT::ParseScript("x := '" + std::string(100000, '\x80') + "' + )").error();
  EXPECT_LT(bytes_error.size(), 1000u);
}

// ---------------------------------------------------------------------------
// Run-time errors inside Script nodes reach tickOnce() as NodeExecutionError.

TEST(ScriptNodeErrors, ThrowsNodeExecutionError_WhenScriptFailsAtRunTime) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence>\n  <Script name=\"boom\" code=\"x := 1; y = 2\"/>\n</Sequence>"));
  // tick 1: Sequence -> throws; boom -> throws (y does not exist)
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_STREQ(err.what(),
                 "Exception in node 'boom' [Script]: Error in script [x := 1; y = 2]\n"
                 "The blackboard entry [y] doesn't exist, yet.\n"
                 "If you want to create a new one, use the operator [:=] instead of [=]");
    EXPECT_EQ(err.failedNode().node_name, "boom");
    EXPECT_EQ(err.failedNode().node_path, "boom");
    EXPECT_EQ(err.failedNode().registration_name, "Script");
  }
  // The statement before the failing one kept its side effect.
  EXPECT_EQ(tree.rootBlackboard()->get<int64_t>("x"), 1);
}

TEST(ScriptNodeErrors, UsesFullPath_WhenScriptIsInsideSubTree) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence>\n  <SubTree ID=\"Sub\"/>\n</Sequence>",
      "<BehaviorTree ID=\"Sub\">\n  <Script code=\"'a' - 1\"/>\n</BehaviorTree>\n"));
  // tick 1: Sequence -> throws; Sub::2 -> throws; Script::3 -> throws
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_STREQ(err.what(),
                 "Exception in node 'Sub::2/Script::3' [Script]: Error in script ['a' - 1]\n"
                 "Operation not permitted");
  }
}

TEST(ScriptNodeErrors, ThrowsNodeExecutionError_WhenFormerlyPlainRuntimeError) {
  // 4.10 leaks std::runtime_error here; Canopy makes it a script RuntimeError (decision 3).
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      canopy_test::mainTree("<Script name=\"conv\" code=\"x := 3; x /= 2\"/>"));
  // tick 1: conv -> throws
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_STREQ(err.what(),
                 "Exception in node 'conv' [Script]: Error in script [x := 3; x /= 2]\n"
                 "Invalid floating point to integer conversion");
  }
}

TEST(ScriptNodeErrors, ThrowsImplicitBoolCast_WhenScriptConditionYieldsInteger) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      canopy_test::mainTree("<ScriptCondition name=\"cond\" code=\"a := 5\"/>"));
  // tick 1: cond -> throws (int64 5 is not a bool)
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_STREQ(err.what(),
                 "Exception in node 'cond' [ScriptCondition]: Implicit casting to bool is not "
                 "allowed");
  }
}

TEST(ScriptNodeErrors, ReturnsConditionResult_WhenScriptConditionYieldsBoolLike) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence>\n  <Script code=\"a := 1\"/>\n  <ScriptCondition code=\"a\"/>\n"
      "  <ScriptCondition code=\"a == 2\"/>\n</Sequence>"));
  // tick 1: Sequence -> FAILURE; Script -> SUCCESS; cond(a=1) -> SUCCESS; cond(a==2) -> FAILURE
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::FAILURE);
}

// ---------------------------------------------------------------------------
// Compiled scripts: copies and re-use on several blackboards.

TEST(ScriptFunctionReuse, GivesEachBlackboardItsOwnResult_WhenUsedAlternately) {
  auto fn = BT::ParseScript("x = x + 1; x");
  ASSERT_TRUE(fn) << fn.error();
  auto bb1 = BT::Blackboard::create();
  auto bb2 = BT::Blackboard::create();
  bb1->set<double>("x", 1.0);
  bb2->set<double>("x", 10.0);
  BT::Ast::Environment env1{bb1, nullptr};
  BT::Ast::Environment env2{bb2, nullptr};
  EXPECT_DOUBLE_EQ(fn.value()(env1).cast<double>(), 2.0);
  EXPECT_DOUBLE_EQ(fn.value()(env2).cast<double>(), 11.0);
  EXPECT_DOUBLE_EQ(fn.value()(env1).cast<double>(), 3.0);
  EXPECT_DOUBLE_EQ(fn.value()(env2).cast<double>(), 12.0);
  EXPECT_DOUBLE_EQ(bb1->get<double>("x"), 3.0);
  EXPECT_DOUBLE_EQ(bb2->get<double>("x"), 12.0);
}

TEST(ScriptFunctionReuse, SeesRemovedEntry_WhenEntryWasUnsetBetweenRuns) {
  auto fn = BT::ParseScript("x + 1");
  ASSERT_TRUE(fn) << fn.error();
  auto bb = BT::Blackboard::create();
  bb->set<int>("x", 1);
  BT::Ast::Environment env{bb, nullptr};
  EXPECT_DOUBLE_EQ(fn.value()(env).cast<double>(), 2.0);
  bb->unset("x");
  EXPECT_THROW(fn.value()(env), BT::RuntimeError);
  bb->set<int>("x", 41);
  EXPECT_DOUBLE_EQ(fn.value()(env).cast<double>(), 42.0);
}

TEST(ScriptFunctionReuse, SeesRetypedEntry_WhenEntryWasReplacedBetweenRuns) {
  auto fn = BT::ParseScript("x .. '!'");
  ASSERT_TRUE(fn) << fn.error();
  auto bb = BT::Blackboard::create();
  bb->set<std::string>("x", "hi");
  BT::Ast::Environment env{bb, nullptr};
  EXPECT_EQ(fn.value()(env).cast<std::string>(), "hi!");
  bb->unset("x");
  bb->set<int>("x", 7);
  EXPECT_EQ(fn.value()(env).cast<std::string>(), "7!");
}

TEST(ScriptFunctionReuse, WorksOnNewBlackboard_WhenPreviousBlackboardWasDestroyed) {
  auto fn = BT::ParseScript("x := x + 1");
  ASSERT_TRUE(fn) << fn.error();
  for (int round = 0; round < 3; ++round) {
    auto bb = BT::Blackboard::create();
    bb->set<double>("x", round * 100.0);
    BT::Ast::Environment env{bb, nullptr};
    EXPECT_DOUBLE_EQ(fn.value()(env).cast<double>(), round * 100.0 + 1.0);
    EXPECT_DOUBLE_EQ(bb->get<double>("x"), round * 100.0 + 1.0);
  }
}

TEST(ScriptFunctionReuse, CreatesEntryInEach_WhenRunOnTwoBlackboards) {
  auto fn = BT::ParseScript("n := 5; n += 1");
  ASSERT_TRUE(fn) << fn.error();
  auto bb1 = BT::Blackboard::create();
  auto bb2 = BT::Blackboard::create();
  BT::Ast::Environment env1{bb1, nullptr};
  BT::Ast::Environment env2{bb2, nullptr};
  EXPECT_EQ(fn.value()(env1).cast<int64_t>(), 6);
  EXPECT_EQ(fn.value()(env2).cast<int64_t>(), 6);
  EXPECT_EQ(bb1->get<int64_t>("n"), 6);
  EXPECT_EQ(bb2->get<int64_t>("n"), 6);
}

TEST(ScriptFunctionCopies, AreIndependent_WhenUsedOnDifferentBlackboards) {
  auto parsed = BT::ParseScript("x = x * 2; x");
  ASSERT_TRUE(parsed) << parsed.error();
  auto bb1 = BT::Blackboard::create();
  auto bb2 = BT::Blackboard::create();
  bb1->set<double>("x", 1.0);
  bb2->set<double>("x", 3.0);
  BT::Ast::Environment env1{bb1, nullptr};
  BT::Ast::Environment env2{bb2, nullptr};

  BT::ScriptFunction original = parsed.value();
  EXPECT_DOUBLE_EQ(original(env1).cast<double>(), 2.0);  // original used (and warmed) first
  BT::ScriptFunction copy = original;
  EXPECT_DOUBLE_EQ(copy(env2).cast<double>(), 6.0);
  EXPECT_DOUBLE_EQ(original(env1).cast<double>(), 4.0);
  EXPECT_DOUBLE_EQ(copy(env2).cast<double>(), 12.0);
  EXPECT_DOUBLE_EQ(copy(env1).cast<double>(), 8.0);
  EXPECT_DOUBLE_EQ(bb1->get<double>("x"), 8.0);
  EXPECT_DOUBLE_EQ(bb2->get<double>("x"), 12.0);
}

TEST(ScriptFunctionCopies, KeepWorking_WhenOriginalIsDestroyed) {
  auto bb = BT::Blackboard::create();
  bb->set<double>("x", 1.0);
  BT::Ast::Environment env{bb, nullptr};
  BT::ScriptFunction copy;
  {
    auto parsed = BT::ParseScript("x = x + 0.5; x");
    ASSERT_TRUE(parsed) << parsed.error();
    BT::ScriptFunction original = parsed.value();
    EXPECT_DOUBLE_EQ(original(env).cast<double>(), 1.5);
    copy = original;
  }
  EXPECT_DOUBLE_EQ(copy(env).cast<double>(), 2.0);
  BT::ScriptFunction moved = std::move(copy);
  EXPECT_DOUBLE_EQ(moved(env).cast<double>(), 2.5);
}

TEST(ScriptFunctionCopies, ReportOwnScriptText_WhenFailing) {
  auto a = BT::ParseScript("missing_a");
  auto b = BT::ParseScript("missing_b");
  ASSERT_TRUE(a && b);
  BT::ScriptFunction copy_a = a.value();
  BT::ScriptFunction copy_b = b.value();
  BT::Ast::Environment env{BT::Blackboard::create(), nullptr};
  try {
    copy_b(env);
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(), "Error in script [missing_b]\nVariable not found: missing_b");
  }
  try {
    copy_a(env);
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(), "Error in script [missing_a]\nVariable not found: missing_a");
  }
}

// ---------------------------------------------------------------------------
// Scripting enums registered in the factory (spec 10 §7).

TEST(ScriptingEnums, AreUsableByName_WhenRegisteredOneByOne) {
  BT::BehaviorTreeFactory factory;
  factory.registerScriptingEnum("LOW_BATTERY", 10);
  factory.registerScriptingEnum("OK", 20);
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence>\n  <Script code=\"state := LOW_BATTERY; name := 'OK'; level := 0\"/>\n"
      "  <Script code=\"level = 'LOW_BATTERY'\"/>\n"
      "  <ScriptCondition code=\"state == 10 &amp;&amp; name == OK\"/>\n</Sequence>"));
  // tick 1: Sequence -> SUCCESS; Script -> SUCCESS; Script -> SUCCESS; ScriptCondition -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_DOUBLE_EQ(bb->get<double>("state"), 10.0);
  // A string holding an enum name assigned into a numeric entry stores the value.
  EXPECT_DOUBLE_EQ(bb->get<double>("level"), 10.0);
}

TEST(ScriptingEnums, RegistersEveryEnumerator_WhenRegisteredFromEnumType) {
  BT::BehaviorTreeFactory factory;
  factory.registerScriptingEnums<Color>();
  auto tree = factory.createTreeFromText(
      canopy_test::mainTree("<Script code=\"r := Red; g := Green; b := Blue\"/>"));
  // tick 1: Script -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_DOUBLE_EQ(bb->get<double>("r"), 0.0);
  EXPECT_DOUBLE_EQ(bb->get<double>("g"), 5.0);
  EXPECT_DOUBLE_EQ(bb->get<double>("b"), 6.0);
}

TEST(ScriptingEnums, IsNoOp_WhenSameNameRegisteredWithSameValue) {
  BT::BehaviorTreeFactory factory;
  factory.registerScriptingEnum("ONE", 1);
  EXPECT_NO_THROW(factory.registerScriptingEnum("ONE", 1));
  factory.registerScriptingEnums<Color>();
  EXPECT_NO_THROW(factory.registerScriptingEnums<Color>());
}

TEST(ScriptingEnums, ThrowsLogicError_WhenSameNameRegisteredWithOtherValue) {
  BT::BehaviorTreeFactory factory;
  factory.registerScriptingEnum("ONE", 1);
  try {
    factory.registerScriptingEnum("ONE", 2);
    FAIL() << "no exception";
  } catch (const BT::LogicError& err) {
    EXPECT_STREQ(err.what(),
                 "Registering the enum [ONE] twice with different values, first 1 and later 2");
  }
  factory.registerScriptingEnum("Green", 4);
  EXPECT_THROW(factory.registerScriptingEnums<Color>(), BT::LogicError);
}

TEST(ScriptingEnums, AreVisibleToExistingTree_WhenRegisteredAfterCreation) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(canopy_test::mainTree("<Script code=\"v := LATE\"/>"));
  factory.registerScriptingEnum("LATE", 42);
  // tick 1: Script -> SUCCESS (LATE resolves through the shared table)
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("v"), 42.0);
}

// The evaluator checks the enums table once per run, not per name: an enum
// registered between two ticks must still be seen by a script that already
// ran (and cached the name as a blackboard entry), on the fast and the
// general paths.
TEST(ScriptingEnums, AreVisibleToAScriptThatAlreadyRan_WhenRegisteredBetweenTicks) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence><Script code=\"v := LATE\"/><Script code=\"w := LATE * 2\"/>"
      "<ScriptCondition code=\"LATE == 42\"/></Sequence>"));
  tree.rootBlackboard()->set("LATE", 5);
  // tick 1: the Scripts read the entry; the condition is false -> FAILURE
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::FAILURE);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("v"), 5.0);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("w"), 10.0);
  factory.registerScriptingEnum("LATE", 42);
  // tick 2: the enum wins over the entry of the same name -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("v"), 42.0);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("w"), 84.0);
}

TEST(ScriptingEnums, ReportsVariableNotFound_WhenEnumIsNotRegistered) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(canopy_test::mainTree("<Script code=\"v := NOPE\"/>"));
  // tick 1: Script -> throws
  EXPECT_THROW(tree.tickOnce(), BT::NodeExecutionError);
}

TEST(ScriptingEnums, WriteIntoTypedPortEntries_WhenEntriesWereNeverWritten) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<GearReader>("GearReader");
  factory.registerScriptingEnums<Gear>();
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence>\n  <Script code=\"gear := SECOND; limit := 30\"/>\n"
      "  <GearReader name=\"reader\" gear=\"{gear}\" limit=\"{limit}\"/>\n</Sequence>"));
  auto* reader = canopy_test::findNode<GearReader>(tree, "reader");
  ASSERT_NE(reader, nullptr);
  // tick 1: Sequence -> SUCCESS; Script -> SUCCESS; reader -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(reader->gear_error, "");
  EXPECT_EQ(reader->limit_error, "");
  EXPECT_EQ(reader->gear, Gear::SECOND);
  EXPECT_EQ(reader->limit, 30);
}

TEST(ScriptingEnums, WriteThroughRemapping_WhenEntryLivesInParentBlackboard) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<GearReader>("GearReader");
  factory.registerScriptingEnums<Gear>();
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence>\n  <SubTree ID=\"Sub\" limit=\"{lim}\" gear=\"{g}\"/>\n"
      "  <GearReader name=\"outer\" gear=\"{g}\" limit=\"{lim}\"/>\n</Sequence>",
      "<BehaviorTree ID=\"Sub\">\n  <Sequence>\n"
      "    <Script code=\"limit := 30; gear := REVERSE\"/>\n"
      "    <GearReader name=\"inner\" gear=\"{gear}\" limit=\"{limit}\"/>\n"
      "  </Sequence>\n</BehaviorTree>\n"));
  auto* inner = canopy_test::findNode<GearReader>(tree, "inner");
  auto* outer = canopy_test::findNode<GearReader>(tree, "outer");
  ASSERT_NE(inner, nullptr);
  ASSERT_NE(outer, nullptr);
  // tick 1: Sequence -> SUCCESS; Sub -> SUCCESS (Script, inner); outer -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(inner->limit_error, "");
  EXPECT_EQ(inner->limit, 30);
  EXPECT_EQ(inner->gear, Gear::REVERSE);
  EXPECT_EQ(outer->limit, 30);
  EXPECT_EQ(outer->gear, Gear::REVERSE);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("lim"), 30);
}

TEST(ScriptingEnums, RejectsFraction_WhenWritingIntoIntPortEntry) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<GearReader>("GearReader");
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence>\n  <Script name=\"w\" code=\"limit := 2.5\"/>\n"
      "  <GearReader limit=\"{limit}\"/>\n</Sequence>"));
  // tick 1: Sequence -> throws; w -> throws (2.5 does not fit an int)
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_STREQ(err.what(),
                 "Exception in node 'w' [Script]: Error in script [limit := 2.5]\n"
                 "Error assigning a value to entry [limit] with type [int]. \n"
                 "The right operand has type [double] and can't be converted to [int]");
  }
}

}  // namespace script_errors_test

namespace script_errors_test {

// The first write into a typed entry never written (10 N5): what 4.x
// accepted and reads back must still work for bool and float, which the
// exact-round-trip check refused (`flag := true` into a bool port's entry).
TEST(ScriptTypedEntries, FirstWriteIntoBoolAndFloatEntriesIsWhatTheyReadBack) {
  auto bb = BT::Blackboard::create();
  bb->createEntry("flag", BT::TypeInfo::Create<bool>());
  bb->createEntry("other", BT::TypeInfo::Create<bool>());
  bb->createEntry("ratio", BT::TypeInfo::Create<float>());
  EXPECT_EQ(runError(bb, "flag := true"), "");
  EXPECT_EQ(bb->get<bool>("flag"), true);
  EXPECT_EQ(runError(bb, "flag := false"), "");
  EXPECT_EQ(bb->get<bool>("flag"), false);
  EXPECT_EQ(runError(bb, "other := 1"), "");
  EXPECT_EQ(bb->get<bool>("other"), true);
  EXPECT_EQ(runError(bb, "ratio := 0.1"), "");
  EXPECT_FLOAT_EQ(bb->get<float>("ratio"), 0.1f);
  // Still refused: a number a float cannot hold, an int a bool cannot.
  bb->createEntry("tiny", BT::TypeInfo::Create<float>());
  EXPECT_NE(runError(bb, "tiny := 1e300"), "");
  bb->createEntry("two", BT::TypeInfo::Create<bool>());
  EXPECT_NE(runError(bb, "two := 2"), "");
}

// A whole double written first into an integer entry is stored as an
// integer: kept as a double, it made the next write of a fraction a write of
// the same kind, accepted (`n := 10 * 3; n = n / 4` stored 7.5 in an int).
TEST(ScriptTypedEntries, FirstWriteOfAWholeDoubleIntoAnIntegerEntryKeepsItAnInteger) {
  auto bb = BT::Blackboard::create();
  bb->createEntry("n", BT::TypeInfo::Create<int>());
  bb->createEntry("retries", BT::TypeInfo::Create<int>());
  bb->createEntry("small", BT::TypeInfo::Create<uint8_t>());
  bb->createEntry("big", BT::TypeInfo::Create<uint64_t>());
  EXPECT_EQ(runError(bb, "n := 10 * 3"), "");
  EXPECT_EQ(bb->get<int>("n"), 30);
  EXPECT_NE(runError(bb, "n = n / 4"), "");
  EXPECT_EQ(bb->get<int>("n"), 30);
  EXPECT_EQ(runError(bb, "retries := -1"), "");  // -1 is a double literal
  EXPECT_NE(runError(bb, "retries = 0.5"), "");
  EXPECT_EQ(bb->get<int>("retries"), -1);
  EXPECT_EQ(runError(bb, "small := 3 * 50"), "");
  EXPECT_NE(runError(bb, "small = 2.5"), "");
  EXPECT_EQ(bb->get<uint8_t>("small"), 150);
  EXPECT_EQ(runError(bb, "big := 1e19"), "");  // above int64, held by uint64
  EXPECT_EQ(bb->get<uint64_t>("big"), 10000000000000000000ull);
  EXPECT_NE(runError(bb, "big = 0.5"), "");
}

// The first write into an enum entry is checked against the enum's
// underlying type, as every later read is (Any's rule): 300 in a uint8_t
// enum was stored, and every getInput then failed.
TEST(ScriptTypedEntries, FirstWriteIntoAnEnumEntryMustFitItsUnderlyingType) {
  enum class Small : uint8_t { A = 1, B = 200 };
  enum class Signed : int8_t { LOW = -100 };
  auto bb = BT::Blackboard::create();
  for (const char* key : {"s1", "s2", "s3", "s4"}) {
    bb->createEntry(key, BT::TypeInfo::Create<Small>());
  }
  bb->createEntry("i1", BT::TypeInfo::Create<Signed>());
  bb->createEntry("i2", BT::TypeInfo::Create<Signed>());
  EXPECT_NE(runError(bb, "s1 := 300"), "");
  EXPECT_NE(runError(bb, "s2 := -1"), "");
  EXPECT_NE(runError(bb, "s3 := 3000000000"), "");
  EXPECT_EQ(runError(bb, "s4 := 200"), "");
  EXPECT_EQ(bb->get<Small>("s4"), Small::B);
  EXPECT_NE(runError(bb, "i1 := 128"), "");
  EXPECT_EQ(runError(bb, "i2 := -100"), "");
  EXPECT_EQ(bb->get<Signed>("i2"), Signed::LOW);
  EXPECT_TRUE(bb->getAnyLocked("s1")->empty());
  // Through a port's declaration too (InputPort<E> makes the entry).
  EXPECT_TRUE(BT::InputPort<Small>("p").second.acceptsEnumValue(255));
  EXPECT_FALSE(BT::InputPort<Small>("p").second.acceptsEnumValue(256));
}

TEST(ScriptParse, ARealLiteralTooSmallForADoubleIsZero) {
  auto bb = BT::Blackboard::create();
  EXPECT_EQ(runError(bb, "x := 1e-400; y := 2.5E+3"), "");
  EXPECT_EQ(bb->get<double>("x"), 0.0);
  EXPECT_EQ(bb->get<double>("y"), 2500.0);
  // The value decides, not the exponent's sign.
  EXPECT_EQ(runError(bb, "z := 0." + std::string(400, '0') + "1"), "");
  EXPECT_EQ(bb->get<double>("z"), 0.0);
  const std::string huge = "1" + std::string(400, '0') + "e-1";
  EXPECT_EQ(runError(bb, "w := " + huge),
            "Invalid token '" + huge + "' at position 5 (real literal out of range)");
}

TEST(ScriptConcatenation, ALargeDoubleIsWrittenWhole) {
  // "%f" into a 64-byte buffer kept the first 63 characters of 1e60.
  auto bb = BT::Blackboard::create();
  EXPECT_EQ(runError(bb, "s := '' .. 1e60"), "");
  EXPECT_EQ(bb->get<std::string>("s"), std::to_string(1e60));
  EXPECT_EQ(runError(bb, "t := 1e300 .. 'x'"), "");
  EXPECT_EQ(bb->get<std::string>("t"), std::to_string(1e300) + "x");
}

}  // namespace script_errors_test

namespace script_errors_test {

// 4.x stored any first write into a typed, never-written entry (10 N5). A
// number into an entry a `std::string` port declared is a write 4.x trees
// rely on: `my_color := Blue` before a Switch whose `variable` port declared
// the entry. The number is stored as it is and read back as text.
TEST(ScriptTypedEntries, FirstNumberIntoAStringEntryIsStoredAsTheNumber) {
  auto bb = BT::Blackboard::create();
  bb->createEntry("s", BT::TypeInfo::Create<std::string>());
  EXPECT_EQ(runError(bb, "s := 42"), "");
  EXPECT_EQ(bb->get<std::string>("s"), "42");  // an integer literal is an int64
  bb->createEntry("r", BT::TypeInfo::Create<std::string>());
  EXPECT_EQ(runError(bb, "r := 2.5"), "");
  EXPECT_EQ(bb->get<std::string>("r"), std::to_string(2.5));
  EXPECT_EQ(bb->get<double>("s"), 42.0);
  // Later writes follow the stored kind, as for any entry holding a number.
  EXPECT_EQ(runError(bb, "s := s + 1"), "");
  EXPECT_EQ(bb->get<double>("s"), 43.0);
  // A string written later makes it a string entry again (10 §6.6 step 6.2:
  // the declared type's converter), and the errors say so.
  EXPECT_EQ(runError(bb, "s = 'abc'"), "");
  EXPECT_TRUE(bb->getEntry("s")->value.isType<std::string>());
  EXPECT_EQ(bb->get<std::string>("s"), "abc");
  EXPECT_EQ(runError(bb, "s = 7"),
            prefixed("s = 7",
                     "Error assigning a value to entry [s] with type [std::string]. \n"
                     "The right operand has type [long] and can't be converted to "
                     "[std::string]"));
}

// The C++ side of the same entry: a std::string written after a script left a
// number there replaces the number. It used to be copied into the number's
// kind, which threw std::runtime_error("Any::copyInto fails"), naming nothing.
TEST(ScriptTypedEntries, AStringWrittenAfterAScriptNumberReplacesIt) {
  auto bb = BT::Blackboard::create();
  bb->createEntry("s", BT::TypeInfo::Create<std::string>());
  EXPECT_EQ(runError(bb, "s := 42"), "");
  bb->set("s", std::string("text"));
  EXPECT_TRUE(bb->getEntry("s")->value.isType<std::string>());
  EXPECT_EQ(bb->get<std::string>("s"), "text");
  bb->createEntry("t", BT::TypeInfo::Create<std::string>());
  EXPECT_EQ(runError(bb, "t := 7"), "");
  bb->set("t", "literal");  // a const char*, stored as a std::string
  EXPECT_EQ(bb->get<std::string>("t"), "literal");

  // The tutorial's shape: a script, then a node's std::string output port.
  BT::BehaviorTreeFactory factory;
  factory.registerSimpleAction("Think",
                               [](BT::TreeNode& node) {
                                 return node.setOutput("text", std::string("hello"))
                                            ? BT::NodeStatus::SUCCESS
                                            : BT::NodeStatus::FAILURE;
                               },
                               {BT::OutputPort<std::string>("text")});
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence><Script code=\"answer := 42\"/><Think text=\"{answer}\"/></Sequence>"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("answer"), "hello");
}

}  // namespace script_errors_test
