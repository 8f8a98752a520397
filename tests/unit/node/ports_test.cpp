// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Ports: getInput / setOutput on resolved ports (literals converted once,
// entries resolved through remapping) and on nodes built by hand.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/json_export.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

struct Point3 {
  int x = 0;
  int y = 0;
  int z = 0;
};

int g_point_conversions = 0;

enum class Gear { PARK = 0, FIRST = 1, SECOND = 2 };

// Printed as "json:{...}" (it has a JSON converter), read back only as "x;y"
// by its convertFromString: a port's default text it cannot read.
struct Point2 {
  int x = 0;
  int y = 0;
};
BT_JSON_CONVERTER(Point2, p) {
  add_field("x", &p.x);
  add_field("y", &p.y);
}

}  // namespace

namespace BT {
template <>
Point3 convertFromString<Point3>(StringView str) {
  g_point_conversions++;
  const auto parts = splitString(str, ';');
  if (parts.size() != 3) {
    throw RuntimeError("a Point3 is 'x;y;z'");
  }
  return {convertFromString<int>(parts[0]), convertFromString<int>(parts[1]),
          convertFromString<int>(parts[2])};
}
template <>
Point2 convertFromString<Point2>(StringView str) {
  const auto parts = splitString(str, ';');
  if (parts.size() != 2) {
    throw RuntimeError("a Point2 is 'x;y'");
  }
  return {convertFromString<int>(parts[0]), convertFromString<int>(parts[1])};
}
}  // namespace BT

namespace {

// Reads each declared port on every tick and keeps what it read.
class Reader : public BT::SyncActionNode {
 public:
  Reader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("number"),
            BT::InputPort<double>("real", 2.5, "a real with a default"),
            BT::InputPort<std::string>("text"),
            BT::InputPort<Point3>("point"),
            BT::InputPort<std::vector<int>>("list"),
            BT::InputPort<Gear>("gear"),
            BT::InputPort("untyped")};
  }
  NodeStatus tick() override {
    number = getInput<int>("number");
    real = getInput<double>("real");
    text = getInput<std::string>("text");
    point = getInput<Point3>("point");
    list = getInput<std::vector<int>>("list");
    gear = getInput<Gear>("gear");
    untyped_as_int = getInput<int>("untyped");
    return NodeStatus::SUCCESS;
  }
  BT::Expected<int> number = 0;
  BT::Expected<double> real = 0.0;
  BT::Expected<std::string> text;
  BT::Expected<Point3> point;
  BT::Expected<std::vector<int>> list;
  BT::Expected<Gear> gear = Gear::PARK;
  BT::Expected<int> untyped_as_int = 0;
};

class Writer : public BT::SyncActionNode {
 public:
  Writer(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::OutputPort<int>("out_int"), BT::OutputPort<std::string>("out_text"),
            BT::BidirectionalPort<int>("counter")};
  }
  NodeStatus tick() override {
    last_int_write = setOutput("out_int", value);
    static_cast<void>(setOutput("out_text", std::string(40, 'x')));
    int counter = 0;
    if (getInput("counter", counter)) {
      static_cast<void>(setOutput("counter", counter + 1));
    }
    return NodeStatus::SUCCESS;
  }
  int value = 7;
  BT::Result last_int_write;
};

// One literal port per arithmetic width. Literals are converted once; a read
// takes the inline path when the converted value is a plain number
// (INT64/DOUBLE) and the conversion code otherwise (uint64_t, bool).
class NumberReader : public BT::SyncActionNode {
 public:
  NumberReader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<uint64_t>("u64"), BT::InputPort<int8_t>("i8"),
            BT::InputPort<unsigned>("u32"), BT::InputPort<float>("f32"),
            BT::InputPort<double>("f64"),   BT::InputPort<bool>("flag"),
            BT::InputPort<int64_t>("i64")};
  }
  NodeStatus tick() override {
    u64 = getInput<uint64_t>("u64");
    i8 = getInput<int8_t>("i8");
    u32 = getInput<unsigned>("u32");
    f32 = getInput<float>("f32");
    f64 = getInput<double>("f64");
    flag = getInput<bool>("flag");
    i64 = getInput<int64_t>("i64");
    return NodeStatus::SUCCESS;
  }
  BT::Expected<uint64_t> u64 = 0;
  BT::Expected<int8_t> i8 = 0;
  BT::Expected<unsigned> u32 = 0u;
  BT::Expected<float> f32 = 0.0f;
  BT::Expected<double> f64 = 0.0;
  BT::Expected<bool> flag = false;
  BT::Expected<int64_t> i64 = 0;
};

BT::BehaviorTreeFactory makeFactory() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Reader>("Reader");
  factory.registerNodeType<Writer>("Writer");
  factory.registerNodeType<NumberReader>("NumberReader");
  factory.registerScriptingEnums<Gear>();
  return factory;
}

}  // namespace

TEST(Ports, Literals_AreConvertedToTheDeclaredType) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<Reader name="r" number="42" text="hello" point="1;2;3" list="4;5;6" gear="SECOND"/>)"));
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  tree.tickOnce();
  ASSERT_TRUE(reader->number) << reader->number.error();
  EXPECT_EQ(*reader->number, 42);
  ASSERT_TRUE(reader->real) << reader->real.error();
  EXPECT_DOUBLE_EQ(*reader->real, 2.5);  // the default
  EXPECT_EQ(*reader->text, "hello");
  ASSERT_TRUE(reader->point) << reader->point.error();
  EXPECT_EQ(reader->point->z, 3);
  EXPECT_EQ(*reader->list, (std::vector<int>{4, 5, 6}));
  ASSERT_TRUE(reader->gear) << reader->gear.error();
  EXPECT_EQ(*reader->gear, Gear::SECOND);
}

// An enum port given a number its underlying type (int) cannot hold is an
// error; it was cut to its low bits (4294967298 read as SECOND).
TEST(Ports, EnumLiteral_OutsideTheUnderlyingType_IsAnError) {
  auto factory = makeFactory();
  std::string message;
  try {
    auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" gear="4294967298"/>)"));
    auto* reader = canopy_test::findNode<Reader>(tree, "r");
    tree.tickOnce();
    ASSERT_FALSE(reader->gear) << "read as " << static_cast<int>(*reader->gear);
    message = reader->gear.error();
  } catch (const std::exception& error) {
    message = error.what();
  }
  EXPECT_NE(message.find("4294967298 is outside the range of its underlying type"),
            std::string::npos)
      << message;
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" gear="-2"/>)"));
  tree.tickOnce();
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  ASSERT_TRUE(reader->gear) << reader->gear.error();
  EXPECT_EQ(static_cast<int>(*reader->gear), -2);
}

// An enum port given a name no registered enumerator has (a typo in the XML)
// says so, naming the text and the enum; it gave the "you didn't implement
// the template specialization" text of a missing converter, with a line on
// stderr.
TEST(Ports, EnumLiteral_ThatNamesNoEnumerator_SaysSo) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" gear="PURPLE"/>)"));
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  std::string message;
  testing::internal::CaptureStderr();
  try {
    tree.tickOnce();
    ASSERT_FALSE(reader->gear) << "read as " << static_cast<int>(*reader->gear);
    message = reader->gear.error();
  } catch (const std::exception& error) {
    message = error.what();
  }
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(
      message.find("Can't convert string [PURPLE] to enum [(anonymous namespace)::Gear]: "
                   "it is not an enumerator registered"),
      std::string::npos)
      << message;
  EXPECT_EQ(printed, "");
}

namespace {
class FlagReader : public BT::SyncActionNode {
 public:
  FlagReader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<bool>("off", "false", "text default"),
            BT::InputPort<bool>("zero", "0", "text default"),
            BT::InputPort<bool>("on", std::string("true"), "text default"),
            BT::InputPort<bool>("value", true, "value default")};
  }
  NodeStatus tick() override {
    off = getInput<bool>("off");
    zero = getInput<bool>("zero");
    on = getInput<bool>("on");
    value = getInput<bool>("value");
    return NodeStatus::SUCCESS;
  }
  BT::Expected<bool> off = true, zero = true, on = false, value = false;
};
}  // namespace

// A bool port's default given as text is read as text: "false" was the
// pointer the literal decays to, converted to bool (true), as in 4.10.
TEST(Ports, ABoolPortsTextDefault_IsReadAsText) {
  const BT::PortsList ports = FlagReader::providedPorts();
  EXPECT_EQ(ports.at("off").defaultValueString(), "false");
  EXPECT_EQ(ports.at("zero").defaultValueString(), "0");
  EXPECT_EQ(ports.at("value").defaultValueString(), "true");
  // A null pointer is no text: false, as before (a string built from it is
  // undefined behaviour).
  EXPECT_EQ(BT::InputPort<bool>("null", nullptr, "").second.defaultValueString(),
            "false");
  const char* no_text = nullptr;
  EXPECT_EQ(BT::InputPort<bool>("null_text", no_text, "").second.defaultValueString(),
            "false");
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<FlagReader>("FlagReader");
  auto tree = factory.createTreeFromText(mainTree(R"(<FlagReader name="f"/>)"));
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  auto* reader = canopy_test::findNode<FlagReader>(tree, "f");
  ASSERT_TRUE(reader->off) << reader->off.error();
  EXPECT_FALSE(*reader->off);
  ASSERT_TRUE(reader->zero) << reader->zero.error();
  EXPECT_FALSE(*reader->zero);
  ASSERT_TRUE(reader->on) << reader->on.error();
  EXPECT_TRUE(*reader->on);
  ASSERT_TRUE(reader->value) << reader->value.error();
  EXPECT_TRUE(*reader->value);
}

namespace {
// Makes its NodeConfig in its constructor (4.x code reads config().uid or
// config().blackboard there), then edits its own port maps when ticked.
class EditsItsPorts : public BT::SyncActionNode {
 public:
  EditsItsPorts(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {
    (void)this->config().uid;
  }
  static BT::PortsList providedPorts() {
    return {BT::InputPort<std::string>("text"), BT::InputPort<int>("number")};
  }
  NodeStatus tick() override {
    config().input_ports["text"] = std::string(200, 'Z');  // frees the old text
    config().input_ports.erase("number");                  // frees "{...}"
    text = getInput<std::string>("text").value();
    const auto read = getInput<int>("number");
    if (!read) {
      throw BT::RuntimeError(read.error());
    }
    number = *read;
    return NodeStatus::SUCCESS;
  }
  std::string text;
  int number = 0;
};
}  // namespace

// The slots of a node that had made its NodeConfig viewed the maps' strings:
// an edit of the maps left them dangling (ASan: use after free). The slots
// keep copies, and the ports read as built (docs/compat.md).
TEST(Ports, ANodeEditingItsPortMapsAfterTheBuild_ReadsThePortsAsBuilt) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<EditsItsPorts>("EditsItsPorts");
  auto blackboard = BT::Blackboard::create();
  blackboard->set("a_key_longer_than_the_short_string_buffer", 4);
  const std::string literal = "a literal longer than the short-string buffer of std::string";
  auto tree = factory.createTreeFromText(
      mainTree("<EditsItsPorts name=\"e\" text=\"" + literal +
               "\" number=\"{a_key_longer_than_the_short_string_buffer}\"/>"),
      blackboard);
  auto* node = canopy_test::findNode<EditsItsPorts>(tree, "e");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node->text, literal);
  EXPECT_EQ(node->number, 4);
  // The entry re-created: the slot is resolved again, from the maps as they
  // are now, which no longer have the port.
  blackboard->unset("a_key_longer_than_the_short_string_buffer");
  blackboard->set("a_key_longer_than_the_short_string_buffer", 5);
  std::string message;
  try {
    tree.tickOnce();
  } catch (const std::exception& error) {
    message = error.what();
  }
  EXPECT_NE(message.find("contain the key: [number]"), std::string::npos) << message;
}

// A 64-bit unsigned enum takes a literal's int64 as its bits, as Any and
// scripts do (a mask's ~0ull is stored as -1): "-1" is ALL, not an error.
TEST(Ports, EnumLiteralOfA64BitUnsignedEnum_FollowsAnysRule) {
  enum class Mask : uint64_t { NONE = 0, ALL = ~uint64_t(0) };
  BT::BehaviorTreeFactory factory;
  Mask literal = Mask::NONE;
  Mask scripted = Mask::NONE;
  factory.registerSimpleAction(
      "ReadMask",
      [&](BT::TreeNode& node) {
        literal = node.getInput<Mask>("literal").value();
        scripted = node.getInput<Mask>("scripted").value();
        return NodeStatus::SUCCESS;
      },
      {BT::InputPort<Mask>("literal"), BT::InputPort<Mask>("scripted")});
  auto tree = factory.createTreeFromText(mainTree(
      R"(<Sequence><Script code="m := -1"/>)"
      R"(<ReadMask literal="-1" scripted="{m}"/></Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(literal, Mask::ALL);
  EXPECT_EQ(scripted, Mask::ALL);
}

TEST(Ports, NumericLiteralsOfEveryWidth_ReadBackExactlyOnEveryTick) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<NumberReader name="n" u64="18446744073709551615" i8="-128" u32="4000000000")"
      R"( f32="0.1" f64="1e300" flag="true" i64="-9223372036854775808"/>)"));
  auto* reader = canopy_test::findNode<NumberReader>(tree, "n");
  for (int tick = 0; tick < 3; tick++) {  // the first read and the cached ones
    tree.tickOnce();
    ASSERT_TRUE(reader->u64) << reader->u64.error();
    EXPECT_EQ(*reader->u64, UINT64_MAX);
    ASSERT_TRUE(reader->i8) << reader->i8.error();
    EXPECT_EQ(*reader->i8, -128);
    ASSERT_TRUE(reader->u32) << reader->u32.error();
    EXPECT_EQ(*reader->u32, 4000000000u);
    ASSERT_TRUE(reader->f32) << reader->f32.error();
    EXPECT_EQ(*reader->f32, 0.1f);
    ASSERT_TRUE(reader->f64) << reader->f64.error();
    EXPECT_EQ(*reader->f64, 1e300);
    ASSERT_TRUE(reader->flag) << reader->flag.error();
    EXPECT_TRUE(*reader->flag);
    ASSERT_TRUE(reader->i64) << reader->i64.error();
    EXPECT_EQ(*reader->i64, INT64_MIN);
  }
}

TEST(Ports, MissingInputReadAsAny_IsAnError) {
  // A BT::Any can be built from anything, the error object included: the
  // result must still hold the error, not an Any wrapping it.
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r"/>)"));
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  const BT::Expected<BT::Any> missing = reader->getInput<BT::Any>("number");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("[number]"), std::string::npos) << missing.error();
}

TEST(Ports, ExpectedOfAnAssignedAnError_HoldsTheError) {
  BT::Expected<BT::Any> any_value = BT::Any(3);
  any_value = nonstd::make_unexpected(std::string("broken"));  // an rvalue
  ASSERT_FALSE(any_value);
  EXPECT_EQ(any_value.error(), "broken");
  const auto error = nonstd::make_unexpected(std::string("still broken"));
  any_value = error;  // an lvalue
  ASSERT_FALSE(any_value);
  EXPECT_EQ(any_value.error(), "still broken");
  any_value = BT::Any(4);
  ASSERT_TRUE(any_value);
  EXPECT_EQ(any_value->cast<int>(), 4);
}

TEST(Ports, SameType_ComparesTypesNotJustTypeInfoAddresses) {
  EXPECT_TRUE(BT::detail::sameType(std::type_index(typeid(int)), typeid(int)));
  EXPECT_FALSE(BT::detail::sameType(std::type_index(typeid(int)), typeid(long)));
  EXPECT_FALSE(BT::detail::sameType(std::type_index(typeid(float)), typeid(double)));
  EXPECT_TRUE(
      BT::detail::sameType(std::type_index(typeid(std::string)), typeid(std::string)));
}

TEST(Ports, UserTypeLiteral_IsConvertedOnceNotOnEveryTick) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" point="1;2;3"/>)"));
  const int after_creation = g_point_conversions;
  for (int i = 0; i < 5; i++) {
    tree.tickOnce();
  }
  EXPECT_EQ(g_point_conversions, after_creation);
  EXPECT_EQ(canopy_test::findNode<Reader>(tree, "r")->point->y, 2);
}

TEST(Ports, StringEntryReadAsUserType_IsParsedAgainOnlyWhenItsTextChanges) {
  auto factory = makeFactory();
  // An entry that holds text (a std::string written before the tree, as a
  // SubTree's literal port is): a Point3 port reads it by converting it.
  auto bb = BT::Blackboard::create();
  bb->set("p", std::string("1;2;3"));
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" point="{p}"/>)"), bb);
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  const int before = g_point_conversions;
  for (int i = 0; i < 5; i++) {
    tree.tickOnce();
  }
  EXPECT_EQ(g_point_conversions, before + 1);
  EXPECT_EQ(reader->point->z, 3);
  // A new text (written, or changed in place through a locked pointer
  // without a new sequence id) is parsed again.
  bb->set("p", std::string("4;5;6"));
  tree.tickOnce();
  EXPECT_EQ(reader->point->x, 4);
  {
    auto locked = bb->getAnyLocked("p");
    *locked.get() = BT::Any(std::string("7;8;9"));
  }
  tree.tickOnce();
  EXPECT_EQ(reader->point->y, 8);
  EXPECT_EQ(g_point_conversions, before + 3);
  // A text that cannot be parsed is an error on every read, and the last
  // good conversion is not returned for it.
  bb->set("p", std::string("1;2"));
  tree.tickOnce();
  tree.tickOnce();
  ASSERT_FALSE(reader->point);
  EXPECT_NE(reader->point.error().find("a Point3 is 'x;y;z'"), std::string::npos)
      << reader->point.error();
  bb->set("p", std::string("7;8;9"));
  tree.tickOnce();
  EXPECT_EQ(reader->point->y, 8);
}

namespace {
struct Tally {
  int count = 0;
};
class TallyBumper : public BT::SyncActionNode {
 public:
  TallyBumper(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<std::shared_ptr<Tally>>("tally")};
  }
  NodeStatus tick() override {
    auto tally = getInput<std::shared_ptr<Tally>>("tally");
    if (!tally) {
      return NodeStatus::FAILURE;
    }
    seen = ++(*tally)->count;
    return NodeStatus::SUCCESS;
  }
  int seen = 0;
};
}  // namespace
namespace BT {
template <>
std::shared_ptr<::Tally> convertFromString<std::shared_ptr<::Tally>>(StringView str) {
  auto tally = std::make_shared<::Tally>();
  tally->count = convertFromString<int>(str);
  return tally;
}
}  // namespace BT

// A pointer parsed from text is not kept: every read gets a fresh object,
// as in 4.x, so what a node does to it is not seen by the next read.
TEST(Ports, StringEntryReadAsASharedPointer_IsParsedOnEveryRead) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<TallyBumper>("TallyBumper");
  auto bb = BT::Blackboard::create();
  bb->set("t", std::string("10"));
  auto tree =
      factory.createTreeFromText(mainTree(R"(<TallyBumper name="b" tally="{t}"/>)"), bb);
  auto* bumper = canopy_test::findNode<TallyBumper>(tree, "b");
  for (int i = 0; i < 3; i++) {
    ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(bumper->seen, 11);
  }
}

// The same for a literal (`tally="10"`): it was converted once when the tree
// was built and that object handed to every read, so a node's change to it
// was seen by the next tick (11, 12, 13).
TEST(Ports, LiteralReadAsASharedPointer_IsParsedOnEveryRead) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<TallyBumper>("TallyBumper");
  auto tree =
      factory.createTreeFromText(mainTree(R"(<TallyBumper name="b" tally="10"/>)"));
  auto* bumper = canopy_test::findNode<TallyBumper>(tree, "b");
  for (int i = 0; i < 3; i++) {
    ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(bumper->seen, 11);
  }
  auto first = bumper->getInput<std::shared_ptr<Tally>>("tally");
  auto second = bumper->getInput<std::shared_ptr<Tally>>("tally");
  ASSERT_TRUE(first && second);
  EXPECT_NE(first->get(), second->get());
}

TEST(Ports, StringEntryReadAsTwoTypes_GivesEachItsOwnConversion) {
  auto factory = makeFactory();
  auto bb = BT::Blackboard::create();
  bb->set("n", std::string("42"));
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" untyped="{n}"/>)"), bb);
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  tree.tickOnce();
  EXPECT_EQ(*reader->untyped_as_int, 42);
  BT::Expected<double> as_double = reader->getInput<double>("untyped");
  ASSERT_TRUE(as_double) << as_double.error();
  EXPECT_EQ(*as_double, 42.0);
  tree.tickOnce();
  EXPECT_EQ(*reader->untyped_as_int, 42);
  tree.rootBlackboard()->set("n", std::string("43"));
  tree.tickOnce();
  EXPECT_EQ(*reader->untyped_as_int, 43);
}

TEST(Ports, MissingInput_IsAnErrorWhenRead_NotAtCreation) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r"/>)"));
  EXPECT_TRUE(factory.creationWarnings().empty());
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  tree.tickOnce();
  ASSERT_FALSE(reader->number);
  EXPECT_NE(reader->number.error().find("nor the manifest or the XML contain the key: [number]"),
            std::string::npos)
      << reader->number.error();
}

TEST(Ports, BlackboardPointer_ReadsTheCurrentValueEveryTick) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" number="{n}"/>)"));
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  // tick 1: the entry exists (created by the port) but was never written
  tree.tickOnce();
  ASSERT_FALSE(reader->number);
  EXPECT_NE(reader->number.error().find("remapped to [n]"), std::string::npos);
  // tick 2: written in between
  tree.rootBlackboard()->set("n", 5);
  tree.tickOnce();
  EXPECT_EQ(*reader->number, 5);
  // tick 3: a text value is parsed for the int port
  tree.rootBlackboard()->set("n", std::string("17"));
  tree.tickOnce();
  EXPECT_EQ(*reader->number, 17);
}

TEST(Ports, UnsetEntry_IsLookedUpAgain) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" number="{n}"/>)"));
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  auto bb = tree.rootBlackboard();
  bb->set("n", 1);
  tree.tickOnce();
  EXPECT_EQ(*reader->number, 1);
  bb->unset("n");
  tree.tickOnce();
  EXPECT_FALSE(reader->number);
  bb->set("n", 2);  // a new entry object: the port must find it
  tree.tickOnce();
  EXPECT_EQ(*reader->number, 2);
}

namespace {

// A user type whose copy and copy assignment throw while `armed`.
struct Fragile {
  static inline bool armed = false;
  int value = 1;
  Fragile() = default;
  Fragile(const Fragile& other) : value(other.value) {
    if (armed) {
      throw std::runtime_error("Fragile copy refused");
    }
  }
  Fragile& operator=(const Fragile& other) {
    if (armed) {
      throw std::runtime_error("Fragile assignment refused");
    }
    value = other.value;
    return *this;
  }
};

}  // namespace

namespace BT {
template <>
Fragile convertFromString<Fragile>(StringView text) {
  Fragile parsed;
  parsed.value = convertFromString<int>(text);
  return parsed;
}
}  // namespace BT

namespace {

class FragileReader : public BT::SyncActionNode {
 public:
  FragileReader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<Fragile>("in"), BT::InputPort<Fragile>("literal")};
  }
  NodeStatus tick() override {
    as_expected = getInput<Fragile>("in");
    Fragile out;
    into_out = getInput("in", out);
    stamped = getInputStamped("in", out);
    literal = getInput("literal", out);
    return NodeStatus::SUCCESS;
  }
  BT::Expected<Fragile> as_expected;
  BT::Result into_out;
  BT::Expected<BT::Timestamp> stamped;
  BT::Result literal;
};

}  // namespace

// 04 §3: an exception thrown while a blackboard entry is read (here the user
// type's copy) is getInput's error, not an exception out of the node's tick;
// so is one thrown by the copy of a literal's value (prefixed as its parse).
TEST(Ports, EntryWhoseValueThrowsWhenCopied_IsAnErrorOfGetInput) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<FragileReader>("FragileReader");
  auto tree = factory.createTreeFromText(
      mainTree(R"(<FragileReader name="r" in="{f}" literal="7"/>)"));
  auto* reader = canopy_test::findNode<FragileReader>(tree, "r");
  tree.rootBlackboard()->set("f", Fragile{});
  tree.tickOnce();
  EXPECT_TRUE(reader->as_expected && reader->into_out && reader->stamped &&
              reader->literal);

  Fragile::armed = true;
  BT::NodeStatus status = BT::NodeStatus::IDLE;
  EXPECT_NO_THROW(status = tree.tickOnce());
  Fragile::armed = false;
  EXPECT_EQ(status, BT::NodeStatus::SUCCESS);
  ASSERT_FALSE(reader->into_out);
  EXPECT_EQ(reader->into_out.error(), "Fragile assignment refused");
  ASSERT_FALSE(reader->stamped);
  EXPECT_EQ(reader->stamped.error(), "Fragile assignment refused");
  ASSERT_FALSE(reader->as_expected);
  EXPECT_EQ(reader->as_expected.error(), "Fragile assignment refused");
  ASSERT_FALSE(reader->literal);
  EXPECT_EQ(reader->literal.error(), "getInput(): Fragile assignment refused");
}

namespace {
struct Opaque {
  int value = 3;
};

// Reads its port, whose default is of a type no number converts from, as an int.
class OpaqueDefaultReader : public BT::SyncActionNode {
 public:
  OpaqueDefaultReader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<Opaque>("in", Opaque{}, "a default of a user type")};
  }
  NodeStatus tick() override {
    try {
      static_cast<void>(getInput<int>("in"));
      threw = false;
    } catch (const std::exception&) {
      threw = true;
    }
    return NodeStatus::SUCCESS;
  }
  bool threw = false;
};
}  // namespace

// 04 §3 step 1: a default of another type read as a type it cannot be cast
// to throws out of getInput, as the general path's cast does (the resolved
// port of a node the factory built returned an error).
TEST(Ports, DefaultOfAnotherTypeThatCannotBeCast_Throws) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<OpaqueDefaultReader>("OpaqueDefaultReader");
  auto tree = factory.createTreeFromText(mainTree(R"(<OpaqueDefaultReader name="r"/>)"));
  auto* reader = canopy_test::findNode<OpaqueDefaultReader>(tree, "r");
  tree.tickOnce();
  EXPECT_TRUE(reader->threw);
}

TEST(Ports, SetOutput_WritesTheEntryAndBumpsTheSequence) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Writer name="w" out_int="{i}" out_text="{s}" counter="{c}"/>)"));
  auto bb = tree.rootBlackboard();
  bb->set("c", 10);
  tree.tickOnce();
  EXPECT_EQ(bb->get<int>("i"), 7);
  EXPECT_EQ(bb->get<std::string>("s"), std::string(40, 'x'));
  EXPECT_EQ(bb->get<int>("c"), 11);
  const auto first = bb->getStamped<int>("i");
  tree.tickOnce();
  const auto second = bb->getStamped<int>("i");
  ASSERT_TRUE(first && second);
  EXPECT_EQ(second->stamp.seq, first->stamp.seq + 1);
  EXPECT_EQ(bb->get<int>("c"), 12);
}

TEST(Ports, SetOutputOnALiteralPort_ReturnsAnError) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Writer name="w" out_int="5"/>)"));
  tree.tickOnce();
  auto* writer = canopy_test::findNode<Writer>(tree, "w");
  ASSERT_FALSE(writer->last_int_write);
  EXPECT_NE(writer->last_int_write.error().find("setOutput requires a blackboard pointer"),
            std::string::npos);
}

TEST(Ports, SetOutputOfAnIncompatibleValue_ThrowsAtTheWrite) {
  auto factory = makeFactory();
  factory.registerSimpleAction(
      "WriteReal", [](BT::TreeNode& node) {
        static_cast<void>(node.setOutput("out", 2.5));  // 2.5 cannot be stored in an int entry
        return NodeStatus::SUCCESS;
      },
      {BT::OutputPort<int>("out")});
  auto tree = factory.createTreeFromText(mainTree(R"(<WriteReal out="{i}"/>)"));
  try {
    tree.tickOnce();
    FAIL() << "expected an exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_NE(err.originalMessage().find("once declared, the type of a port shall not change"),
              std::string::npos)
        << err.what();
  }
}

TEST(Ports, EntryOfAnotherType_FailsAtCreation) {
  auto factory = makeFactory();
  auto bb = BT::Blackboard::create();
  bb->set("i", 1.5);  // a double entry cannot be connected to an int port
  EXPECT_THROW(
      static_cast<void>(factory.createTreeFromText(mainTree(R"(<Writer out_int="{i}"/>)"), bb)),
      BT::RuntimeError);
}

TEST(Ports, SubtreeRemapping_ResolvesToTheOuterEntry) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="L1" a="{x}"/>)",
      R"(<BehaviorTree ID="L1"><SubTree ID="L2" b="{a}"/></BehaviorTree>
         <BehaviorTree ID="L2"><Writer name="w" out_int="{b}"/></BehaviorTree>)"));
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard()->get<int>("x"), 7);
  EXPECT_FALSE(tree.subtrees[1]->blackboard->getEntry("a") == nullptr);  // through remapping
}

TEST(Ports, NodeBuiltByHand_UsesTheGeneralPath) {
  BT::NodeConfig config;
  config.blackboard = BT::Blackboard::create();
  config.input_ports["number"] = "{=}";
  config.input_ports["text"] = "literal";
  Reader reader("manual", config);
  config.blackboard->set("number", 3);
  reader.executeTick();
  EXPECT_EQ(*reader.number, 3);
  EXPECT_EQ(*reader.text, "literal");
  // no manifest: a port absent from the config is an error
  ASSERT_FALSE(reader.real);
  EXPECT_NE(reader.real.error().find("manifest is nullptr"), std::string::npos);
}

TEST(Ports, EqualsSign_IsThePortsOwnEntryOnBothPaths) {
  // A node built by hand reads "=" as the entry named like the port (it read
  // the text "=" there), as an XML-built one does.
  BT::NodeConfig config;
  config.blackboard = BT::Blackboard::create();
  config.input_ports["text"] = "=";
  config.input_ports["number"] = " = ";
  Reader reader("manual", config);
  config.blackboard->set("text", std::string("from the entry"));
  config.blackboard->set("number", 11);
  reader.executeTick();
  ASSERT_TRUE(reader.text) << reader.text.error();
  EXPECT_EQ(*reader.text, "from the entry");
  ASSERT_TRUE(reader.number) << reader.number.error();
  EXPECT_EQ(*reader.number, 11);

  auto factory = makeFactory();
  auto blackboard = BT::Blackboard::create();
  blackboard->set("text", std::string("from the entry"));
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" text="="/>)"), blackboard);
  tree.tickExactlyOnce();
  auto* built = canopy_test::findNode<Reader>(tree, "r");
  ASSERT_TRUE(built->text) << built->text.error();
  EXPECT_EQ(*built->text, "from the entry");
}

TEST(Ports, AssignDefaultRemapping_MapsEveryPortToItsOwnName) {
  BT::NodeConfig config;
  BT::assignDefaultRemapping<Writer>(config);
  EXPECT_EQ(config.output_ports.at("out_int"), "{=}");
  EXPECT_EQ(config.input_ports.at("counter"), "{=}");
  EXPECT_EQ(config.output_ports.at("counter"), "{=}");
  EXPECT_EQ(config.input_ports.count("out_int"), 0u);
}

TEST(Ports, GetLockedPortContent_CreatesTheEntryAndLocksIt) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Reader name="r" untyped="{u}"/>)"));
  auto* reader = canopy_test::findNode<Reader>(tree, "r");
  {
    auto locked = reader->getLockedPortContent("untyped");
    ASSERT_TRUE(locked);
    locked.assign(41);
  }
  tree.tickOnce();
  EXPECT_EQ(*reader->untyped_as_int, 41);
  EXPECT_THROW(static_cast<void>(reader->getLockedPortContent("nope")), std::logic_error);
}

TEST(Ports, BlackboardPointerSyntax_FollowsTheSpec) {
  BT::StringView stripped;
  EXPECT_TRUE(BT::TreeNode::isBlackboardPointer(" {key} ", &stripped));
  EXPECT_EQ(stripped, "key");
  EXPECT_FALSE(BT::TreeNode::isBlackboardPointer("{}"));
  EXPECT_FALSE(BT::TreeNode::isBlackboardPointer("key"));
  EXPECT_EQ(*BT::TreeNode::getRemappedKey("port", "{=}"), "port");
  EXPECT_EQ(*BT::TreeNode::getRemappedKey("port", "="), "port");
  EXPECT_EQ(*BT::TreeNode::getRemappedKey("port", "{other}"), "other");
  EXPECT_FALSE(BT::TreeNode::getRemappedKey("port", "literal"));
  EXPECT_EQ(BT::TreeNode::stripBlackboardPointer("{abc}"), "abc");
}

TEST(PortNames, SamePortNameAgreesWithStringCompareAtEveryLengthAndPosition) {
  // The slot search compares names in words (two overlapping ones from 4
  // bytes on); a difference at any byte of any length must be seen.
  // Each operand sits in a heap block of exactly its size, at an odd address
  // and without a terminator (as names in the tree's arena are), so that a
  // read past the name is a heap overflow under ASan.
  const std::string text = "abcdefghijklmnopqrstuvwxyz0123456789";
  const auto exact = [](const std::string& bytes) {
    auto block = std::make_unique<char[]>(bytes.size() + 1);
    std::memcpy(block.get() + 1, bytes.data(), bytes.size());
    return block;  // the name is at block.get() + 1, up to the block's end
  };
  for (size_t size = 0; size <= 24; size++) {
    const std::string name = text.substr(0, size);
    const auto a = exact(name);
    const auto same = exact(name);
    EXPECT_TRUE(BT::detail::samePortName(a.get() + 1, same.get() + 1, size)) << size;
    for (size_t at = 0; at < size; at++) {
      std::string changed = name;
      changed[at] = '#';
      const auto other = exact(changed);
      EXPECT_FALSE(BT::detail::samePortName(a.get() + 1, other.get() + 1, size))
          << size << " " << at;
    }
  }
}

TEST(PortNames, PortsOfEveryNameLengthAreFoundAndNotConfused) {
  // Names that share a prefix and a length class: each read must find its
  // own port's value.
  class ManyPorts : public BT::SyncActionNode {
   public:
    ManyPorts(const std::string& name, const BT::NodeConfig& config)
        : BT::SyncActionNode(name, config) {}
    static BT::PortsList providedPorts() {
      return {BT::InputPort<int>("a"),           BT::InputPort<int>("ab"),
              BT::InputPort<int>("abcd"),        BT::InputPort<int>("abce"),
              BT::InputPort<int>("abcdefgh"),    BT::InputPort<int>("abcdefgi"),
              BT::InputPort<int>("abcdefghijkl"), BT::InputPort<int>("bbcdefghijkl"),
              BT::InputPort<int>("abcdefghijklmnopqrst")};
    }
    NodeStatus tick() override {
      const char* names[] = {"a",        "ab",           "abcd",
                             "abce",     "abcdefgh",     "abcdefgi",
                             "abcdefghijkl", "bbcdefghijkl", "abcdefghijklmnopqrst"};
      for (const char* port : names) {
        seen.push_back(getInput<int>(port).value());
      }
      return NodeStatus::SUCCESS;
    }
    std::vector<int> seen;
  };
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ManyPorts>("ManyPorts");
  auto tree = factory.createTreeFromText(mainTree(
      R"(<ManyPorts name="m" a="1" ab="2" abcd="3" abce="4" abcdefgh="5" abcdefgi="6"
                    abcdefghijkl="7" bbcdefghijkl="8" abcdefghijklmnopqrst="9"/>)"));
  tree.tickOnce();
  auto* node = canopy_test::findNode<ManyPorts>(tree, "m");
  EXPECT_EQ(node->seen, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_FALSE(node->getInput<int>("abcdefghijk").has_value());  // a prefix is not a name
}

namespace {
class DefaultsReader : public BT::SyncActionNode {
 public:
  DefaultsReader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<Point2>("where", Point2{4, 5}, "a default printed as json:"),
            BT::InputPort<unsigned>("count", std::string("-1"), "a default text in error")};
  }
  NodeStatus tick() override {
    where = getInput<Point2>("where");
    count = getInput<unsigned>("count");
    return NodeStatus::SUCCESS;
  }
  BT::Expected<Point2> where = Point2{};
  BT::Expected<unsigned> count = 0u;
};
}  // namespace

TEST(Ports, ADefaultTextTheConverterCannotRead_DoesNotFailTheTreeCreation) {
  // 05 §6 checks the XML's literals only; the tree failed to build with
  // "can not be converted" for ports the XML does not even mention.
  BT::RegisterJsonDefinition<Point2>();
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<DefaultsReader>("DefaultsReader");
  ASSERT_EQ(factory.manifests().at("DefaultsReader").ports.at("where").defaultValueString(),
            R"(json:{"__type":"Point2","x":4,"y":5})");
  auto tree = factory.createTreeFromText(mainTree(R"(<DefaultsReader name="d"/>)"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  auto* node = canopy_test::findNode<DefaultsReader>(tree, "d");
  ASSERT_TRUE(node->where) << node->where.error();
  EXPECT_EQ(node->where->x, 4);  // the default value itself
  EXPECT_EQ(node->where->y, 5);
  EXPECT_FALSE(node->count);  // reported when read, as any bad text is
  // The XML's own text is still checked when the tree is built.
  EXPECT_THROW(factory.createTreeFromText(mainTree(R"(<DefaultsReader where="1"/>)")),
               BT::LogicError);
  auto given = factory.createTreeFromText(mainTree(R"(<DefaultsReader name="d" where="7;8"/>)"));
  given.tickExactlyOnce();
  EXPECT_EQ(canopy_test::findNode<DefaultsReader>(given, "d")->where->x, 7);
}

namespace {
// Writes a BT::Any to the port named by `which`.
class AnyWriter : public BT::SyncActionNode {
 public:
  AnyWriter(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::OutputPort<int>("out"), BT::OutputPort<BT::Any>("any")};
  }
  NodeStatus tick() override {
    result = setOutput(which, BT::Any(5));
    return NodeStatus::SUCCESS;
  }
  std::string which = "out";
  BT::Result result;
};
}  // namespace

TEST(Ports, SetOutputOfAnAny_IsRefusedOnlyWhereItWouldReachARemappedEntry) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<AnyWriter>("AnyWriter");
  const auto run = [&factory](const std::string& attributes, const std::string& which,
                              BT::Blackboard::Ptr& blackboard) {
    auto tree = factory.createTreeFromText(
        mainTree("<AnyWriter name=\"w\" " + attributes + "/>"));
    blackboard = tree.rootBlackboard();
    auto* node = canopy_test::findNode<AnyWriter>(tree, "w");
    node->which = which;
    tree.tickExactlyOnce();
    return node->result;
  };
  BT::Blackboard::Ptr blackboard;
  // A typed port remapped to an entry: the LogicError of 04 §4.1 step 5.
  try {
    run(R"(out="{x}")", "out", blackboard);
    FAIL() << "no exception";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what())
                  .find("setOutput<Any> is not allowed, unless the port was declared "
                        "using OutputPort<Any>"),
              std::string::npos)
        << error.what();
  }
  // The steps before it decide first: "{=}" is written as given...
  EXPECT_TRUE(run(R"(out="{=}")", "out", blackboard));
  EXPECT_EQ(blackboard->get<int>("out"), 5);
  // ...a literal and a key that is not an output port are errors returned.
  const BT::Result literal = run(R"(out="7")", "out", blackboard);
  ASSERT_FALSE(literal);
  EXPECT_EQ(literal.error(), "setOutput requires a blackboard pointer. Use {}");
  const BT::Result unknown = run(R"(out="{x}")", "nope", blackboard);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().find("does not contain the key: [nope]"), std::string::npos);
  // A port declared with BT::Any takes it.
  EXPECT_TRUE(run(R"(any="{y}")", "any", blackboard));
  EXPECT_EQ(blackboard->get<int>("y"), 5);
}

namespace {

// Reads its output port (which reads the manifest default's entry, as in
// 4.x: the port is not an input), then writes it.
class ReadsItsOutput : public BT::SyncActionNode {
 public:
  ReadsItsOutput(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::OutputPort<int>("out", "{dflt}", "an output with a default entry")};
  }
  BT::NodeStatus tick() override {
    read = getInput<int>("out");
    written = setOutput("out", ++counter);
    return NodeStatus::SUCCESS;
  }
  BT::Expected<int> read = 0;
  BT::Result written;
  int counter = 0;
};

enum class Shade { DARK = 1, LIGHT = 2, NEON = 10 };

class ShadeReader : public BT::SyncActionNode {
 public:
  ShadeReader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<Shade>("shade", Shade::LIGHT, "an enum with a default")};
  }
  BT::NodeStatus tick() override {
    shade = getInput<Shade>("shade");
    return NodeStatus::SUCCESS;
  }
  BT::Expected<Shade> shade = Shade::DARK;
};

}  // namespace

// Reading an output port must not change where it writes: the read found
// the default's entry {dflt} and cached it in the port's output slot, so
// every later setOutput() went to dflt and {real} was never written.
TEST(Ports, ReadingAnOutputPort_DoesNotRedirectItsWrites) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ReadsItsOutput>("ReadsItsOutput");
  auto blackboard = BT::Blackboard::create();
  blackboard->set("dflt", 100);
  auto tree = factory.createTreeFromText(
      mainTree(R"(<ReadsItsOutput name="w" out="{real}"/>)"), blackboard);
  auto* node = canopy_test::findNode<ReadsItsOutput>(tree, "w");
  for (int round = 1; round <= 3; round++) {
    SCOPED_TRACE(round);
    ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
    ASSERT_TRUE(node->read) << node->read.error();
    EXPECT_EQ(*node->read, 100);  // the default entry's value, as 4.x reads it
    ASSERT_TRUE(node->written) << node->written.error();
    EXPECT_EQ(blackboard->get<int>("real"), round);
    EXPECT_EQ(blackboard->get<int>("dflt"), 100);
  }
}

// An enum port left out of the XML reads its default value: its default
// text is the value's JSON ("json:2"), which no enum conversion reads, and
// every read failed with "Type not found in registered list".
TEST(Ports, EnumPortLeftOutOfTheXml_ReadsItsDefaultValue) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ShadeReader>("ShadeReader");
  factory.registerScriptingEnums<Shade>();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <ShadeReader name="left_out"/>
      <ShadeReader name="given" shade="NEON"/>
    </Sequence>)"));
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  const auto* left_out = canopy_test::findNode<ShadeReader>(tree, "left_out");
  ASSERT_TRUE(left_out->shade) << left_out->shade.error();
  EXPECT_EQ(*left_out->shade, Shade::LIGHT);
  const auto* given = canopy_test::findNode<ShadeReader>(tree, "given");
  ASSERT_TRUE(given->shade) << given->shade.error();
  EXPECT_EQ(*given->shade, Shade::NEON);
}

namespace {
class WritesAReal : public BT::SyncActionNode {
 public:
  WritesAReal(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  // Declared int, as the entry: only the written value's type differs.
  static BT::PortsList providedPorts() { return {BT::OutputPort<int>("out")}; }
  BT::NodeStatus tick() override {
    auto written = setOutput("out", 2.5);
    return written ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};
}  // namespace

// A setOutput() that would change an entry's declared type prints the
// blackboard before the LogicError, as Blackboard::set() does (04 §6.4): the
// resolved port's write printed nothing.
TEST(Ports, SetOutputChangingTheEntrysType_PrintsTheBlackboardThenThrows) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<WritesAReal>("WritesAReal");
  auto blackboard = BT::Blackboard::create();
  blackboard->set("counter", 1);
  auto tree = factory.createTreeFromText(mainTree(R"(<WritesAReal out="{counter}"/>)"),
                                         blackboard);
  testing::internal::CaptureStdout();
  std::string message;
  try {
    tree.tickExactlyOnce();
  } catch (const std::exception& error) {
    message = error.what();
  }
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_NE(message.find("once declared, the type of a port shall not change"),
            std::string::npos)
      << message;
  EXPECT_NE(printed.find("counter (int)"), std::string::npos) << printed;
  EXPECT_EQ(blackboard->get<int>("counter"), 1);
}

namespace {
// An in/out port among many inputs is one slot for both directions: only
// the output side of "both" looks for a slot made before (the inputs'
// names are unique).
class ManyInputs : public BT::SyncActionNode {
 public:
  ManyInputs(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    BT::PortsList ports;
    for (int i = 0; i < 40; i++) {
      ports.insert(BT::InputPort<int>("in" + std::to_string(i)));
    }
    ports.insert(BT::BidirectionalPort<int>("both"));
    ports.insert(BT::OutputPort<int>("sum"));
    return ports;
  }
  NodeStatus tick() override {
    int sum = 0;
    for (int i = 0; i < 40; i++) {
      sum += getInput<int>("in" + std::to_string(i)).value();
    }
    int both = getInput<int>("both").value();
    if (!setOutput("both", both + 1) || !setOutput("sum", sum)) {
      return NodeStatus::FAILURE;
    }
    return NodeStatus::SUCCESS;
  }
};
}  // namespace

namespace {
// Reads its in/out port from {a} and writes it to {b}: the constructor
// remaps the output side (4.x's setOutput reads output_ports).
class SplitInOut : public BT::SyncActionNode {
 public:
  SplitInOut(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {
    this->config().output_ports["io"] = "{b}";
  }
  static BT::PortsList providedPorts() { return {BT::BidirectionalPort<int>("io")}; }
  NodeStatus tick() override {
    read = getInput<int>("io");
    return setOutput("io", *read + 99) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
  BT::Expected<int> read;
};
}  // namespace

// An in/out port whose output side a node remapped elsewhere than its input
// side writes where its output_ports say: the two shared one slot, and the
// write went to the input's entry ({a} = 100, {b} never made).
TEST(Ports, AnInOutPortWhoseOutputIsRemappedElsewhere_WritesItsOutputsEntry) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<SplitInOut>("SplitInOut");
  auto bb = BT::Blackboard::create();
  bb->set("a", 1);
  auto tree =
      factory.createTreeFromText(mainTree(R"(<SplitInOut name="s" io="{a}"/>)"), bb);
  for (int i = 0; i < 2; i++) {  // the second write goes to the entry the first made
    ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(bb->get<int>("a"), 1);
    EXPECT_EQ(bb->get<int>("b"), 100);
  }
  EXPECT_EQ(canopy_test::findNode<SplitInOut>(tree, "s")->read.value(), 1);
}

TEST(Ports, AnInOutPortAmongManyInputsIsOneSlotForBothDirections) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ManyInputs>("ManyInputs");
  std::string attributes;
  for (int i = 0; i < 40; i++) {
    attributes += " in" + std::to_string(i) + "=\"" + std::to_string(i) + "\"";
  }
  auto tree = factory.createTreeFromText(
      mainTree("<ManyInputs" + attributes + R"( both="{b}" sum="{s}"/>)"));
  tree.rootBlackboard()->set("b", 5);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("b"), 7);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("s"), 780);
}

// A SubTree takes one port per remapping attribute: looking each one up
// among the others made 80,000 of them take seconds (docs/compat.md).
TEST(Ports, ASubTreeWithThousandsOfRemappingsPassesEachEntry) {
  BT::BehaviorTreeFactory factory;
  std::string attributes;
  for (int i = 0; i < 5000; i++) {
    attributes += " p" + std::to_string(i) + "=\"{v" + std::to_string(i) + "}\"";
  }
  auto tree = factory.createTreeFromText(mainTree(
      "<SubTree ID=\"S\"" + attributes + "/>",
      R"(<BehaviorTree ID="S"><Script code="p0 := 1; p4999 := p1 + 2"/></BehaviorTree>)"));
  tree.rootBlackboard()->set("v1", 40);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("v0"), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("v4999"), 42);
}
