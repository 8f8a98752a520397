// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Blackboard lookup through parents (spec 04 §6): subtree remapping,
// autoremap and the '@' root prefix.
#include "behaviortree_cpp/blackboard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <typeindex>

namespace {

using BT::Blackboard;
using BT::TypeInfo;

bool hasKey(const Blackboard& bb, const std::string& key) {
  auto keys = bb.getKeys();
  return std::find(keys.begin(), keys.end(), BT::StringView(key)) != keys.end();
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

}  // namespace

// The epoch comes with the entry, read under the owner's lock (what the
// resolved ports and scripts compare later to notice a removal).
TEST(BlackboardEntryLookup, ReturnsTheOwnersEpoch_ThroughARemapping) {
  auto parent = BT::Blackboard::create();
  auto child = BT::Blackboard::create(parent);
  child->addSubtreeRemapping("inner", "outer");
  parent->set("outer", 1);
  parent->set("other", 2);
  parent->unset("other");  // the parent's epoch is no longer the child's
  ASSERT_NE(parent->structureEpoch(), child->structureEpoch());

  BT::Blackboard::Ptr owner;
  uint64_t epoch = 12345;
  auto entry = child->getEntryWithOwner("inner", &owner, &epoch);
  ASSERT_TRUE(entry);
  EXPECT_EQ(owner, parent);
  EXPECT_EQ(epoch, parent->structureEpoch());
  parent->unset("outer");
  EXPECT_NE(epoch, parent->structureEpoch());  // the removal shows

  uint64_t untouched = 7;
  EXPECT_FALSE(child->getEntryWithOwner("inner", &owner, &untouched));
  EXPECT_EQ(untouched, 7u);  // no entry: no epoch
}
