// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Spec 10 §10 (scripting conformance table) as a table-driven test: one Row per
// table row, each run as its own test against a fresh blackboard and the enum
// table {RED:1, BLUE:3, GREEN:5}.
//
// Rows that follow a documented Canopy decision instead of the 4.10 text:
//   28, 136      integer literal out of range is a parse error;
//   59, 135      `..` between two numbers is "Operation not permitted";
//   X: rows      every run-time error is a BT::RuntimeError with the
//                "Error in script [...]" prefix, returned by ParseScriptAndExecute;
//   133-135      a failed right side does not create the entry;
//   112          the first write into a typed, never-written entry is checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <set>
#include <string>
#include <typeindex>
#include <vector>

#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/exceptions.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"

namespace {

enum class Kind { I64, DBL, STR, EMPTY, PARSE_ERROR, RUN_ERROR };

/// What a script yields: a value (kind, value, original type tag) or an error.
struct Outcome {
  Kind kind = Kind::EMPTY;
  int64_t i = 0;
  double d = 0.0;
  std::string s;  // string value, or the error text (R: the reason only)
  std::type_index tag = typeid(void);
};

Outcome I64(int64_t v, std::type_index tag = typeid(int64_t)) {
  Outcome o;
  o.kind = Kind::I64;
  o.i = v;
  o.tag = tag;
  return o;
}
Outcome DBL(double v) {
  Outcome o;
  o.kind = Kind::DBL;
  o.d = v;
  o.tag = typeid(double);
  return o;
}
Outcome STR(std::string v) {
  Outcome o;
  o.kind = Kind::STR;
  o.s = std::move(v);
  o.tag = typeid(std::string);
  return o;
}
Outcome EMPTY() { return Outcome{}; }
Outcome P(std::string message) {
  Outcome o;
  o.kind = Kind::PARSE_ERROR;
  o.s = std::move(message);
  return o;
}
Outcome R(std::string reason) {
  Outcome o;
  o.kind = Kind::RUN_ERROR;
  o.s = std::move(reason);
  return o;
}

/// One blackboard entry expected after the script ran.
struct After {
  std::string key;
  bool absent = false;
  Outcome value;  // EMPTY kind: the entry exists and holds no value
};

After A(std::string key, Outcome value) { return After{std::move(key), false, value}; }
After ABSENT(std::string key) { return After{std::move(key), true, {}}; }
After A_EMPTY(std::string key) { return After{std::move(key), false, EMPTY()}; }

struct Row {
  int id;
  const char* name;            // readable part of the test name
  std::vector<const char*> before;  // "int:x=5", "u8:x", "bool:b=true", "dbl:d=1.5", "str:s=hi"
  std::string script;
  Outcome result;
  std::vector<After> after;    // a blank "After" cell: the blackboard did not change
  bool in_child_blackboard = false;  // run in a child of the root (row 109)
};

const char* const kLong = "long";  // demangled int64_t on LP64 GCC/Clang

std::string assignError(const std::string& key, const std::string& dst, const std::string& src) {
  return "Error assigning a value to entry [" + key + "] with type [" + dst +
         "]. \nThe right operand has type [" + src + "] and can't be converted to [" + dst + "]";
}

std::vector<Row> conformanceRows() {
  const std::type_index kInt = typeid(int);
  const std::type_index kBool = typeid(bool);
  const std::type_index kU8 = typeid(uint8_t);
  const double kInf = std::numeric_limits<double>::infinity();
  return {
      {1, "DecimalLiteral_IsInt64", {}, "628", I64(628), {}},
      {2, "NegativeLiteral_IsDouble", {}, "-628", DBL(-628), {}},
      {3, "HexLiteral_IsInt64", {}, "0x1F", I64(31), {}},
      {4, "HexLiteralUpperX_IsInt64", {}, "0XFF", I64(255), {}},
      {5, "RealLiteral_IsDouble", {}, "3.14", DBL(3.14), {}},
      {6, "ExponentLiteral_IsDouble", {}, "3e2", DBL(300), {}},
      {7, "NegativeExponent_IsDouble", {}, "2.5E-1", DBL(0.25), {}},
      {8, "StringLiteral_KeepsSpaces", {}, "'hello world '", STR("hello world "), {}},
      {9, "True_IsDoubleOne", {}, "true", DBL(1), {}},
      {10, "False_IsDoubleZero", {}, "false", DBL(0), {}},
      {11, "HexWithoutDigits_IsInvalid", {}, "0x", P("Invalid token '0x' at position 0"), {}},
      {12, "HexWithFraction_IsInvalid", {}, "0x1.5", P("Invalid token '0x1.5' at position 0"), {}},
      {13, "NumberFollowedByLetters_IsInvalid", {}, "3foo",
       P("Invalid token '3foo' at position 0"), {}},
      {14, "TrailingDot_IsInvalid", {}, "65.", P("Invalid token '65.' at position 0"), {}},
      {15, "ExponentWithoutDigits_IsInvalid", {}, "3e+", P("Invalid token '3e+' at position 0"),
       {}},
      {16, "LeadingDot_IsInvalid", {}, ".5", P("Invalid token '.' at position 0"), {}},
      {17, "DoubleQuote_IsInvalid", {}, "\"abc\"", P("Invalid token '\"' at position 0"), {}},
      {18, "UnterminatedString_IsInvalid", {}, "'abc", P("Invalid token ''abc' at position 0"),
       {}},
      {19, "Percent_IsInvalid", {}, "10 % 3", P("Invalid token '%' at position 3"), {}},
      {20, "Comma_IsInvalid", {}, "a := 1, b := 2", P("Invalid token ',' at position 6"), {}},
      {21, "MissingParen_IsParseError", {}, "(1 + 2",
       P("Parse error at position 6: expected ')' (got '')"), {}},
      {22, "MissingOperand_IsParseError", {}, "1 +", P("Expected operand at position 3 (got '')"),
       {}},
      {23, "LeadingSemicolon_IsParseError", {}, ";",
       P("Expected operand at position 0 (got ';')"), {}},
      {24, "TernaryWithoutColon_IsParseError", {}, "true ? 1",
       P("Parse error at position 8: expected ':' in ternary expression (got '')"), {}},
      {25, "AssignAfterTernary_IsParseError", {}, "true ? 1 : 2 = 5",
       P("Expected operand at position 13 (got '=')"), {}},
      {26, "ColonSpaceEquals_IsParseError", {}, "x : = 1",
       P("Expected operand at position 2 (got ':')"), {}},
      {27, "EmptyString_IsEmptyScript", {}, "", P("Empty Script"), {}},
      {27, "BlankString_IsEmptyScript", {}, "   ", P("Empty Script"), {}},
      // Canopy decision 1 (4.10: i64 0).
      {28, "DecimalOverflow_IsParseError", {}, "99999999999999999999",
       P("Invalid token '99999999999999999999' at position 0 (integer literal out of range)"),
       {}},
      {29, "UnknownName_IsRunError", {}, "x", R("Variable not found: x"), {}},
      {30, "Statements_LastValueIsResult", {}, "x := 3; y := 5; x + y", DBL(8),
       {A("x", I64(3)), A("y", I64(5))}},
      {31, "RepeatedSemicolons_AreAccepted", {}, "a := 1;;; b := 2;;", I64(2),
       {A("a", I64(1)), A("b", I64(2))}},
      {32, "MissingSeparator_IsAccepted", {}, "a := 1 b := 2", I64(2),
       {A("a", I64(1)), A("b", I64(2))}},
      {33, "ChainedAssignment_AssignsBoth", {}, "a := b := 7", I64(7),
       {A("a", I64(7)), A("b", I64(7))}},
      {34, "FractionIntoInt64Entry_IsRunError", {}, "x := 3; x = 2.5",
       R(assignError("x", kLong, "double")), {A("x", I64(3))}},
      {35, "NumericStringIntoInt64Entry_MakesDouble", {}, "x := 3; x = '7'", DBL(7),
       {A("x", DBL(7))}},
      // Canopy decision 3 (4.10: plain std::runtime_error).
      {36, "DivideAssignFraction_IsRunError", {}, "x := 3; x /= 2",
       R("Invalid floating point to integer conversion"), {A("x", I64(3))}},
      {37, "DivideAssignOnDouble_KeepsFraction", {}, "x := 3.0; x /= 2", DBL(1.5),
       {A("x", DBL(1.5))}},
      {38, "AddAssignOnInt64_StaysInt64", {}, "x := 5; x += 1", I64(6), {A("x", I64(6))}},
      {39, "MultiplyAssignFraction_IsRunError", {}, "x := 5; x *= 2.5",
       R("Invalid floating point to integer conversion"), {A("x", I64(5))}},
      {40, "AddAssignStrings_Concatenates", {}, "x := 'ab'; x += 'cd'", STR("abcd"),
       {A("x", STR("abcd"))}},
      {41, "AddAssignNumberToString_IsRunError", {}, "x := 'ab'; x += 1",
       R("This Assignment operator can't be used with a non-numeric type"),
       {A("x", STR("ab"))}},
      {42, "SubtractAssignStrings_IsRunError", {}, "x := 'ab'; x -= 'b'",
       R("Operator not supported for strings"), {A("x", STR("ab"))}},
      {43, "AddAssignStringToNumber_IsRunError", {}, "x := 0; x += 'a'",
       R("Any::copyInto fails"), {A("x", I64(0))}},
      {44, "NumberIntoStringEntry_IsRunError", {}, "x := 'hello'; x = 5",
       R(assignError("x", "std::string", kLong)), {A("x", STR("hello"))}},
      {45, "ColonAssignNumberIntoStringEntry_IsRunError", {}, "x := 'hello'; x := 5",
       R(assignError("x", "std::string", kLong)), {A("x", STR("hello"))}},
      {46, "AssignToMissingEntry_IsRunError", {}, "new_var = 69",
       R("The blackboard entry [new_var] doesn't exist, yet.\n"
         "If you want to create a new one, use the operator [:=] instead of [=]"),
       {ABSENT("new_var")}},
      {47, "AssignToLiteral_IsRunError", {}, "3 = 2",
       R("Assignment left operand not a blackboard entry"), {}},
      {48, "MinusPlus_AreLeftAssociative", {}, "5 - 2 + 1", DBL(4), {}},
      {49, "Divisions_AreLeftAssociative", {}, "12 / 3 / 2", DBL(2), {}},
      {50, "Multiplication_BindsTighter", {}, "2 + 3 * 4 - 1", DBL(13), {}},
      {51, "Parentheses_Group", {}, "(2 + 3) * 4", DBL(20), {}},
      {52, "UnaryMinus_BindsTighterThanMultiply", {}, "-2 * 3", DBL(-6), {}},
      {53, "DivisionByZero_IsInfinity", {}, "1 / 0", DBL(kInf), {}},
      {54, "ConcatStrings", {}, "'a' .. 'b'", STR("ab"), {}},
      {55, "ConcatStringAndInteger", {}, "'a' .. 1", STR("a1"), {}},
      {56, "ConcatStringAndReal_SixDecimals", {}, "'a' .. 1.5", STR("a1.500000"), {}},
      {57, "ConcatArithmeticResult_IsDouble", {}, "'n=' .. (1 + 2)", STR("n=3.000000"), {}},
      {58, "ConcatEnum_IsDouble", {}, "'abc' .. RED", STR("abc1.000000"), {}},
      // Canopy decision 2 (4.10: empty value).
      {59, "ConcatTwoNumbers_IsRunError", {}, "1 .. 2", R("Operation not permitted"), {}},
      {60, "ConcatWithoutSpaces", {}, "A:='65'; B:='66'; A..B", STR("6566"),
       {A("A", STR("65")), A("B", STR("66"))}},
      {61, "PlusOnStrings_Concatenates", {}, "'a' + 'b'", STR("ab"), {}},
      {62, "PlusStringNumber_IsRunError", {}, "'a' + 1", R("Operation not permitted"), {}},
      {63, "MinusOnStrings_IsRunError", {}, "'a' - 'b'", R("Operation not permitted"), {}},
      {64, "TruePlusOne_IsTwo", {}, "true + 1", DBL(2), {}},
      {65, "AndBindsTighterThanOr", {}, "6 | 3 & 5", DBL(7), {}},
      {66, "Xor", {}, "5 ^ 3", DBL(6), {}},
      {67, "BitwiseOnFraction_IsRunError", {}, "5.5 & 1",
       R("Binary operators are not allowed if one of the operands is not an integer"), {}},
      {68, "BitwiseOnIntegralDouble_Works", {}, "4.0 & 1", DBL(0), {}},
      {69, "BitwiseOnNegative_Works", {}, "-1 & 255", DBL(255), {}},
      {70, "ComplementZero", {}, "~0", DBL(-1), {}},
      {71, "ComplementTruncatesTowardZero", {}, "~5.7", DBL(-6), {}},
      {72, "ComplementOutOfRange_IsRunError", {}, "~9.3e18",
       R("Number out of range for bitwise operation"), {}},
      {73, "NegateString_IsRunError", {}, "-'a'", R("Invalid operator for std::string"), {}},
      {74, "NotTwo_IsFalse", {}, "!2", DBL(0), {}},
      {75, "DoubleNotZero_IsFalse", {}, "!!0", DBL(0), {}},
      {76, "DoubleMinus_IsTwoUnaryMinuses", {}, "--1", DBL(1), {}},
      {77, "LogicOnIntegerTwo_IsRunError", {}, "2 && 1",
       R("Logic operators are not allowed if one of the operands is not castable to bool"), {}},
      {78, "LogicOnDoubleTwo_IsTrue", {}, "2.0 && 1", DBL(1), {}},
      {79, "AndBindsTighterThanOrLogic", {}, "true && false || true", DBL(1), {}},
      {80, "LogicOnString_IsRunError", {}, "'a' && true", R("Operation not permitted"), {}},
      {81, "AndDoesNotShortCircuit", {}, "false && undefined_var",
       R("Variable not found: undefined_var"), {}},
      {82, "OrDoesNotShortCircuit", {}, "true || (y := 1)", DBL(1), {A("y", I64(1))}},
      {83, "ChainedLess", {}, "1 < 2 < 3", DBL(1), {}},
      {84, "ChainLessEqual_IsNotNested", {}, "1 < 2 == 1", DBL(0), {}},
      {85, "ChainGreaterEqual_IsNotNested", {}, "5 > 3 == 1", DBL(0), {}},
      {86, "ArithmeticBindsTighterThanComparison", {}, "1 + 2 == 3", DBL(1), {}},
      {87, "NotBindsTighterThanComparison", {}, "!1 == 0", DBL(1), {}},
      {88, "EqualWithinEpsilon", {}, "5 == 5.0000001", DBL(1), {}},
      {89, "EqualOutsideEpsilon", {}, "5 == 5.001", DBL(0), {}},
      {90, "EqualRoundingError", {}, "0.1 + 0.2 == 0.3", DBL(1), {}},
      {91, "StringLess", {}, "'hello' < 'world'", DBL(1), {}},
      {92, "PrefixStringIsSmaller", {}, "'ab' < 'abc'", DBL(1), {}},
      {93, "NumericStringEqualsNumber", {}, "'3' == 3", DBL(1), {}},
      {94, "NumberEqualsRealString", {}, "3 == '3.0'", DBL(1), {}},
      // Canopy decision 3 (4.10: plain std::runtime_error).
      {95, "NonNumericStringVsNumber_IsRunError", {}, "'abc' == 3",
       R("Any failed string to number conversion"), {}},
      {96, "FalseStringEqualsZero", {}, "'false' == 0", DBL(1), {}},
      {97, "EnumName_IsDouble", {}, "RED", DBL(1), {}},
      {98, "EnumEqualsEnumNameString", {}, "c := BLUE; c == 'BLUE'", DBL(1),
       {A("c", DBL(3))}},
      {99, "EnumNameStringEqualsEnum", {}, "c := 'RED'; c == RED", DBL(1),
       {A("c", STR("RED"))}},
      {100, "EnumShadowsEntryOnRead", {}, "RED := 7; RED", DBL(1), {A("RED", I64(7))}},
      {101, "TernaryTrue", {}, "true ? 1 : 2", I64(1), {}},
      {102, "TernaryNestsRight", {}, "false ? 1 : false ? 2 : 3", I64(3), {}},
      {103, "TernaryNestedElseNotTaken", {}, "1 ? 2 : 3 ? 4 : 5", I64(2), {}},
      {104, "TernaryNumericStringCondition", {}, "'1' ? 'y' : 'n'", STR("y"), {}},
      // Canopy decision 3 (4.10: plain std::runtime_error).
      {105, "TernaryNonNumericStringCondition_IsRunError", {}, "'abc' ? 1 : 2",
       R("Any failed string to number conversion"), {}},
      {106, "AssignTernary", {}, "x := true ? 'yes' : 'no'", STR("yes"), {A("x", STR("yes"))}},
      {107, "TernaryWithArithmetic", {}, "x := 10; x > 5 ? x * 2 : 0", DBL(20),
       {A("x", I64(10))}},
      {108, "AssignmentInParentheses_YieldsValue", {}, "(x := 3) + 1", DBL(4),
       {A("x", I64(3))}},
      {109, "AtPrefix_UsesRootBlackboard", {}, "@x := 5; @x", I64(5), {A("x", I64(5))}, true},
      {110, "CompareNeverWrittenEntry_IsRunError", {"u8:x"}, "x < 0",
       R("The left operand of the operator [<] is not initialized"), {A_EMPTY("x")}},
      {111, "AddAssignNeverWrittenEntry_IsRunError", {"u8:x"}, "x += 1",
       R("The left operand of the operator [+=] is not initialized"), {A_EMPTY("x")}},
      // Canopy decision 5 (4.10: i64 300 stored unchecked).
      {112, "OutOfRangeIntoTypedNeverWrittenEntry_IsRunError", {"u8:x"}, "x = 300",
       R(assignError("x", "unsigned char", kLong)), {A_EMPTY("x")}},
      {113, "NumericStringIntoTypedEntry_UsesConverter", {"u8:x"}, "x = '42'", I64(42, kU8),
       {A("x", I64(42, kU8))}},
      {114, "FractionIntoIntEntry_IsRunError", {"int:x=5"}, "x = 2.5",
       R(assignError("x", "int", "double")), {A("x", I64(5, kInt))}},
      {115, "IntegerIntoIntEntry_KeepsTag", {"int:x=5"}, "x = 7", I64(7, kInt),
       {A("x", I64(7, kInt))}},
      {116, "NonNumericStringIntoIntEntry_IsRunError", {"int:x=5"}, "x = 'abc'",
       R("Can't convert string [abc] to integer"), {A("x", I64(5, kInt))}},
      {117, "NumericStringIntoIntEntry_KeepsTag", {"int:x=5"}, "x = '9'", I64(9, kInt),
       {A("x", I64(9, kInt))}},
      {118, "BoolEntryInLogic", {"bool:b=true"}, "b && true", DBL(1), {A("b", I64(1, kBool))}},
      {119, "FalseIntoBoolEntry_KeepsTag", {"bool:b=true"}, "b = false", I64(0, kBool),
       {A("b", I64(0, kBool))}},
      {120, "IntegerIntoDoubleEntry_IsDouble", {"dbl:d=1.5"}, "d = 2", DBL(2),
       {A("d", DBL(2))}},
      {121, "NumberIntoTypedStringEntry_IsRunError", {"str:s=hello"}, "s = 3",
       R(assignError("s", "std::string", kLong)), {A("s", STR("hello"))}},
      {122, "StringEntryPlusNumber_IsRunError", {"str:s=42"}, "s + 1",
       R("Operation not permitted"), {A("s", STR("42"))}},
      {123, "StringEntryEqualsNumber", {"str:s=42"}, "s == 42", DBL(1), {A("s", STR("42"))}},
      {124, "SelfConcatAssignment", {}, "x := 'A'; x = x .. 'B'", STR("AB"),
       {A("x", STR("AB"))}},
      {125, "SemicolonInsideString", {}, "msg := 'a;b'; msg", STR("a;b"),
       {A("msg", STR("a;b"))}},
      // Canopy decision 3 (4.10: plain std::runtime_error).
      {126, "HugeIntegerInArithmetic_IsRunError", {}, "x := 9007199254740993; x + 0",
       R("Loss of precision when converting a large integer number to floating "
         "point:9007199254740993"),
       {A("x", I64(9007199254740993LL))}},
      {127, "CompoundAssignmentYieldsValue", {}, "a := 1; b := a += 1", I64(2),
       {A("a", I64(2)), A("b", I64(2))}},
      // Canopy decision 3 (4.10: plain std::runtime_error).
      {128, "NonNumericStringIntoDoubleEntry_IsRunError", {}, "x := 1.5; x = 'abc'",
       R("Any failed string to number conversion"), {A("x", DBL(1.5))}},
      {129, "EnumIntoStringEntry_IsRunError", {}, "x := 'abc'; x = RED",
       R(assignError("x", "std::string", "double")), {A("x", STR("abc"))}},
      {130, "DoubleAt_IsTwoStatements", {}, "@@x := 1", R("Variable not found: @"),
       {ABSENT("x")}},
      {131, "NumericPrefixStringEqualsNumber", {}, "'3abc' == 3", DBL(1), {}},
      {132, "ComparisonChainShortCircuits", {}, "1 > 2 > undefined", DBL(0), {}},
      // Canopy decision 4 (4.10: x left behind, empty).
      {133, "AssignUnknownName_DoesNotCreateEntry", {}, "x := undefined",
       R("Variable not found: undefined"), {ABSENT("x")}},
      {134, "AssignSelfOnNewName_DoesNotCreateEntry", {}, "x := x", R("Variable not found: x"),
       {ABSENT("x")}},
      // Canopy decisions 2 and 4.
      {135, "AssignConcatOfNumbers_DoesNotCreateEntry", {}, "x := 1 .. 2",
       R("Operation not permitted"), {ABSENT("x")}},
      // Canopy decision 1 (4.10: i64 0).
      {136, "HexOverflow_IsParseError", {}, "0xFFFFFFFFFFFFFFFF",
       P("Invalid token '0xFFFFFFFFFFFFFFFF' at position 0 (integer literal out of range)"), {}},
      {137, "DotInName_IsInvalid", {}, "a.b", P("Invalid token '.' at position 1"), {}},
      // Canopy decision 3 (4.10: plain std::runtime_error).
      {138, "AddAssignFractionToIntEntry_IsRunError", {"int:x=5"}, "x += 0.5",
       R("Invalid floating point to integer conversion"), {A("x", I64(5, kInt))}},
      {139, "DivideAssignExact_StaysInt64", {}, "x := 7; x /= 7", I64(1), {A("x", I64(1))}},
      {140, "AddAssignTrue_StaysInt64", {}, "x := 5; x += true", I64(6), {A("x", I64(6))}},
      {141, "NonNumericStringIntoTypedNeverWrittenEntry_IsRunError", {"u8:x"}, "x = 'abc'",
       R("Can't convert string [abc] to integer"), {A_EMPTY("x")}},
      {142, "NumberLessThanEnumNameString", {}, "1 < 'RED'", DBL(0), {}},
  };
}

/// Creates one "Before" entry: "int:x=5", "u8:x", "bool:b=true", "dbl:d=1.5", "str:s=hi".
void applyBefore(BT::Blackboard& bb, const std::string& spec) {
  const auto colon = spec.find(':');
  const auto equal = spec.find('=');
  const std::string type = spec.substr(0, colon);
  const std::string key = spec.substr(colon + 1, equal == std::string::npos
                                                      ? std::string::npos
                                                      : equal - colon - 1);
  const std::string value = equal == std::string::npos ? "" : spec.substr(equal + 1);
  if (type == "int") {
    bb.set<int>(key, std::stoi(value));
  } else if (type == "u8") {
    bb.createEntry(key, BT::TypeInfo::Create<uint8_t>());
  } else if (type == "bool") {
    bb.set<bool>(key, value == "true");
  } else if (type == "dbl") {
    bb.set<double>(key, std::stod(value));
  } else if (type == "str") {
    bb.set<std::string>(key, value);
  } else {
    FAIL() << "bad Before spec " << spec;
  }
}

std::string keyOf(const std::string& spec) {
  const auto colon = spec.find(':');
  const auto equal = spec.find('=');
  return spec.substr(colon + 1,
                     equal == std::string::npos ? std::string::npos : equal - colon - 1);
}

/// Checks kind, value and original type tag of `value` against `expected`.
void expectValue(const BT::Any& value, const Outcome& expected, const std::string& what) {
  SCOPED_TRACE(what);
  switch (expected.kind) {
    case Kind::EMPTY:
      EXPECT_TRUE(value.empty()) << "stored type " << BT::demangle(value.castedType());
      return;
    case Kind::I64:
      ASSERT_FALSE(value.empty());
      ASSERT_EQ(value.castedType(), typeid(int64_t))
          << "stored type " << BT::demangle(value.castedType());
      EXPECT_EQ(value.cast<int64_t>(), expected.i);
      break;
    case Kind::DBL:
      ASSERT_FALSE(value.empty());
      ASSERT_EQ(value.castedType(), typeid(double))
          << "stored type " << BT::demangle(value.castedType());
      if (std::isinf(expected.d)) {
        EXPECT_EQ(value.cast<double>(), expected.d);
      } else {
        EXPECT_DOUBLE_EQ(value.cast<double>(), expected.d);
      }
      break;
    case Kind::STR:
      ASSERT_TRUE(value.isString()) << "stored type " << BT::demangle(value.castedType());
      EXPECT_EQ(value.cast<std::string>(), expected.s);
      break;
    default:
      FAIL() << "not a value outcome";
  }
  EXPECT_EQ(value.type(), expected.tag) << "original type tag " << BT::demangle(value.type())
                                        << ", expected " << BT::demangle(expected.tag);
}

BT::EnumsTablePtr colorEnums() {
  return std::make_shared<BT::EnumsTable>(BT::EnumsTable{{"RED", 1}, {"BLUE", 3}, {"GREEN", 5}});
}

void PrintTo(const Row& row, std::ostream* os) { *os << "row " << row.id << ": " << row.script; }

class ScriptConformance : public ::testing::TestWithParam<Row> {};

TEST_P(ScriptConformance, MatchesSpecTableRow_WhenRunOnFreshBlackboard) {
  const Row& row = GetParam();
  SCOPED_TRACE("row " + std::to_string(row.id) + ": " + row.script);

  auto root = BT::Blackboard::create();
  auto bb = row.in_child_blackboard ? BT::Blackboard::create(root) : root;
  for (const char* spec : row.before) {
    applyBefore(*bb, spec);
  }
  BT::Ast::Environment env{bb, colorEnums()};

  // Parse only.
  const BT::Result valid = BT::ValidateScript(row.script);
  if (row.result.kind == Kind::PARSE_ERROR) {
    ASSERT_FALSE(valid) << "ValidateScript accepted the script";
    EXPECT_EQ(valid.error(), row.result.s);
    const auto parsed = BT::ParseScript(row.script);
    ASSERT_FALSE(parsed) << "ParseScript accepted the script";
    EXPECT_EQ(parsed.error(), row.result.s);
  } else {
    EXPECT_TRUE(valid) << "ValidateScript rejected: " << valid.error();
  }

  // Parse and run: never throws, errors come back as text.
  BT::Expected<BT::Any> result;
  try {
    result = BT::ParseScriptAndExecute(env, row.script);
  } catch (const std::exception& err) {
    FAIL() << "ParseScriptAndExecute threw " << BT::demangle(typeid(err)) << ": " << err.what();
  }

  switch (row.result.kind) {
    case Kind::PARSE_ERROR:
      ASSERT_FALSE(result);
      EXPECT_EQ(result.error(), row.result.s);
      break;
    case Kind::RUN_ERROR:
      ASSERT_FALSE(result) << "script succeeded";
      EXPECT_EQ(result.error(), "Error in script [" + row.script + "]\n" + row.result.s);
      break;
    default:
      ASSERT_TRUE(result) << "script failed: " << result.error();
      expectValue(result.value(), row.result, "script result");
  }

  // The blackboard afterwards: the listed entries, and nothing else.
  BT::Blackboard& owner = row.in_child_blackboard ? *root : *bb;
  std::set<std::string> expected_keys;
  for (const char* spec : row.before) {
    expected_keys.insert(keyOf(spec));
  }
  for (const After& after : row.after) {
    if (after.absent) {
      expected_keys.erase(after.key);
      EXPECT_EQ(owner.getEntry(after.key), nullptr) << "entry " << after.key << " exists";
      continue;
    }
    expected_keys.insert(after.key);
    const auto entry = owner.getEntry(after.key);
    ASSERT_NE(entry, nullptr) << "entry " << after.key << " missing";
    expectValue(entry->value, after.value, "entry " + after.key);
  }
  std::set<std::string> actual_keys;
  for (const auto& key : owner.getKeys()) {
    actual_keys.insert(std::string(key));
  }
  EXPECT_EQ(actual_keys, expected_keys);
  if (row.in_child_blackboard) {
    EXPECT_TRUE(bb->getKeys().empty()) << "the child blackboard got an entry";
  }
}

// Every run-time error is a BT::RuntimeError thrown by the compiled closure,
// with the "Error in script [...]" prefix (Canopy decision 3).
class ScriptConformanceRunError : public ::testing::TestWithParam<Row> {};

TEST_P(ScriptConformanceRunError, CompiledScriptThrowsRuntimeError_WhenRowIsRunError) {
  const Row& row = GetParam();
  SCOPED_TRACE("row " + std::to_string(row.id) + ": " + row.script);
  auto root = BT::Blackboard::create();
  auto bb = row.in_child_blackboard ? BT::Blackboard::create(root) : root;
  for (const char* spec : row.before) {
    applyBefore(*bb, spec);
  }
  BT::Ast::Environment env{bb, colorEnums()};
  auto function = BT::ParseScript(row.script);
  ASSERT_TRUE(function) << function.error();
  try {
    function.value()(env);
    ADD_FAILURE() << "the script did not throw";
  } catch (const BT::RuntimeError& err) {
    EXPECT_EQ(std::string(err.what()),
              "Error in script [" + row.script + "]\n" + row.result.s);
  } catch (const std::exception& err) {
    ADD_FAILURE() << "threw " << BT::demangle(typeid(err)) << " instead of BT::RuntimeError: "
                  << err.what();
  }
}

std::string rowName(const ::testing::TestParamInfo<Row>& info) {
  std::string number = std::to_string(info.param.id);
  number.insert(0, 3 - std::min<size_t>(3, number.size()), '0');
  return "Row" + number + "_" + info.param.name;
}

std::vector<Row> runErrorRows() {
  std::vector<Row> rows;
  for (const Row& row : conformanceRows()) {
    if (row.result.kind == Kind::RUN_ERROR) {
      rows.push_back(row);
    }
  }
  return rows;
}

INSTANTIATE_TEST_SUITE_P(Spec10Table, ScriptConformance,
                         ::testing::ValuesIn(conformanceRows()), rowName);
INSTANTIATE_TEST_SUITE_P(Spec10Table, ScriptConformanceRunError,
                         ::testing::ValuesIn(runErrorRows()), rowName);

TEST(ScriptConformanceTable, HasEveryRow_WhenCounted) {
  std::set<int> ids;
  for (const Row& row : conformanceRows()) {
    ids.insert(row.id);
  }
  EXPECT_EQ(ids.size(), 142u);
  EXPECT_EQ(*ids.begin(), 1);
  EXPECT_EQ(*ids.rbegin(), 142);
}

}  // namespace
