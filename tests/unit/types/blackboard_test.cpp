// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Blackboard (spec 04 §6): entries, sequence ids, the access helpers,
// cloneInto, Backup/Restore and a concurrency smoke test. Lookup through
// parents: blackboard_remapping_test.cpp; type rules of createEntry and
// set<T>: blackboard_type_rules_test.cpp.
#include "behaviortree_cpp/blackboard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <iterator>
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

TEST(BlackboardGetAnyLocked, AssignReplacesTheValueWhateverItsType) {
  // 04 §3: a value that is not an Any makes a new Any; it was converted into
  // the old one, so 2.5 into an int entry threw.
  auto bb = Blackboard::create();
  bb->set("i", 5);
  {
    auto locked = bb->getAnyLocked("i");
    locked.assign(2.5);
    EXPECT_TRUE(locked->isType<double>());
    EXPECT_EQ(locked->cast<double>(), 2.5);
    locked.assign(std::string("hi"));
    EXPECT_TRUE(locked->isType<std::string>());
    locked.assign(BT::Any(7));  // an Any is assigned as it is
    EXPECT_TRUE(locked->isType<int>());
  }
  EXPECT_EQ(bb->get<int>("i"), 7);
}

// Locking an entry again on the thread that holds it through a LockedPtr
// throws (it waited forever before); another thread still waits its turn.
TEST(BlackboardGetAnyLocked, ThrowsInsteadOfDeadlocking_WhenTheHolderLocksTheEntryAgain) {
  auto bb = Blackboard::create();
  bb->set("k", 1);
  {
    auto locked = bb->getAnyLocked("k");
    try {
      (void)bb->get<int>("k");
      FAIL() << "no exception";
    } catch (const BT::LogicError& error) {
      EXPECT_NE(std::string(error.what()).find("already locked by this thread"),
                std::string::npos)
          << error.what();
    }
    std::atomic<bool> read{false};
    std::thread other([&] {
      EXPECT_EQ(bb->get<int>("k"), 2);  // waits for the LockedPtr to go
      read = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_FALSE(read.load());
    locked.assign(2);
    locked = {};  // unlocks
    other.join();
    EXPECT_TRUE(read.load());
  }
  EXPECT_EQ(bb->get<int>("k"), 2);  // the lock is free again, on this thread too
}

namespace {
/// Holds its output's locked content, then writes the port: a misuse.
class RelocksItsPort : public BT::SyncActionNode {
 public:
  RelocksItsPort(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::BidirectionalPort<int>("value")}; }
  BT::NodeStatus tick() override {
    auto held = getLockedPortContent("value");
    (void)setOutput("value", 3);
    return BT::NodeStatus::SUCCESS;
  }
};
}  // namespace

TEST(BlackboardGetAnyLocked, NamesTheNode_WhenATickWritesThePortItHoldsLocked) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<RelocksItsPort>("RelocksItsPort");
  auto bb = Blackboard::create();
  bb->set("v", 1);
  auto tree = factory.createTreeFromText(
      canopy_test::mainTree("<RelocksItsPort name=\"relock\" value=\"{v}\"/>"), bb);
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& error) {
    EXPECT_NE(std::string(error.what()).find("relock"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("already locked by this thread"),
              std::string::npos)
        << error.what();
  }
  EXPECT_EQ(bb->get<int>("v"), 1);  // the held lock was released by the throw
}

namespace {
/// Holds its input's locked content, then reads the port: the same misuse.
class RereadsItsPort : public BT::SyncActionNode {
 public:
  RereadsItsPort(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("value")}; }
  BT::NodeStatus tick() override {
    auto held = getLockedPortContent("value");
    read = getInput<int>("value");
    return BT::NodeStatus::SUCCESS;
  }
  BT::Expected<int> read = 0;
};
}  // namespace

// getInput returns what reading an entry throws as its error (04 §3), but
// not this: it is a misuse of the lock, thrown (docs/compat.md).
TEST(BlackboardGetAnyLocked, GetInputOfThePortATickHoldsLocked_Throws) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<RereadsItsPort>("RereadsItsPort");
  auto bb = Blackboard::create();
  bb->set("v", 1);
  auto tree = factory.createTreeFromText(
      canopy_test::mainTree("<RereadsItsPort name=\"reread\" value=\"{v}\"/>"), bb);
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& error) {
    EXPECT_NE(std::string(error.what()).find("already locked by this thread"),
              std::string::npos)
        << error.what();
  }
  EXPECT_EQ(bb->get<int>("v"), 1);
}

TEST(BlackboardSet, NamesTheKey_WhenAStringCannotBeConvertedToTheEntrysType) {
  auto bb = Blackboard::create();
  bb->set("i", 5);
  try {
    bb->set("i", std::string("xyz"));
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("Blackboard::set(i): ", 0), 0u) << message;
    EXPECT_NE(message.find("Can't convert string [xyz]"), std::string::npos) << message;
  }
  EXPECT_EQ(bb->get<int>("i"), 5);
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

// getKeys() returns views of the map's own key strings. A key that
// cloneInto keeps must keep its string (4.x edits dst's map in place); a
// new map freed every name, and ASan caught the views reading freed memory.
TEST(BlackboardCloneInto, KeepsTheNamesOfKeysItKeepsForGetKeysViews) {
  auto src = Blackboard::create();
  src->set("kept_one_long_enough_for_the_heap", 1);
  src->set("kept_two_long_enough_for_the_heap", 2);
  src->set("added", 3);
  auto dst = Blackboard::create();
  dst->set("kept_one_long_enough_for_the_heap", 10);
  dst->set("kept_two_long_enough_for_the_heap", 20);
  dst->set("removed", 30);
  const std::vector<BT::StringView> before = dst->getKeys();
  // The view of "removed" goes stale, as in 4.x: it is not read after.
  std::vector<BT::StringView> kept_views;
  std::copy_if(before.begin(), before.end(), std::back_inserter(kept_views),
               [](BT::StringView key) { return key != "removed"; });

  src->cloneInto(*dst);

  std::vector<std::string> kept(kept_views.begin(), kept_views.end());
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<std::string>{"kept_one_long_enough_for_the_heap",
                                            "kept_two_long_enough_for_the_heap"}));
  std::vector<std::string> after;
  for (const BT::StringView key : dst->getKeys()) {
    after.emplace_back(key);
  }
  std::sort(after.begin(), after.end());
  EXPECT_EQ(after, (std::vector<std::string>{"added", "kept_one_long_enough_for_the_heap",
                                             "kept_two_long_enough_for_the_heap"}));
  EXPECT_EQ(dst->get<int>("kept_one_long_enough_for_the_heap"), 1);
  EXPECT_EQ(dst->get<int>("added"), 3);
  EXPECT_EQ(dst->getEntry("removed"), nullptr);
}

// An entry named "" (or the root's "", "@") could be read by no port and
// would only collect what a mistyped key wrote.
TEST(Blackboard, RefusesToCreateAnEntryWithAnEmptyKey) {
  auto root = Blackboard::create();
  auto child = Blackboard::create(root);
  for (const std::string key : {"", "@"}) {
    try {
      child->set(key, 1);
      ADD_FAILURE() << "no exception for [" << key << "]";
    } catch (const BT::LogicError& err) {
      EXPECT_EQ(std::string(err.what()),
                "Blackboard: the key [" + key + "] is empty: an entry needs a name");
    }
    EXPECT_THROW(child->createEntry(key, TypeInfo::Create<int>()), BT::LogicError) << key;
  }
  EXPECT_TRUE(root->getKeys().empty());
  EXPECT_TRUE(child->getKeys().empty());
  EXPECT_EQ(child->getEntry(""), nullptr);
  EXPECT_EQ(child->getEntry("@"), nullptr);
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

// A set() of a new key whose entry another thread creates at that moment
// with a type: the value goes through the type's checks. It was stored
// unchecked (an int entry holding the string "abc", and every later write
// of an int failed with "Any::copyInto fails").
TEST(BlackboardThreads, KeepsADeclaredType_WhenASetRacesACreateEntry) {
  auto bb = Blackboard::create();
  constexpr int kKeys = 20000;
  // Both threads start on each key together: the one that finds the other
  // ahead races nothing.
  std::atomic<int> arrived{0};
  const auto together = [&arrived](int round) {
    arrived.fetch_add(1);
    while (arrived.load() < 2 * round) {
      std::this_thread::yield();
    }
  };
  std::thread creator([&] {
    for (int i = 0; i < kKeys; ++i) {
      together(i + 1);
      try {
        bb->createEntry("k" + std::to_string(i), BT::TypeInfo::Create<int>());
      } catch (const std::exception&) {
        // the string came first: the entry is not retyped
      }
    }
  });
  std::thread writer([&] {
    for (int i = 0; i < kKeys; ++i) {
      together(i + 1);
      try {
        bb->set("k" + std::to_string(i), std::string("abc"));
      } catch (const BT::RuntimeError&) {
        // the int entry came first: "abc" is no int
      }
    }
  });
  creator.join();
  writer.join();
  int unchecked = 0;
  for (int i = 0; i < kKeys; ++i) {
    auto entry = bb->getEntry("k" + std::to_string(i));
    ASSERT_NE(entry, nullptr);
    if (entry->info.type() == typeid(int) && !entry->value.empty() &&
        entry->value.type() != typeid(int)) {
      unchecked++;
    }
  }
  EXPECT_EQ(unchecked, 0);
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
