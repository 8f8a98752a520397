// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Blackboard type rules (spec 04 §6): createEntry and set<T>, directly and
// through remapped or autoremapped keys.
#include "behaviortree_cpp/blackboard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <typeindex>

namespace {

using BT::Blackboard;
using BT::TypeInfo;

struct Point {
  double x = 0;
  double y = 0;
};

bool hasKey(const Blackboard& bb, const std::string& key) {
  auto keys = bb.getKeys();
  return std::find(keys.begin(), keys.end(), BT::StringView(key)) != keys.end();
}

//---------------------------------------------------------------- createEntry

TEST(BlackboardCreateEntry, DeclaresTypedEmptyEntry) {
  auto bb = Blackboard::create();
  bb->createEntry("k", TypeInfo::Create<double>());
  auto entry = bb->getEntry("k");
  ASSERT_NE(entry, nullptr);
  EXPECT_TRUE(entry->value.empty());
  EXPECT_EQ(entry->sequence_id, 0u);
  EXPECT_EQ(entry->info.type(), std::type_index(typeid(double)));
}

TEST(BlackboardCreateEntry, ThrowsLogicError_WhenStrongTypesDiffer) {
  auto bb = Blackboard::create();
  bb->createEntry("k", TypeInfo::Create<int>());
  try {
    bb->createEntry("k", TypeInfo::Create<double>());
    FAIL() << "expected LogicError";
  } catch (const BT::LogicError& e) {
    const std::string msg = e.what();
    EXPECT_NE(
        msg.find("Blackboard entry [k]: once declared, the type of a port shall not "
                 "change"),
        std::string::npos)
        << msg;
    EXPECT_NE(msg.find("int"), std::string::npos) << msg;
    EXPECT_NE(msg.find("double"), std::string::npos) << msg;
  }
  EXPECT_THROW(bb->createEntry("k", TypeInfo::Create<std::string>()), BT::LogicError);
}

TEST(BlackboardCreateEntry, KeepsExistingType_WhenOneSideUntyped) {
  auto bb = Blackboard::create();
  bb->createEntry("typed", TypeInfo::Create<int>());
  EXPECT_NO_THROW(bb->createEntry("typed", TypeInfo()));
  EXPECT_EQ(bb->entryInfo("typed")->type(), std::type_index(typeid(int)));

  bb->createEntry("untyped", TypeInfo());
  EXPECT_NO_THROW(bb->createEntry("untyped", TypeInfo::Create<int>()));
  EXPECT_FALSE(bb->entryInfo("untyped")->isStronglyTyped());  // not upgraded
  EXPECT_NO_THROW(bb->createEntry("typed", TypeInfo::Create<int>()));
}

TEST(BlackboardCreateEntry, CreatesInParent_WhenRemappedOrAutoremapped) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("in", "out");
  child->createEntry("in", TypeInfo::Create<int>());
  ASSERT_NE(parent->entryInfo("out"), nullptr);
  EXPECT_EQ(parent->entryInfo("out")->type(), std::type_index(typeid(int)));

  child->enableAutoRemapping(true);
  child->createEntry("auto", TypeInfo::Create<double>());
  EXPECT_NE(parent->entryInfo("auto"), nullptr);
  EXPECT_FALSE(hasKey(*child, "auto"));
}

TEST(BlackboardCreateEntry, ThrowsLogicError_WhenRemappedParentEntryHasOtherType) {
  auto parent = Blackboard::create();
  parent->createEntry("out", TypeInfo::Create<std::string>());
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("in", "out");
  EXPECT_THROW(child->createEntry("in", TypeInfo::Create<int>()), BT::LogicError);
}

TEST(BlackboardCreateEntry, ThrowsRuntimeError_WhenRemappedParentMissing) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("in", "out");
  parent.reset();
  EXPECT_THROW(child->createEntry("in", TypeInfo::Create<int>()), BT::RuntimeError);
}

//---------------------------------------------------------------- set<T> type rules

TEST(BlackboardSet, DeclaresType_WhenFirstTypedWrite) {
  auto bb = Blackboard::create();
  bb->set("i", 5);
  EXPECT_EQ(bb->entryInfo("i")->type(), std::type_index(typeid(int)));
  bb->set("p", Point{});
  EXPECT_EQ(bb->entryInfo("p")->type(), std::type_index(typeid(Point)));
}

TEST(BlackboardSet, LeavesEntryUntyped_WhenFirstWriteIsString) {
  auto bb = Blackboard::create();
  bb->set("s", std::string("text"));
  EXPECT_FALSE(bb->entryInfo("s")->isStronglyTyped());
  bb->set("s", 5);  // the first typed write declares the type
  EXPECT_EQ(bb->get<int>("s"), 5);
  EXPECT_EQ(bb->entryInfo("s")->type(), std::type_index(typeid(int)));
  EXPECT_THROW(bb->set("s", Point{}), BT::LogicError);
}

// Only a std::string value creates an untyped entry (04 §6.4 step 2): a string
// literal, a const char* or a string view is typed by Any(value), which holds a
// std::string, so the entry is a strongly typed string.
TEST(BlackboardSet, TypesEntryAsString_WhenFirstWriteIsLiteralOrPointer) {
  auto bb = Blackboard::create();
  bb->set("lit", "literal");
  const char* pointer = "pointer";
  bb->set("ptr", pointer);
  bb->set("view", BT::StringView("view"));
  for (const char* key : {"lit", "ptr", "view"}) {
    SCOPED_TRACE(key);
    ASSERT_TRUE(bb->entryInfo(key)->isStronglyTyped());
    EXPECT_EQ(bb->entryInfo(key)->type(), std::type_index(typeid(std::string)));
  }
  EXPECT_EQ(bb->get<std::string>("lit"), "literal");
  EXPECT_THROW(bb->set("lit", 5), BT::LogicError);
  EXPECT_THROW(bb->set("ptr", Point{}), BT::LogicError);
  bb->set("view", std::string("again"));  // the same type is accepted
  EXPECT_EQ(bb->get<std::string>("view"), "again");
}

TEST(BlackboardSet, TypesDeclaredEntry_WhenFirstWriteAfterUntypedCreate) {
  auto bb = Blackboard::create();
  bb->createEntry("k", TypeInfo());
  bb->set("k", 2.5);
  EXPECT_EQ(bb->entryInfo("k")->type(), std::type_index(typeid(double)));
  EXPECT_THROW(bb->set("k", Point{}), BT::LogicError);
}

// A declared double entry first given an int holds a double: kept as an
// int, every later 2.5 failed ("Invalid floating point to integer
// conversion", naming no entry). Likewise for a script's first write.
TEST(BlackboardSet, FirstNumberIntoADeclaredNumberEntry_IsStoredAsTheDeclaredKind) {
  auto bb = Blackboard::create();
  bb->createEntry("d", TypeInfo::Create<double>());
  bb->set("d", 3);
  bb->set("d", 2.5);
  EXPECT_EQ(bb->get<double>("d"), 2.5);
  bb->createEntry("f", TypeInfo::Create<float>());
  bb->set("f", 4);
  bb->set("f", 0.5);
  EXPECT_EQ(bb->get<float>("f"), 0.5f);
  bb->createEntry("i", TypeInfo::Create<int>());
  bb->set("i", int64_t(7));
  EXPECT_EQ(bb->get<int>("i"), 7);
  EXPECT_THROW(bb->set("i", 7.5), BT::LogicError);  // a fraction does not fit an int
  EXPECT_EQ(bb->get<int>("i"), 7);
  bb->createEntry("u", TypeInfo::Create<uint64_t>());
  bb->set("u", 1e19);  // whole, above int64: held by a uint64
  EXPECT_EQ(bb->get<uint64_t>("u"), 10000000000000000000ull);
  // A first small int in a uint64 entry is held as a uint64 too, so that a
  // later value above int64's range fits.
  bb->createEntry("u2", TypeInfo::Create<uint64_t>());
  bb->set("u2", 5);
  bb->set("u2", UINT64_MAX);
  EXPECT_EQ(bb->get<uint64_t>("u2"), UINT64_MAX);
}

TEST(BlackboardSet, AcceptsSameType_WhenAlreadyDeclared) {
  auto bb = Blackboard::create();
  bb->set("i", 1);
  bb->set("i", 2);
  EXPECT_EQ(bb->get<int>("i"), 2);
  auto stamped = bb->getStamped<int>("i");
  ASSERT_TRUE(stamped.has_value());
  EXPECT_EQ(stamped->stamp.seq, 2u);
}

TEST(BlackboardSet, ConvertsString_WhenEntryTypedWithConverter) {
  auto bb = Blackboard::create();
  bb->createEntry("n", TypeInfo::Create<int>());
  bb->set("n", std::string("42"));
  EXPECT_EQ(bb->get<int>("n"), 42);
  EXPECT_EQ(bb->getEntry("n")->value.type(), std::type_index(typeid(int)));
  bb->set("n", "17");  // const char*
  EXPECT_EQ(bb->get<int>("n"), 17);

  bb->set("d", 1.0);
  bb->set("d", std::string("2.5"));
  EXPECT_DOUBLE_EQ(bb->get<double>("d"), 2.5);
}

TEST(BlackboardSet, PropagatesConverterError_WhenStringNotConvertible) {
  auto bb = Blackboard::create();
  bb->set("n", 1);
  try {
    bb->set("n", std::string("abc"));
    FAIL() << "expected RuntimeError";
  } catch (const BT::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("Can't convert string [abc] to integer"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(bb->get<int>("n"), 1);
}

TEST(BlackboardSet, ThrowsLogicError_WhenTypeMismatches) {
  auto bb = Blackboard::create();
  bb->set("p", Point{});
  try {
    bb->set("p", 5);
    FAIL() << "expected LogicError";
  } catch (const BT::LogicError& e) {
    const std::string msg = e.what();
    EXPECT_NE(
        msg.find(
            "Blackboard::set(p): once declared, the type of a port shall not change"),
        std::string::npos)
        << msg;
  }
  bb->set("i", 5);
  EXPECT_THROW(bb->set("i", Point{}), BT::LogicError);
  EXPECT_EQ(bb->get<int>("i"), 5);
}

TEST(BlackboardSet, PrintsTheBlackboardBeforeThrowing_WhenTypeMismatches) {
  // 04 §6.4: "debugMessage() is printed and LogicError(...) is thrown"; the
  // print was missing. It is made with the entry unlocked (the dump locks
  // every entry): a second write to the entry afterwards works.
  auto bb = Blackboard::create();
  bb->set("count", 5);
  bb->set("other", 1.5);
  testing::internal::CaptureStdout();
  EXPECT_THROW(bb->set("count", Point{}), BT::LogicError);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("count"), std::string::npos) << out;
  EXPECT_NE(out.find("other"), std::string::npos) << out;
  bb->set("count", 6);
  EXPECT_EQ(bb->get<int>("count"), 6);
  // A converter's own error is not a type change: nothing is printed.
  bb->createEntry("point", BT::TypeInfo(typeid(Point), [](BT::StringView) -> BT::Any {
                     throw BT::LogicError("not a point");
                   }));
  testing::internal::CaptureStdout();
  EXPECT_THROW(bb->set("point", std::string("1;2")), BT::LogicError);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

TEST(BlackboardSet, ThrowsLogicError_WhenStringWrittenToCustomTypeWithoutConverter) {
  auto bb = Blackboard::create();
  bb->set("p", Point{});
  EXPECT_ANY_THROW(bb->set("p", std::string("1,2")));
}

TEST(BlackboardSet, AcceptsNumber_WhenSafeCastToDeclaredType) {
  auto bb = Blackboard::create();
  bb->set("i", 1);
  bb->set("i", 4.0);  // integral double fits an int
  EXPECT_EQ(bb->get<int>("i"), 4);
  EXPECT_EQ(bb->entryInfo("i")->type(), std::type_index(typeid(int)));

  bb->set("d", 1.5);
  bb->set("d", 3);
  EXPECT_DOUBLE_EQ(bb->get<double>("d"), 3.0);
}

TEST(BlackboardSet, ThrowsLogicError_WhenDoubleWithFractionIntoInt) {
  auto bb = Blackboard::create();
  bb->set("i", 1);
  EXPECT_THROW(bb->set("i", 3.5), BT::LogicError);
  EXPECT_EQ(bb->get<int>("i"), 1);
}

TEST(BlackboardSet, ChecksRange_WhenIntWrittenToUint8Entry) {
  auto bb = Blackboard::create();
  bb->set("u8", uint8_t(1));
  bb->set("u8", 50);
  EXPECT_EQ(bb->get<uint8_t>("u8"), 50);
  EXPECT_THROW(bb->set("u8", 300), BT::LogicError);
  EXPECT_THROW(bb->set("u8", -1), BT::LogicError);
  EXPECT_EQ(bb->get<int>("u8"), 50);
}

// Canopy computes the safe-cast limits in a wide type: a 4.10 LogicError becomes success.
TEST(BlackboardSet, AcceptsInt_WhenEntryIsInt64OrUint32) {
  auto bb = Blackboard::create();
  bb->set("i64", int64_t(1));
  EXPECT_NO_THROW(bb->set("i64", 5));
  EXPECT_EQ(bb->get<int64_t>("i64"), 5);
  EXPECT_EQ(bb->entryInfo("i64")->type(), std::type_index(typeid(int64_t)));

  bb->set("u32", uint32_t(1));
  EXPECT_NO_THROW(bb->set("u32", 7));
  EXPECT_EQ(bb->get<uint32_t>("u32"), 7u);
  EXPECT_THROW(bb->set("u32", -1), BT::LogicError);
}

TEST(BlackboardSet, ThrowsLogicError_WhenNumberWrittenToStringEntry) {
  auto bb = Blackboard::create();
  bb->createEntry("s", TypeInfo::Create<std::string>());
  bb->set("s", std::string("text"));
  EXPECT_THROW(bb->set("s", 5), BT::LogicError);
  EXPECT_EQ(bb->get<std::string>("s"), "text");
}

TEST(BlackboardSet, ThrowsLogicError_WhenIntWrittenToBoolEntry) {
  // The safe-cast test only knows the fixed-width integers, float and double.
  auto bb = Blackboard::create();
  bb->set("b", true);
  EXPECT_THROW(bb->set("b", 1), BT::LogicError);
  EXPECT_TRUE(bb->get<bool>("b"));
}

TEST(BlackboardSet, ChecksRange_WhenFloatingWrittenToOtherFloatingEntry) {
  auto bb = Blackboard::create();
  bb->set("d", 1.0);
  bb->set("d", 2.5f);
  EXPECT_DOUBLE_EQ(bb->get<double>("d"), 2.5);
  bb->set("f", 1.0f);
  EXPECT_THROW(bb->set("f", 1e300), BT::LogicError);
  EXPECT_FLOAT_EQ(bb->get<float>("f"), 1.0f);
}

TEST(BlackboardSet, ThrowsLogicError_WhenInt64OutOfIntRange) {
  auto bb = Blackboard::create();
  bb->set("i", 1);
  EXPECT_THROW(bb->set("i", int64_t(1) << 40), BT::LogicError);
  bb->set("i", int64_t(-5));
  EXPECT_EQ(bb->get<int>("i"), -5);
  EXPECT_EQ(bb->entryInfo("i")->type(), std::type_index(typeid(int)));
}

TEST(BlackboardSet, ReplacesWholeValue_WhenWritingAnyToUntypedEntry) {
  auto bb = Blackboard::create();
  bb->createEntry("a", TypeInfo());
  bb->set("a", BT::Any(3));
  EXPECT_EQ(bb->get<int>("a"), 3);
  EXPECT_FALSE(bb->entryInfo("a")->isStronglyTyped());
  bb->set("a", BT::Any(std::string("x")));
  EXPECT_EQ(bb->get<std::string>("a"), "x");
}

TEST(BlackboardSet, DeclaresHeldType_WhenFirstWriteIsAnyOnNewKey) {
  auto bb = Blackboard::create();
  bb->set("t", BT::Any(3));
  EXPECT_EQ(bb->entryInfo("t")->type(), std::type_index(typeid(int)));
  EXPECT_THROW(bb->set("t", BT::Any(Point{})), BT::LogicError);
  EXPECT_EQ(bb->get<int>("t"), 3);
}

// Canopy applies the local type checks to writes through remapped keys too.
TEST(BlackboardSet, ChecksTypes_WhenWritingThroughRemappedKey) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("in", "out");
  parent->set("out", 1);

  EXPECT_THROW(child->set("in", 3.5), BT::LogicError);
  EXPECT_THROW(child->set("in", Point{}), BT::LogicError);
  EXPECT_EQ(parent->get<int>("out"), 1);

  child->set("in", std::string("12"));
  EXPECT_EQ(parent->get<int>("out"), 12);
  EXPECT_EQ(parent->getEntry("out")->value.type(), std::type_index(typeid(int)));
  EXPECT_THROW(child->set("in", std::string("abc")), BT::RuntimeError);
  EXPECT_EQ(parent->get<int>("out"), 12);
}

TEST(BlackboardSet, ChecksTypes_WhenWritingThroughAutoremap) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->enableAutoRemapping(true);
  parent->set("u8", uint8_t(1));
  EXPECT_THROW(child->set("u8", 300), BT::LogicError);
  child->set("u8", 20);
  EXPECT_EQ(parent->get<int>("u8"), 20);
  EXPECT_EQ(parent->entryInfo("u8")->type(), std::type_index(typeid(uint8_t)));
}

TEST(BlackboardSet, BumpsSequenceOfParentEntry_WhenWritingThroughRemappedKey) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("in", "out");
  parent->set("out", 1);
  child->set("in", 2);
  auto stamped = parent->getStamped<int>("out");
  ASSERT_TRUE(stamped.has_value());
  EXPECT_EQ(stamped->stamp.seq, 2u);
}

}  // namespace

// An empty BT::Any written to a new key declares no type: the entry was
// typed `void` and refused every later write ("Previously declared type
// [void]"). The first typed write declares it, as for a new entry.
TEST(BlackboardTypeRules, AnEmptyAnyIntoANewKeyLeavesTheEntryUntyped) {
  auto bb = BT::Blackboard::create();
  bb->set("k", BT::Any());
  ASSERT_NE(bb->getEntry("k"), nullptr);
  EXPECT_FALSE(bb->getEntry("k")->info.isStronglyTyped());
  EXPECT_NO_THROW(bb->set("k", 5));
  EXPECT_EQ(bb->get<int>("k"), 5);
  EXPECT_TRUE(bb->getEntry("k")->info.isStronglyTyped());  // now an int
  EXPECT_EQ(bb->getEntry("k")->info.type(), std::type_index(typeid(int)));
  // A non-empty Any still declares its value's type.
  bb->set("n", BT::Any(2.5));
  EXPECT_TRUE(bb->getEntry("n")->info.isStronglyTyped());
  EXPECT_EQ(bb->getEntry("n")->info.type(), std::type_index(typeid(double)));
}
