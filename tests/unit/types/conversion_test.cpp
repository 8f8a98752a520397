// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// String conversion (spec 04 §4.2, §4.3; 02 §1), TypeInfo / PortInfo (04 §1.1)
// and the port declaration helpers (04 §1).
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <sstream>
#include <string>
#include <typeindex>
#include <vector>

#include "behaviortree_cpp/basic_types.h"
#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/decorators/loop_node.h"

namespace {

using BT::convertFromString;
using BT::NodeStatus;
using BT::NodeType;
using BT::PortDirection;

struct Point {
  int x = 0;
  int y = 0;
};

enum class Mode { OFF, ON };

template <typename T>
std::string runtimeErrorOf(BT::StringView text) {
  try {
    (void)convertFromString<T>(text);
  } catch (const BT::RuntimeError& e) {
    return e.what();
  }
  return "<no RuntimeError>";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

//---------------------------------------------------------------- integers

TEST(ConvertFromString, ParsesInt64_WhenDecimal) {
  EXPECT_EQ(convertFromString<int64_t>("0"), 0);
  EXPECT_EQ(convertFromString<int64_t>("-9223372036854775808"), INT64_MIN);
  EXPECT_EQ(convertFromString<int64_t>("9223372036854775807"), INT64_MAX);
  EXPECT_EQ(convertFromString<long long>("-17"), -17);
  EXPECT_EQ(convertFromString<long>("17"), 17);
}

TEST(ConvertFromString, IgnoresTrailingText_WhenIntegerPrefixValid) {
  EXPECT_EQ(convertFromString<int64_t>("12abc"), 12);
  EXPECT_EQ(convertFromString<int>("7 apples"), 7);
}

TEST(ConvertFromString, ThrowsRuntimeError_WhenIntegerInvalid) {
  EXPECT_TRUE(
      contains(runtimeErrorOf<int64_t>("abc"), "Can't convert string [abc] to integer"))
      << runtimeErrorOf<int64_t>("abc");
  EXPECT_THROW((void)convertFromString<int64_t>(""), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<int64_t>("+5"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<int64_t>(" 5"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<int>("x1"), BT::RuntimeError);
}

TEST(ConvertFromString, ThrowsRuntimeError_WhenInt64Overflows) {
  EXPECT_THROW((void)convertFromString<int64_t>("9223372036854775808"), BT::RuntimeError);
}

TEST(ConvertFromString, ParsesUint64_WhenNonNegative) {
  EXPECT_EQ(convertFromString<uint64_t>("18446744073709551615"), UINT64_MAX);
  EXPECT_EQ(convertFromString<unsigned long long>("5"), 5u);
  EXPECT_EQ(convertFromString<unsigned long>("6"), 6u);
  EXPECT_THROW((void)convertFromString<uint64_t>("-1"), BT::RuntimeError);
}

TEST(ConvertFromString, ChecksRange_WhenNarrowIntegers) {
  EXPECT_EQ(convertFromString<int8_t>("-128"), -128);
  EXPECT_EQ(convertFromString<uint8_t>("255"), 255);
  EXPECT_EQ(convertFromString<int16_t>("-32768"), -32768);
  EXPECT_EQ(convertFromString<uint16_t>("65535"), 65535);
  EXPECT_EQ(convertFromString<int32_t>("-2147483648"), INT32_MIN);
  EXPECT_EQ(convertFromString<uint32_t>("4294967295"), UINT32_MAX);
  EXPECT_EQ(convertFromString<signed char>("5"), 5);
  EXPECT_EQ(convertFromString<unsigned char>("6"), 6);
  EXPECT_EQ(convertFromString<short>("-7"), -7);
  EXPECT_EQ(convertFromString<unsigned short>("8"), 8);
  EXPECT_EQ(convertFromString<unsigned>("9"), 9u);

  const std::string msg = runtimeErrorOf<uint8_t>("256");
  EXPECT_TRUE(contains(msg, "Value out of bound when converting [256] to integer"))
      << msg;
  EXPECT_THROW((void)convertFromString<int8_t>("128"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<int8_t>("-129"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<int16_t>("32768"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<uint16_t>("-1"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<int32_t>("2147483648"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<uint32_t>("4294967296"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<unsigned>("-1"), BT::RuntimeError);
}

//---------------------------------------------------------------- floating point

TEST(ConvertFromString, ParsesDouble_WhenGeneralFormat) {
  EXPECT_DOUBLE_EQ(convertFromString<double>("3.25"), 3.25);
  EXPECT_DOUBLE_EQ(convertFromString<double>("-0.5"), -0.5);
  EXPECT_DOUBLE_EQ(convertFromString<double>("1e3"), 1000.0);
  EXPECT_DOUBLE_EQ(convertFromString<double>("42"), 42.0);
  EXPECT_DOUBLE_EQ(convertFromString<double>("2.5E-1"), 0.25);
}

TEST(ConvertFromString, IgnoresTrailingText_WhenDoublePrefixValid) {
  EXPECT_DOUBLE_EQ(convertFromString<double>("3.14abc"), 3.14);
  EXPECT_DOUBLE_EQ(convertFromString<double>("1.5;2"), 1.5);
}

TEST(ConvertFromString, ThrowsRuntimeError_WhenDoubleInvalid) {
  const std::string msg = runtimeErrorOf<double>("abc");
  EXPECT_TRUE(contains(msg, "Can't convert string [abc] to double")) << msg;
  EXPECT_THROW((void)convertFromString<double>(""), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<double>("+1.0"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<double>(" 1.0"), BT::RuntimeError);
}

TEST(ConvertFromString, IsLocaleIndependent_WhenDouble) {
  // '.' is always the separator; "1,5" parses only its prefix.
  EXPECT_DOUBLE_EQ(convertFromString<double>("1,5"), 1.0);
}

TEST(ConvertFromString, ParsesFloat_AndNamesFloatInError) {
  EXPECT_FLOAT_EQ(convertFromString<float>("1.25"), 1.25f);
  const std::string msg = runtimeErrorOf<float>("nope");
  EXPECT_TRUE(contains(msg, "Can't convert string [nope] to float")) << msg;
  EXPECT_THROW((void)convertFromString<float>("+2"), BT::RuntimeError);
}

//---------------------------------------------------------------- bool, strings

TEST(ConvertFromString, ParsesBool_WhenOneOfEightSpellings) {
  for (const char* t : {"1", "true", "TRUE", "True"}) {
    EXPECT_TRUE(convertFromString<bool>(t)) << t;
  }
  for (const char* f : {"0", "false", "FALSE", "False"}) {
    EXPECT_FALSE(convertFromString<bool>(f)) << f;
  }
}

TEST(ConvertFromString, ThrowsRuntimeError_WhenBoolSpellingUnknown) {
  const std::string msg = runtimeErrorOf<bool>("yes");
  EXPECT_TRUE(contains(msg, "convertFromString(): invalid bool conversion")) << msg;
  for (const char* bad : {"", "2", "tRUE", "true ", " false", "on"}) {
    EXPECT_THROW((void)convertFromString<bool>(bad), BT::RuntimeError)
        << "[" << bad << "]";
  }
}

TEST(ConvertFromString, CopiesText_WhenString) {
  EXPECT_EQ(convertFromString<std::string>("hello world"), "hello world");
  EXPECT_EQ(convertFromString<std::string>(""), "");
  EXPECT_EQ(convertFromString<std::string>(" padded "), " padded ");
}

//---------------------------------------------------------------- enums of the library

TEST(ConvertFromString, ParsesNodeStatus_WhenUpperCaseName) {
  EXPECT_EQ(convertFromString<NodeStatus>("IDLE"), NodeStatus::IDLE);
  EXPECT_EQ(convertFromString<NodeStatus>("RUNNING"), NodeStatus::RUNNING);
  EXPECT_EQ(convertFromString<NodeStatus>("SUCCESS"), NodeStatus::SUCCESS);
  EXPECT_EQ(convertFromString<NodeStatus>("FAILURE"), NodeStatus::FAILURE);
  EXPECT_EQ(convertFromString<NodeStatus>("SKIPPED"), NodeStatus::SKIPPED);
}

TEST(ConvertFromString, ThrowsRuntimeError_WhenNodeStatusUnknown) {
  const std::string msg = runtimeErrorOf<NodeStatus>("success");
  EXPECT_TRUE(contains(msg, "Cannot convert this to NodeStatus: success")) << msg;
  EXPECT_THROW((void)convertFromString<NodeStatus>("2"), BT::RuntimeError);
}

TEST(ConvertFromString, ParsesNodeType_AndReturnsUndefinedOtherwise) {
  EXPECT_EQ(convertFromString<NodeType>("Action"), NodeType::ACTION);
  EXPECT_EQ(convertFromString<NodeType>("Condition"), NodeType::CONDITION);
  EXPECT_EQ(convertFromString<NodeType>("Control"), NodeType::CONTROL);
  EXPECT_EQ(convertFromString<NodeType>("Decorator"), NodeType::DECORATOR);
  EXPECT_EQ(convertFromString<NodeType>("SubTree"), NodeType::SUBTREE);
  EXPECT_NO_THROW(
      EXPECT_EQ(convertFromString<NodeType>("Sequence"), NodeType::UNDEFINED));
  EXPECT_EQ(convertFromString<NodeType>("action"), NodeType::UNDEFINED);
}

TEST(ConvertFromString, ParsesPortDirection_WhenEitherSpelling) {
  EXPECT_EQ(convertFromString<PortDirection>("Input"), PortDirection::INPUT);
  EXPECT_EQ(convertFromString<PortDirection>("INPUT"), PortDirection::INPUT);
  EXPECT_EQ(convertFromString<PortDirection>("Output"), PortDirection::OUTPUT);
  EXPECT_EQ(convertFromString<PortDirection>("OUTPUT"), PortDirection::OUTPUT);
  EXPECT_EQ(convertFromString<PortDirection>("InOut"), PortDirection::INOUT);
  EXPECT_EQ(convertFromString<PortDirection>("INOUT"), PortDirection::INOUT);
  const std::string msg = runtimeErrorOf<PortDirection>("input");
  EXPECT_TRUE(contains(msg, "Cannot convert this to PortDirection")) << msg;
}

//---------------------------------------------------------------- vectors

TEST(ConvertFromString, SplitsOnSemicolon_WhenVectorOfNumbers) {
  EXPECT_EQ(convertFromString<std::vector<int>>("1;2;3"), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(convertFromString<std::vector<int>>("-4"), (std::vector<int>{-4}));
  EXPECT_EQ(convertFromString<std::vector<int>>("1;2;"), (std::vector<int>{1, 2}));
  EXPECT_EQ(convertFromString<std::vector<double>>("1.5;-2;3e1"),
            (std::vector<double>{1.5, -2.0, 30.0}));
  EXPECT_TRUE(convertFromString<std::vector<int>>("").empty());
}

TEST(ConvertFromString, ThrowsRuntimeError_WhenVectorElementInvalid) {
  EXPECT_THROW((void)convertFromString<std::vector<int>>("1;x;3"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<std::vector<int>>("1;;3"), BT::RuntimeError);
  EXPECT_THROW((void)convertFromString<std::vector<double>>("1.0;abc"), BT::RuntimeError);
}

TEST(ConvertFromString, SplitsOnSemicolon_WhenVectorOfBoolsOrStrings) {
  EXPECT_EQ(convertFromString<std::vector<bool>>("true;0;False;1"),
            (std::vector<bool>{true, false, false, true}));
  EXPECT_THROW((void)convertFromString<std::vector<bool>>("true;maybe"),
               BT::RuntimeError);
  EXPECT_EQ(convertFromString<std::vector<std::string>>("a;;b c"),
            (std::vector<std::string>{"a", "", "b c"}));
}

TEST(ConvertFromString, ParsesJsonArray_WhenVectorTextStartsWithJson) {
  EXPECT_EQ(convertFromString<std::vector<int>>("json:[1,2,3]"),
            (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(convertFromString<std::vector<double>>("json:[1.5,2.5]"),
            (std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(convertFromString<std::vector<std::string>>(R"(json:["a","b;c"])"),
            (std::vector<std::string>{"a", "b;c"}));
  EXPECT_EQ(convertFromString<std::vector<bool>>("json:[true,false]"),
            (std::vector<bool>{true, false}));
}

// "json:" with nothing after it is JSON text that does not parse, not a
// one-element list holding "json:".
TEST(ConvertFromString, Throws_WhenVectorTextIsAnEmptyJsonPrefix) {
  try {
    const auto parsed = convertFromString<std::vector<std::string>>("json:");
    FAIL() << "parsed into " << parsed.size() << " elements";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("json:"), std::string::npos) << error.what();
  }
  EXPECT_THROW((void)convertFromString<std::vector<int>>("json:"), std::exception);
}

TEST(ConvertFromString, SplitsOnSemicolon_WhenSharedQueue) {
  auto ints = convertFromString<BT::SharedQueue<int>>("1;2;3");
  ASSERT_NE(ints, nullptr);
  EXPECT_EQ(*ints, (std::deque<int>{1, 2, 3}));
  auto doubles = convertFromString<BT::SharedQueue<double>>("0.5;1");
  ASSERT_NE(doubles, nullptr);
  EXPECT_EQ(*doubles, (std::deque<double>{0.5, 1.0}));
  auto bools = convertFromString<BT::SharedQueue<bool>>("true;0");
  ASSERT_NE(bools, nullptr);
  EXPECT_EQ(*bools, (std::deque<bool>{true, false}));
  auto strings = convertFromString<BT::SharedQueue<std::string>>("a;b c");
  ASSERT_NE(strings, nullptr);
  EXPECT_EQ(*strings, (std::deque<std::string>{"a", "b c"}));
  EXPECT_THROW((void)convertFromString<BT::SharedQueue<int>>("1;x"), BT::RuntimeError);
}

TEST(ConvertFromString, ThrowsLogicError_WhenNoSpecialisation) {
  try {
    (void)convertFromString<Point>("1;2");
    FAIL() << "expected LogicError";
  } catch (const BT::LogicError& e) {
    EXPECT_TRUE(contains(e.what(),
                         "You didn't implement the template specialization of "
                         "convertFromString for this type"))
        << e.what();
  }
}

//---------------------------------------------------------------- splitString

TEST(SplitString, KeepsInnerEmptyParts_AndDropsTrailingDelimiter) {
  auto parts = BT::splitString("a;;b;", ';');
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0], "a");
  EXPECT_EQ(parts[1], "");
  EXPECT_EQ(parts[2], "b");
}

TEST(SplitString, ReturnsEmptyVector_WhenEmptyText) {
  EXPECT_TRUE(BT::splitString("", ';').empty());
}

TEST(SplitString, DoesNotTrim_AndUsesGivenDelimiter) {
  auto parts = BT::splitString(" a , b ", ',');
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0], " a ");
  EXPECT_EQ(parts[1], " b ");
  auto single = BT::splitString("abc", ';');
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0], "abc");
  auto leading = BT::splitString(";x", ';');
  ASSERT_EQ(leading.size(), 2u);
  EXPECT_EQ(leading[0], "");
}

//---------------------------------------------------------------- toStr

TEST(ToStr, WithAnExplicitTemplateArgument_ReachesTheLibraryTypesForms) {
  // 4.x's specialisations; here the generic template ran ("json:2", "1").
  EXPECT_EQ(BT::toStr<NodeStatus>(NodeStatus::SUCCESS), "SUCCESS");
  EXPECT_EQ(BT::toStr<BT::NodeType>(BT::NodeType::ACTION), "Action");
  EXPECT_EQ(BT::toStr<BT::PortDirection>(BT::PortDirection::INOUT),
            BT::toStr(BT::PortDirection::INOUT));  // "InOut", not a json: text
  EXPECT_EQ(BT::toStr<bool>(true), "true");
  EXPECT_EQ(BT::toStr<bool>(false), "false");
  EXPECT_EQ(BT::toStr<int>(-4), "-4");
  EXPECT_EQ(BT::toStr<float>(0.1f), BT::toStr(0.1f));
  EXPECT_EQ(BT::toStr<double>(0.25), "0.250000");
}

TEST(ToStr, PrintsFloatingPointAsStdToString_AndPortDefaultsInTheShortestForm) {
  // 04 §4.3: arithmetic -> std::to_string, as 4.x prints it (a program
  // comparing its text sees "2.500000"); a port's default keeps every digit
  // in its shortest text (04 §1 Note).
  EXPECT_EQ(BT::toStr(2.5f), "2.500000");
  EXPECT_EQ(BT::toStr(0.123456789), "0.123457");
  EXPECT_EQ(BT::toStr(2.5), BT::Any(2.5).cast<std::string>());
  const BT::PortInfo port =
      BT::InputPort<double>("tolerance", 0.123456789, "").second;
  EXPECT_EQ(port.defaultValueString(), "0.123456789");
  EXPECT_EQ(BT::InputPort<float>("f", 0.1f, "").second.defaultValueString(), "0.1");
  EXPECT_EQ(BT::InputPort<double>("small", 0.0001, "").second.defaultValueString(), "1e-04");
}

TEST(ToStr, PrintsNamesOfLibraryEnums) {
  EXPECT_EQ(BT::toStr(NodeStatus::IDLE), "IDLE");
  EXPECT_EQ(BT::toStr(NodeStatus::RUNNING), "RUNNING");
  EXPECT_EQ(BT::toStr(NodeStatus::SUCCESS), "SUCCESS");
  EXPECT_EQ(BT::toStr(NodeStatus::FAILURE), "FAILURE");
  EXPECT_EQ(BT::toStr(NodeStatus::SKIPPED), "SKIPPED");
  EXPECT_EQ(BT::toStr(NodeType::ACTION), "Action");
  EXPECT_EQ(BT::toStr(NodeType::CONDITION), "Condition");
  EXPECT_EQ(BT::toStr(NodeType::CONTROL), "Control");
  EXPECT_EQ(BT::toStr(NodeType::DECORATOR), "Decorator");
  EXPECT_EQ(BT::toStr(NodeType::SUBTREE), "SubTree");
  EXPECT_EQ(BT::toStr(NodeType::UNDEFINED), "Undefined");
  EXPECT_EQ(BT::toStr(PortDirection::INPUT), "Input");
  EXPECT_EQ(BT::toStr(PortDirection::OUTPUT), "Output");
  EXPECT_EQ(BT::toStr(PortDirection::INOUT), "InOut");
}

TEST(ToStr, WrapsStatusInAnsiColour_WhenColored) {
  EXPECT_EQ(BT::toStr(NodeStatus::SUCCESS, true), "\x1b[32mSUCCESS\x1b[0m");
  EXPECT_EQ(BT::toStr(NodeStatus::FAILURE, true), "\x1b[31mFAILURE\x1b[0m");
  EXPECT_EQ(BT::toStr(NodeStatus::RUNNING, true), "\x1b[33mRUNNING\x1b[0m");
  EXPECT_EQ(BT::toStr(NodeStatus::SKIPPED, true), "\x1b[34mSKIPPED\x1b[0m");
  EXPECT_EQ(BT::toStr(NodeStatus::IDLE, true), "\x1b[36mIDLE\x1b[0m");
  EXPECT_EQ(BT::toStr(NodeStatus::SUCCESS, false), "SUCCESS");
}

TEST(ToStr, StreamsPlainNames) {
  std::ostringstream os;
  os << NodeStatus::FAILURE << "|" << NodeType::DECORATOR << "|" << PortDirection::INOUT;
  EXPECT_EQ(os.str(), "FAILURE|Decorator|InOut");
}

TEST(ToStr, PrintsBoolsNumbersAndStrings) {
  EXPECT_EQ(BT::toStr(true), "true");
  EXPECT_EQ(BT::toStr(false), "false");
  EXPECT_EQ(BT::toStr(42), "42");
  EXPECT_EQ(BT::toStr(-7L), "-7");
  EXPECT_EQ(BT::toStr(uint64_t(18446744073709551615ULL)), "18446744073709551615");
  EXPECT_EQ(BT::toStr(std::string("text")), "text");
  EXPECT_EQ(BT::toStr("literal"), "literal");
  EXPECT_EQ(BT::toStr(BT::StringView("view")), "view");
}

TEST(ToStr, APortDefaultsTextRoundTrips_WhenDouble) {
  for (double v : {0.5, 1.0, -2.25, 0.123456789, 1e-10, 12345678.901, 0.1}) {
    const std::string text = BT::InputPort<double>("d", v, "").second.defaultValueString();
    EXPECT_DOUBLE_EQ(convertFromString<double>(text), v) << text;
    EXPECT_EQ(convertFromString<double>(text), v) << text;
  }
}

TEST(ToStr, ThrowsLogicError_WhenTypeUnknown) {
  try {
    (void)BT::toStr(Point{1, 2});
    FAIL() << "expected LogicError";
  } catch (const BT::LogicError& e) {
    EXPECT_TRUE(contains(e.what(), "Function BT::toStr<T>() not specialized for type ["))
        << e.what();
  }
}

TEST(ToStr, RoundTripsLibraryEnums) {
  for (auto s : {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS,
                 NodeStatus::FAILURE, NodeStatus::SKIPPED}) {
    EXPECT_EQ(convertFromString<NodeStatus>(BT::toStr(s)), s);
  }
  for (auto d : {PortDirection::INPUT, PortDirection::OUTPUT, PortDirection::INOUT}) {
    EXPECT_EQ(convertFromString<PortDirection>(BT::toStr(d)), d);
  }
}

TEST(NodeStatusHelpers, ClassifyActiveAndCompleted) {
  EXPECT_FALSE(BT::isStatusActive(NodeStatus::IDLE));
  EXPECT_TRUE(BT::isStatusActive(NodeStatus::RUNNING));
  EXPECT_TRUE(BT::isStatusActive(NodeStatus::SUCCESS));
  EXPECT_TRUE(BT::isStatusActive(NodeStatus::FAILURE));
  EXPECT_FALSE(BT::isStatusActive(NodeStatus::SKIPPED));
  EXPECT_FALSE(BT::isStatusCompleted(NodeStatus::RUNNING));
  EXPECT_TRUE(BT::isStatusCompleted(NodeStatus::SUCCESS));
  EXPECT_TRUE(BT::isStatusCompleted(NodeStatus::FAILURE));
  EXPECT_FALSE(BT::isStatusCompleted(NodeStatus::SKIPPED));
  EXPECT_EQ(static_cast<int>(NodeStatus::SKIPPED), 4);
  EXPECT_EQ(static_cast<int>(NodeStatus::FAILURE), 3);
}

//---------------------------------------------------------------- TypeInfo

TEST(TypeInfo, IsAnyTypeAllowed_WhenDefaultConstructed) {
  BT::TypeInfo info;
  EXPECT_EQ(info.type(), std::type_index(typeid(BT::AnyTypeAllowed)));
  EXPECT_EQ(info.typeName(), "AnyTypeAllowed");
  EXPECT_FALSE(info.isStronglyTyped());
  EXPECT_FALSE(static_cast<bool>(info.converter()));
  EXPECT_TRUE(info.parseString("42").empty());
}

TEST(TypeInfo, IsStronglyTyped_ExceptForAnyTypeAllowedAndAny) {
  EXPECT_TRUE(BT::TypeInfo::Create<int>().isStronglyTyped());
  EXPECT_TRUE(BT::TypeInfo::Create<std::string>().isStronglyTyped());
  EXPECT_TRUE(BT::TypeInfo::Create<Point>().isStronglyTyped());
  EXPECT_FALSE(BT::TypeInfo::Create<BT::AnyTypeAllowed>().isStronglyTyped());
  EXPECT_FALSE(BT::TypeInfo::Create<BT::Any>().isStronglyTyped());
}

TEST(TypeInfo, ParsesWithConverter_WhenTypeHasConvertFromString) {
  auto info = BT::TypeInfo::Create<int>();
  EXPECT_EQ(info.type(), std::type_index(typeid(int)));
  EXPECT_EQ(info.typeName(), "int");
  ASSERT_TRUE(static_cast<bool>(info.converter()));
  BT::Any parsed = info.parseString("42");
  EXPECT_EQ(parsed.type(), std::type_index(typeid(int)));
  EXPECT_EQ(parsed.cast<int>(), 42);
  EXPECT_THROW((void)info.parseString(std::string("x")), BT::RuntimeError);
}

TEST(TypeInfo, ReturnsString_WhenStringLikeType) {
  auto info = BT::TypeInfo::Create<std::string>();
  EXPECT_EQ(info.typeName(), "std::string");
  BT::Any parsed = info.parseString("abc");
  EXPECT_TRUE(parsed.isString());
  EXPECT_EQ(parsed.cast<std::string>(), "abc");
}

TEST(TypeInfo, HasNoConverter_WhenEnumOrAny) {
  EXPECT_FALSE(static_cast<bool>(BT::TypeInfo::Create<Mode>().converter()));
  EXPECT_TRUE(BT::TypeInfo::Create<Mode>().parseString("ON").empty());
  EXPECT_FALSE(static_cast<bool>(BT::TypeInfo::Create<BT::AnyTypeAllowed>().converter()));
}

TEST(TypeInfo, NamesCommonTypesLikeGcc) {
  EXPECT_EQ(BT::TypeInfo::Create<double>().typeName(), "double");
  EXPECT_EQ(BT::TypeInfo::Create<unsigned int>().typeName(), "unsigned int");
  EXPECT_EQ(BT::TypeInfo::Create<NodeStatus>().typeName(), "BT::NodeStatus");
  EXPECT_EQ(BT::TypeInfo::Create<std::vector<int>>().typeName(),
            "std::vector<int, std::allocator<int> >");
}

//---------------------------------------------------------------- PortInfo and helpers

TEST(PortInfo, DefaultsToInOutWithoutDefaultOrDescription) {
  BT::PortInfo info;
  EXPECT_EQ(info.direction(), PortDirection::INOUT);
  EXPECT_TRUE(info.description().empty());
  EXPECT_TRUE(info.defaultValue().empty());
  EXPECT_TRUE(info.defaultValueString().empty());
  EXPECT_FALSE(info.isStronglyTyped());
}

TEST(PortInfo, StoresDescriptionAndDefault_WhenSet) {
  BT::PortInfo info(PortDirection::INPUT);
  info.setDescription("about");
  info.setDefaultValue(7);
  EXPECT_EQ(info.description(), "about");
  EXPECT_EQ(info.defaultValue().cast<int>(), 7);
  EXPECT_EQ(info.defaultValueString(), "7");
  info.setDefaultValue(Point{1, 2});
  EXPECT_FALSE(info.defaultValue().empty());
  EXPECT_TRUE(info.defaultValueString().empty());
}

TEST(PortHelpers, DeclareDirectionAndType) {
  auto in = BT::InputPort<int>("in");
  auto out = BT::OutputPort<double>("out", "where to write");
  auto io = BT::BidirectionalPort<std::string>("io");
  auto any = BT::InputPort("any");
  auto generic = BT::CreatePort<bool>(PortDirection::OUTPUT, "flag", "a flag");

  EXPECT_EQ(in.first, "in");
  EXPECT_EQ(in.second.direction(), PortDirection::INPUT);
  EXPECT_EQ(in.second.type(), std::type_index(typeid(int)));
  EXPECT_EQ(out.second.direction(), PortDirection::OUTPUT);
  EXPECT_EQ(out.second.description(), "where to write");
  EXPECT_TRUE(out.second.defaultValue().empty());
  EXPECT_EQ(io.second.direction(), PortDirection::INOUT);
  EXPECT_EQ(io.second.type(), std::type_index(typeid(std::string)));
  EXPECT_EQ(any.second.type(), std::type_index(typeid(BT::AnyTypeAllowed)));
  EXPECT_EQ(any.second.typeName(), "BT::AnyTypeAllowed");
  EXPECT_FALSE(any.second.isStronglyTyped());
  EXPECT_EQ(generic.second.direction(), PortDirection::OUTPUT);
  EXPECT_EQ(generic.second.description(), "a flag");
}

TEST(PortHelpers, TreatsSecondArgumentAsDescription_WhenTwoArguments) {
  auto port = BT::InputPort<int>("a", "text");
  EXPECT_EQ(port.second.description(), "text");
  EXPECT_TRUE(port.second.defaultValue().empty());
  EXPECT_TRUE(port.second.defaultValueString().empty());
}

TEST(PortHelpers, StoresDefault_WhenThreeArguments) {
  auto n = BT::InputPort<int>("n", 42, "the answer");
  EXPECT_EQ(n.second.defaultValue().cast<int>(), 42);
  EXPECT_EQ(n.second.defaultValue().type(), std::type_index(typeid(int)));
  EXPECT_EQ(n.second.defaultValueString(), "42");
  EXPECT_EQ(n.second.description(), "the answer");

  auto s = BT::InputPort<std::string>("s", "hello", "");
  EXPECT_EQ(s.second.defaultValueString(), "hello");
  EXPECT_EQ(s.second.defaultValue().cast<std::string>(), "hello");

  auto b = BT::BidirectionalPort<bool>("b", true, "");
  EXPECT_EQ(b.second.direction(), PortDirection::INOUT);
  EXPECT_EQ(b.second.defaultValueString(), "true");

  auto st = BT::InputPort<NodeStatus>("st", NodeStatus::FAILURE, "");
  EXPECT_EQ(st.second.defaultValueString(), "FAILURE");
}

TEST(PortHelpers, StoresPointerText_WhenDefaultIsBlackboardKey) {
  auto p = BT::InputPort<Point>("p", "{target}", "read from target");
  EXPECT_EQ(p.second.defaultValueString(), "{target}");
  EXPECT_EQ(p.second.defaultValue().cast<std::string>(), "{target}");
  auto same = BT::InputPort<int>("x", "{=}", "");
  EXPECT_EQ(same.second.defaultValueString(), "{=}");
}

TEST(PortHelpers, StoresValueWithEmptyText_WhenDefaultNotPrintable) {
  auto p = BT::InputPort<Point>("p", Point{1, 2}, "");
  ASSERT_FALSE(p.second.defaultValue().empty());
  EXPECT_EQ(p.second.defaultValue().cast<Point>().y, 2);
  EXPECT_TRUE(p.second.defaultValueString().empty());
}

TEST(PortHelpers, KeepsDoubleDefaultReadable) {
  auto d = BT::InputPort<double>("d", 0.123456789, "");
  EXPECT_DOUBLE_EQ(d.second.defaultValue().cast<double>(), 0.123456789);
  EXPECT_EQ(convertFromString<double>(d.second.defaultValueString()), 0.123456789);
}

TEST(PortHelpers, AcceptsPointerDefault_WhenOutputPort) {
  auto out = BT::OutputPort<int>("result", "{result}", "where");
  EXPECT_EQ(out.second.direction(), PortDirection::OUTPUT);
  EXPECT_EQ(out.second.defaultValueString(), "{result}");
  EXPECT_EQ(out.second.description(), "where");
  EXPECT_NO_THROW((void)BT::OutputPort<int>("eq", "{=}", ""));
}

TEST(PortHelpers, ThrowsLogicError_WhenOutputDefaultNotPointer) {
  for (const char* bad : {"result", "{result", "result}", "{}", ""}) {
    try {
      (void)BT::OutputPort<int>("result", bad, "desc");
      ADD_FAILURE() << "expected LogicError for [" << bad << "]";
    } catch (const BT::LogicError& e) {
      EXPECT_TRUE(contains(e.what(),
                           "Output port can only refer to blackboard entries, i.e. "
                           "use the syntax '{port_name}'"))
          << e.what();
    }
  }
}

TEST(PortHelpers, ThrowsRuntimeError_WhenPortNameInvalid) {
  for (const char* bad :
       {"",          "1abc",       "_private",   "name",   "ID",         "_autoremap",
        "_skipIf",   "_failureIf", "_successIf", "_while", "_onSuccess", "_onFailure",
        "_onHalted", "_post",      "has space",  "a.b",    "a/b",        "a:b",
        "a<b",       "a&b",        "a\"b"}) {
    try {
      (void)BT::InputPort<int>(bad);
      ADD_FAILURE() << "expected RuntimeError for [" << bad << "]";
    } catch (const BT::RuntimeError& e) {
      EXPECT_TRUE(contains(e.what(),
                           "The name of a port must not be `name` or `ID` and must "
                           "start with an alphabetic character. Underscore is "
                           "reserved."))
          << e.what();
    }
  }
  EXPECT_THROW((void)BT::OutputPort<int>("9lives"), BT::RuntimeError);
  EXPECT_THROW((void)BT::BidirectionalPort<int>("name"), BT::RuntimeError);
  EXPECT_THROW((void)BT::InputPort<int>("ID", 3, ""), BT::RuntimeError);
}

TEST(PortHelpers, AcceptsValidPortNames) {
  for (const char* good : {"a", "abc", "a_b", "A1", "camelCase", "x_"}) {
    EXPECT_NO_THROW((void)BT::InputPort<int>(good)) << good;
    EXPECT_TRUE(BT::IsAllowedPortName(good)) << good;
  }
}

TEST(PortNames, ClassifiesReservedAndForbidden) {
  EXPECT_TRUE(BT::IsReservedAttribute("name"));
  EXPECT_TRUE(BT::IsReservedAttribute("ID"));
  EXPECT_TRUE(BT::IsReservedAttribute("_autoremap"));
  EXPECT_TRUE(BT::IsReservedAttribute("_while"));
  EXPECT_TRUE(BT::IsReservedAttribute("_post"));
  EXPECT_FALSE(BT::IsReservedAttribute("value"));
  EXPECT_FALSE(BT::IsAllowedPortName("name"));
  EXPECT_FALSE(BT::IsAllowedPortName("_x"));
  EXPECT_FALSE(BT::IsAllowedPortName(""));
  EXPECT_EQ(BT::findForbiddenChar("abc"), '\0');
  EXPECT_EQ(BT::findForbiddenChar("a b"), ' ');
  EXPECT_EQ(BT::findForbiddenChar("a.b/c"), '.');
  EXPECT_EQ(BT::findForbiddenChar("x\ty"), '\t');
  EXPECT_EQ(BT::findForbiddenChar("caf\xc3\xa9"), '\0');  // UTF-8 allowed
}

}  // namespace

TEST(ToStr, ALongDoublePortDefaultCompilesAndKeepsItsShortestText) {
  // 4.x builds InputPort<long double>; the shortest-text default must too.
  EXPECT_EQ(BT::InputPort<long double>("x", 1.5L, "").second.defaultValueString(), "1.5");
}
