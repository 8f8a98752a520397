// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Blackboard (spec 04 §6): entries, sequence ids, lookup through remapping,
// autoremap and the '@' root prefix, createEntry and set<T> type rules,
// cloneInto, Backup/Restore and a concurrency smoke test.
#include "behaviortree_cpp/blackboard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <typeindex>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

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

//---------------------------------------------------------------- structure

TEST(BlackboardCreate, HasNoParentAndIsItsOwnRoot_WhenCreatedWithoutParent) {
  auto bb = Blackboard::create();
  ASSERT_NE(bb, nullptr);
  EXPECT_EQ(bb->parent(), nullptr);
  EXPECT_EQ(bb->rootBlackboard(), bb.get());
  EXPECT_TRUE(bb->getKeys().empty());
}

TEST(BlackboardCreate, ReturnsParentAndTopMostRoot_WhenNested) {
  auto root = Blackboard::create();
  auto mid = Blackboard::create(root);
  auto leaf = Blackboard::create(mid);
  EXPECT_EQ(leaf->parent(), mid);
  EXPECT_EQ(mid->parent(), root);
  EXPECT_EQ(leaf->rootBlackboard(), root.get());
  const Blackboard& cleaf = *leaf;
  EXPECT_EQ(cleaf.rootBlackboard(), root.get());
}

TEST(BlackboardCreate, ParentIsNull_WhenParentExpired) {
  auto root = Blackboard::create();
  auto child = Blackboard::create(root);
  root.reset();
  EXPECT_EQ(child->parent(), nullptr);
  EXPECT_EQ(child->rootBlackboard(), child.get());
}

//---------------------------------------------------------------- set / get

TEST(BlackboardGet, ReturnsWrittenValue_WhenKeySet) {
  auto bb = Blackboard::create();
  bb->set("a", 42);
  bb->set("s", std::string("hello"));
  bb->set("p", Point{1.5, 2.5});
  EXPECT_EQ(bb->get<int>("a"), 42);
  EXPECT_EQ(bb->get<std::string>("s"), "hello");
  EXPECT_DOUBLE_EQ(bb->get<Point>("p").y, 2.5);
  int out = 0;
  EXPECT_TRUE(bb->get("a", out));
  EXPECT_EQ(out, 42);
}

TEST(BlackboardGet, ReturnsFalse_WhenKeyMissingOrEmpty) {
  auto bb = Blackboard::create();
  int out = 7;
  EXPECT_FALSE(bb->get("missing", out));
  bb->createEntry("declared", TypeInfo::Create<int>());
  EXPECT_FALSE(bb->get("declared", out));
  EXPECT_EQ(out, 7);
}

TEST(BlackboardGet, ThrowsRuntimeError_WhenKeyMissing) {
  auto bb = Blackboard::create();
  try {
    (void)bb->get<int>("nope");
    FAIL() << "expected RuntimeError";
  } catch (const BT::RuntimeError& e) {
    EXPECT_STREQ(e.what(), "Blackboard::get() error. Missing key [nope]");
  }
}

TEST(BlackboardGet, ThrowsRuntimeError_WhenEntryNotInitialized) {
  auto bb = Blackboard::create();
  bb->createEntry("k", TypeInfo::Create<int>());
  try {
    (void)bb->get<int>("k");
    FAIL() << "expected RuntimeError";
  } catch (const BT::RuntimeError& e) {
    EXPECT_STREQ(e.what(),
                 "Blackboard::get() error. Entry [k] hasn't been initialized, yet");
  }
}

TEST(BlackboardGet, ThrowsRuntimeError_WhenValueNotConvertible) {
  auto bb = Blackboard::create();
  bb->set("d", 3.5);
  EXPECT_THROW((void)bb->get<int>("d"), std::runtime_error);
  int out = 0;
  EXPECT_THROW((void)bb->get("d", out), std::runtime_error);
  bb->set("p", Point{});
  EXPECT_THROW((void)bb->get<int>("p"), std::runtime_error);
}

TEST(BlackboardGet, ReadsStringAsNumber_WhenStringEntry) {
  auto bb = Blackboard::create();
  bb->set("s", std::string("123"));
  EXPECT_EQ(bb->get<int>("s"), 123);
  EXPECT_DOUBLE_EQ(bb->get<double>("s"), 123.0);
}

TEST(BlackboardGet, DoesNotParseCustomType_WhenStringEntry) {
  auto bb = Blackboard::create();
  bb->set("s", std::string("1;2"));
  EXPECT_THROW((void)bb->get<Point>("s"), std::runtime_error);
}

TEST(BlackboardGetStamped, StartsAtOneAndIncrements_WhenSetTwice) {
  auto bb = Blackboard::create();
  bb->set("v", 1);
  auto first = bb->getStamped<int>("v");
  ASSERT_TRUE(first.has_value()) << first.error();
  EXPECT_EQ(first->value, 1);
  EXPECT_EQ(first->stamp.seq, 1u);

  bb->set("v", 2);
  int out = 0;
  auto second = bb->getStamped<int>("v", out);
  ASSERT_TRUE(second.has_value()) << second.error();
  EXPECT_EQ(out, 2);
  EXPECT_EQ(second->seq, 2u);
  EXPECT_GE(second->time, first->stamp.time);
}

TEST(BlackboardGetStamped, ReturnsError_WhenMissingOrEmptyOrNotConvertible) {
  auto bb = Blackboard::create();
  auto missing = bb->getStamped<int>("x");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error(), "Blackboard::getStamped() error. Missing key [x]");

  bb->createEntry("e", TypeInfo::Create<int>());
  auto empty = bb->getStamped<int>("e");
  ASSERT_FALSE(empty.has_value());
  EXPECT_EQ(empty.error(),
            "Blackboard::getStamped() error. Entry [e] hasn't been initialized, yet");

  bb->set("d", 2.5);
  EXPECT_FALSE(bb->getStamped<int>("d").has_value());
}

TEST(BlackboardUnset, RemovesLocalEntry) {
  auto bb = Blackboard::create();
  bb->set("a", 1);
  bb->unset("a");
  EXPECT_EQ(bb->getEntry("a"), nullptr);
  EXPECT_FALSE(hasKey(*bb, "a"));
  bb->unset("never_existed");  // no-op, no throw
  EXPECT_TRUE(bb->getKeys().empty());
}

TEST(BlackboardUnset, KeepsEntryObjectAlive_WhenHeldByPointer) {
  auto bb = Blackboard::create();
  bb->set("a", 5);
  auto entry = bb->getEntry("a");
  bb->unset("a");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->value.cast<int>(), 5);
}

TEST(BlackboardUnset, DoesNotTouchParent_WhenKeyRemapped) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("in", "out");
  parent->set("out", 3);
  child->unset("in");
  EXPECT_EQ(parent->get<int>("out"), 3);
  child->enableAutoRemapping(true);
  child->unset("out");
  EXPECT_EQ(parent->get<int>("out"), 3);
}

//---------------------------------------------------------------- access helpers

TEST(BlackboardGetAnyLocked, IsFalse_WhenKeyMissing) {
  auto bb = Blackboard::create();
  auto locked = bb->getAnyLocked("missing");
  EXPECT_FALSE(static_cast<bool>(locked));
}

TEST(BlackboardGetAnyLocked, ModifiesValueWithoutBumpingSequence) {
  auto bb = Blackboard::create();
  bb->set("a", 1);
  {
    auto locked = bb->getAnyLocked("a");
    ASSERT_TRUE(static_cast<bool>(locked));
    EXPECT_EQ(locked->cast<int>(), 1);
    locked.assign(10);
  }
  auto stamped = bb->getStamped<int>("a");
  ASSERT_TRUE(stamped.has_value());
  EXPECT_EQ(stamped->value, 10);
  EXPECT_EQ(stamped->stamp.seq, 1u);
}

TEST(BlackboardEntryInfo, DescribesEntryType) {
  auto bb = Blackboard::create();
  EXPECT_EQ(bb->entryInfo("none"), nullptr);
  bb->set("i", 5);
  const TypeInfo* info = bb->entryInfo("i");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->type(), std::type_index(typeid(int)));
  EXPECT_EQ(info->typeName(), "int");
  EXPECT_TRUE(info->isStronglyTyped());

  bb->createEntry("free", TypeInfo());
  ASSERT_NE(bb->entryInfo("free"), nullptr);
  EXPECT_FALSE(bb->entryInfo("free")->isStronglyTyped());
}

TEST(BlackboardGetKeys, ListsOnlyLocalKeys) {
  auto parent = Blackboard::create();
  parent->set("p", 1);
  auto child = Blackboard::create(parent);
  child->set("c1", 1);
  child->set("c2", 2);
  auto keys = child->getKeys();
  std::vector<std::string> names(keys.begin(), keys.end());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"c1", "c2"}));
}

//---------------------------------------------------------------- remapping

TEST(BlackboardRemapping, ReadsAndWritesParentEntry_WhenKeyRemapped) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("inner", "outer");
  parent->set("outer", 5);
  EXPECT_EQ(child->get<int>("inner"), 5);
  child->set("inner", 6);
  EXPECT_EQ(parent->get<int>("outer"), 6);
  EXPECT_FALSE(hasKey(*child, "inner"));
  EXPECT_EQ(child->getEntry("inner"), parent->getEntry("outer"));
}

TEST(BlackboardRemapping, CreatesEntryInParent_WhenRemappedKeyWrittenFirst) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("inner", "outer");
  child->set("inner", std::string("x"));
  EXPECT_EQ(parent->get<std::string>("outer"), "x");
  EXPECT_TRUE(child->getKeys().empty());
}

TEST(BlackboardRemapping, KeepsFirstRemapping_WhenAddedTwice) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("k", "first");
  child->addSubtreeRemapping("k", "second");
  child->set("k", 1);
  EXPECT_NE(parent->getEntry("first"), nullptr);
  EXPECT_EQ(parent->getEntry("second"), nullptr);
}

TEST(BlackboardRemapping, DoesNotSeeParent_WhenNoRemappingAndNoAutoremap) {
  auto parent = Blackboard::create();
  parent->set("x", 1);
  auto child = Blackboard::create(parent);
  EXPECT_EQ(child->getEntry("x"), nullptr);
  child->set("x", 2);
  EXPECT_EQ(parent->get<int>("x"), 1);
  EXPECT_EQ(child->get<int>("x"), 2);
}

TEST(BlackboardAutoremap, ReadsAndWritesParent_WhenEnabled) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->enableAutoRemapping(true);
  EXPECT_TRUE(child->autoRemappingEnabled());
  parent->set("a", 1);
  EXPECT_EQ(child->get<int>("a"), 1);
  child->set("b", 2);
  EXPECT_EQ(parent->get<int>("b"), 2);
  EXPECT_FALSE(hasKey(*child, "b"));
}

TEST(BlackboardAutoremap, KeepsUnderscoreKeysPrivate_WhenEnabled) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->enableAutoRemapping(true);
  parent->set("_hidden", 1);
  EXPECT_EQ(child->getEntry("_hidden"), nullptr);
  child->set("_local", 2);
  EXPECT_TRUE(hasKey(*child, "_local"));
  EXPECT_EQ(parent->getEntry("_local"), nullptr);
}

TEST(BlackboardAutoremap, PrefersExplicitRemapping_WhenBothApply) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->enableAutoRemapping(true);
  child->addSubtreeRemapping("k", "other");
  child->set("k", 9);
  EXPECT_EQ(parent->get<int>("other"), 9);
  EXPECT_EQ(parent->getEntry("k"), nullptr);
}

TEST(BlackboardAutoremap, ResolvesThroughSeveralLevels) {
  auto root = Blackboard::create();
  auto mid = Blackboard::create(root);
  auto leaf = Blackboard::create(mid);
  mid->enableAutoRemapping(true);
  leaf->addSubtreeRemapping("x", "y");
  leaf->set("x", 3);
  EXPECT_EQ(root->get<int>("y"), 3);
  EXPECT_EQ(leaf->getEntry("x"), root->getEntry("y"));
}

TEST(BlackboardRootPrefix, WritesAndReadsRoot_WhenKeyStartsWithAt) {
  auto root = Blackboard::create();
  auto mid = Blackboard::create(root);
  auto leaf = Blackboard::create(mid);
  leaf->set("@global", 7);
  EXPECT_EQ(root->get<int>("global"), 7);
  EXPECT_EQ(leaf->get<int>("@global"), 7);
  EXPECT_FALSE(hasKey(*leaf, "global"));
  EXPECT_FALSE(hasKey(*mid, "global"));
  root->set("r", 1);
  EXPECT_EQ(leaf->getEntry("@r"), root->getEntry("r"));
}

TEST(BlackboardRootPrefix, CreatesEntryInRoot_WhenCreateEntryWithAt) {
  auto root = Blackboard::create();
  auto child = Blackboard::create(root);
  child->createEntry("@decl", TypeInfo::Create<int>());
  ASSERT_NE(root->entryInfo("decl"), nullptr);
  EXPECT_EQ(root->entryInfo("decl")->type(), std::type_index(typeid(int)));
}

TEST(BlackboardRootPrefix, ThrowsLogicError_WhenAtUsedTwice) {
  auto root = Blackboard::create();
  auto child = Blackboard::create(root);
  try {
    child->createEntry("@@x", TypeInfo::Create<int>());
    FAIL() << "expected LogicError";
  } catch (const BT::LogicError& e) {
    EXPECT_NE(std::string(e.what()).find("Character '@' used multiple times in the key"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(child->createEntry("@a@b", TypeInfo::Create<int>()), BT::LogicError);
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

TEST(BlackboardSet, TypesDeclaredEntry_WhenFirstWriteAfterUntypedCreate) {
  auto bb = Blackboard::create();
  bb->createEntry("k", TypeInfo());
  bb->set("k", 2.5);
  EXPECT_EQ(bb->entryInfo("k")->type(), std::type_index(typeid(double)));
  EXPECT_THROW(bb->set("k", Point{}), BT::LogicError);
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

//---------------------------------------------------------------- cloneInto

TEST(BlackboardCloneInto, CopiesEntriesAndRemovesExtraOnes) {
  auto src = Blackboard::create();
  src->set("a", 1);
  src->set("b", std::string("two"));
  auto dst = Blackboard::create();
  dst->set("b", std::string("old"));
  dst->set("c", 3.0);

  src->cloneInto(*dst);

  EXPECT_EQ(dst->get<int>("a"), 1);
  EXPECT_EQ(dst->get<std::string>("b"), "two");
  EXPECT_EQ(dst->getEntry("c"), nullptr);
  EXPECT_EQ(dst->getKeys().size(), 2u);
  EXPECT_EQ(dst->entryInfo("a")->type(), std::type_index(typeid(int)));
}

TEST(BlackboardCloneInto, BumpsSequenceOfExistingEntryAndStartsNewAtZero) {
  auto src = Blackboard::create();
  src->set("a", 1);
  src->set("b", 2);
  auto dst = Blackboard::create();
  dst->set("b", 5);  // seq 1
  src->cloneInto(*dst);
  EXPECT_EQ(dst->getEntry("b")->sequence_id, 2u);
  EXPECT_EQ(dst->getEntry("a")->sequence_id, 0u);
}

TEST(BlackboardCloneInto, CopiesValuesNotEntries) {
  auto src = Blackboard::create();
  src->set("a", 1);
  auto dst = Blackboard::create();
  src->cloneInto(*dst);
  EXPECT_NE(src->getEntry("a"), dst->getEntry("a"));
  src->set("a", 2);
  EXPECT_EQ(dst->get<int>("a"), 1);
}

TEST(BlackboardCloneInto, KeepsDestinationRemappingAndParent) {
  auto dst_parent = Blackboard::create();
  auto dst = Blackboard::create(dst_parent);
  dst->addSubtreeRemapping("r", "outer");
  auto src = Blackboard::create();
  src->set("a", 1);
  BT::BlackboardClone(*src, *dst);
  EXPECT_EQ(dst->parent(), dst_parent);
  dst->set("r", 4);
  EXPECT_EQ(dst_parent->get<int>("outer"), 4);
  EXPECT_EQ(dst->get<int>("a"), 1);
}

//---------------------------------------------------------------- backup / restore

TEST(BlackboardBackup, RestoresEverySubtreeBlackboard_WhenTreeModified) {
  BT::BehaviorTreeFactory factory;
  factory.registerBehaviorTreeFromText(canopy_test::mainTree(
      R"(<Sequence><Script code="a:=1"/><SubTree ID="Sub"/></Sequence>)",
      R"(<BehaviorTree ID="Sub"><Script code="b:=2"/></BehaviorTree>)"));
  auto tree = factory.createTree("Main");
  ASSERT_EQ(tree.subtrees.size(), 2u);
  tree.subtrees[0]->blackboard->set("x", 10);
  tree.subtrees[1]->blackboard->set("y", std::string("before"));

  auto backup = BT::BlackboardBackup(tree);
  ASSERT_EQ(backup.size(), 2u);
  EXPECT_EQ(backup[0]->get<int>("x"), 10);
  EXPECT_EQ(backup[1]->get<std::string>("y"), "before");

  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  tree.subtrees[0]->blackboard->set("x", 20);
  tree.subtrees[1]->blackboard->set("y", std::string("after"));
  EXPECT_EQ(tree.subtrees[0]->blackboard->get<int>("a"), 1);

  BT::BlackboardRestore(backup, tree);
  EXPECT_EQ(tree.subtrees[0]->blackboard->get<int>("x"), 10);
  EXPECT_EQ(tree.subtrees[1]->blackboard->get<std::string>("y"), "before");
  EXPECT_EQ(tree.subtrees[0]->blackboard->getEntry("a"), nullptr);
  EXPECT_EQ(tree.subtrees[1]->blackboard->getEntry("b"), nullptr);
}

//---------------------------------------------------------------- threads

TEST(BlackboardThreads, KeepsValuesConsistent_WhenTwoThreadsSetAndGet) {
  auto bb = Blackboard::create();
  bb->set("shared", 0);
  constexpr int kRounds = 2000;
  std::atomic<int> bad_reads{0};
  auto worker = [&](const std::string& own_key, int base) {
    for (int i = 0; i < kRounds; ++i) {
      bb->set(own_key, base + i);
      if (bb->get<int>(own_key) != base + i) {
        bad_reads++;
      }
      bb->set("shared", i);
      const int shared = bb->get<int>("shared");
      if (shared < 0 || shared >= kRounds) {
        bad_reads++;
      }
      (void)bb->getKeys();
    }
  };
  std::thread t1(worker, "one", 0);
  std::thread t2(worker, "two", 100000);
  t1.join();
  t2.join();
  EXPECT_EQ(bad_reads.load(), 0);
  EXPECT_EQ(bb->get<int>("one"), kRounds - 1);
  EXPECT_EQ(bb->get<int>("two"), 100000 + kRounds - 1);
  auto stamped = bb->getStamped<int>("shared");
  ASSERT_TRUE(stamped.has_value());
  EXPECT_EQ(stamped->stamp.seq, 1u + 2u * kRounds);
}

TEST(BlackboardThreads, CreatesEachKeyOnce_WhenTwoThreadsWriteNewKeys) {
  auto bb = Blackboard::create();
  constexpr int kKeys = 300;
  auto worker = [&]() {
    for (int i = 0; i < kKeys; ++i) {
      bb->set("k" + std::to_string(i), i);
    }
  };
  std::thread t1(worker);
  std::thread t2(worker);
  t1.join();
  t2.join();
  EXPECT_EQ(bb->getKeys().size(), static_cast<size_t>(kKeys));
  for (int i = 0; i < kKeys; ++i) {
    auto stamped = bb->getStamped<int>("k" + std::to_string(i));
    ASSERT_TRUE(stamped.has_value());
    EXPECT_EQ(stamped->value, i);
    EXPECT_EQ(stamped->stamp.seq, 2u);
  }
}

}  // namespace
