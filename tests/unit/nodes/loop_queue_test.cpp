// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// LoopInt / LoopBool / LoopDouble / LoopString (spec 03 §4.10) and the
// header-only PopFromQueue / QueueSize actions (spec 03 §6).
#include <gtest/gtest.h>

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "behaviortree_cpp/actions/pop_from_queue.hpp"
#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/decorators/loop_node.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::mainTree;
using canopy_test::SyncAction;

class LoopFixture : public ::testing::Test {
 protected:
  LoopFixture() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<BT::PopFromQueue<int>>("PopFromQueueInt");
    factory.registerNodeType<BT::QueueSize<int>>("QueueSizeInt");
  }

  BT::Tree create(const std::string& body) {
    return factory.createTreeFromText(mainTree(body), bb);
  }

  BT::BehaviorTreeFactory factory;
  BT::Blackboard::Ptr bb = BT::Blackboard::create();
};

void expectNodeError(const std::function<void()>& fn, const std::string& failed_node,
                     const std::string& text) {
  try {
    fn();
    ADD_FAILURE() << "no exception thrown";
  } catch (const BT::NodeExecutionError& e) {
    EXPECT_EQ(e.failedNode().node_name, failed_node) << e.what();
    EXPECT_NE(e.originalMessage().find(text), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected NodeExecutionError, got: " << e.what();
  }
}

using LoopInt = LoopFixture;
using LoopBool = LoopFixture;
using LoopDouble = LoopFixture;
using LoopString = LoopFixture;
using PopFromQueue = LoopFixture;
using QueueSize = LoopFixture;

// ----------------------------------------------------------------- LoopInt

TEST_F(LoopInt, PopsEachLiteralItemThenReturnsIfEmpty_WhenQueueIsLiteral) {
  auto tree = create(
      R"(<LoopInt name="loop" queue="1;2;3" value="{v}"><SyncAction name="X"/>
          </LoopInt>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | loop    | value | X
  //  1   | RUNNING | 1     | SUCCESS -> IDLE
  //  2   | RUNNING | 2     | SUCCESS
  //  3   | RUNNING | 3     | SUCCESS
  //  4   | SUCCESS | 3     | not ticked (if_empty default)
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << i;
    EXPECT_EQ(bb->get<int>("v"), i);
    EXPECT_EQ(x->ticks, i);
    EXPECT_EQ(findNode<BT::TreeNode>(tree, "X")->status(), NodeStatus::IDLE);
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 3);
}

TEST_F(LoopInt, RestartsLiteralQueue_WhenReactivated) {
  auto tree = create(
      R"(<LoopInt name="loop" queue="1;2" value="{v}"><SyncAction name="X"/></LoopInt>)");
  // tick | loop    | value
  //  1-2 | RUNNING | 1, 2
  //  3   | SUCCESS | -
  //  4   | RUNNING | 1 (the literal queue is copied again)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 1);
}

TEST_F(LoopInt, ReturnsIfEmptyStatus_WhenQueueIsEmpty) {
  struct Row {
    std::string attr;
    NodeStatus expected;
  };
  for (const Row& row :
       {Row{"", NodeStatus::SUCCESS}, Row{" if_empty=\"FAILURE\"", NodeStatus::FAILURE},
        Row{" if_empty=\"SKIPPED\"", NodeStatus::SKIPPED}}) {
    auto bb2 = BT::Blackboard::create();
    bb2->set("q", std::vector<int>{});
    auto tree = factory.createTreeFromText(
        mainTree("<LoopInt name=\"loop\" queue=\"{q}\" value=\"{v}\"" + row.attr +
                 "><SyncAction name=\"X\"/></LoopInt>"),
        bb2);
    // tick | loop          | X
    //  1   | if_empty value | not ticked
    EXPECT_EQ(tree.tickExactlyOnce(), row.expected) << row.attr;
    EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 0);
  }
}

TEST_F(LoopInt, ReturnsIfEmptyAfterLastItem_WhenIfEmptyIsFailure) {
  auto tree = create(
      R"(<LoopInt name="loop" queue="7" value="{v}" if_empty="FAILURE">
          <SyncAction name="X"/></LoopInt>)");
  // tick | loop    | value | X
  //  1   | RUNNING | 7     | SUCCESS
  //  2   | FAILURE | -     | not ticked
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(LoopInt, StopsWithFailure_WhenChildFails) {
  auto tree = create(R"(
    <LoopInt name="loop" queue="1;2;3" value="{v}"><ScriptCondition code="v != 2"/>
        </LoopInt>)");
  // tick | loop    | value | child
  //  1   | RUNNING | 1     | SUCCESS
  //  2   | FAILURE | 2     | FAILURE
  //  3   | RUNNING | 1     | SUCCESS (new activation, fresh copy of the literal)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(bb->get<int>("v"), 2);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 1);
}

TEST_F(LoopInt, MovesToNextItem_WhenChildSkipped) {
  auto tree = create(R"(
    <LoopInt name="loop" queue="1;2;3" value="{v}">
        <SyncAction name="X" _skipIf="v == 2"/></LoopInt>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick | loop    | value | X
  //  1   | RUNNING | 1     | SUCCESS
  //  2   | RUNNING | 2     | SKIPPED
  //  3   | RUNNING | 3     | SUCCESS
  //  4   | SUCCESS | -     | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 2);
}

TEST_F(LoopInt, HoldsCurrentItem_WhenChildRunning) {
  auto tree = create(
      R"(<LoopInt name="loop" queue="1;2" value="{v}"><AsyncAction name="X"/>
          </LoopInt>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | loop    | value | X
  //  1   | RUNNING | 1     | RUNNING (onStart)
  //  2   | RUNNING | 1     | RUNNING (no pop while the child runs)
  //  3   | RUNNING | 1     | SUCCESS
  //  4   | RUNNING | 2     | SUCCESS (onStart)
  //  5   | SUCCESS | -     | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 1);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 2);
  EXPECT_EQ(x->starts, 2);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopInt, RestartsFromFirstItem_WhenHaltedWhileChildRunning) {
  auto tree = create(
      R"(<LoopInt name="loop" queue="1;2" value="{v}"><AsyncAction name="X"/>
          </LoopInt>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  x->result = NodeStatus::SUCCESS;
  // tick | loop    | value | X
  //  1   | RUNNING | 1     | SUCCESS
  //  2   | RUNNING | 2     | RUNNING
  // halt | IDLE    |       | halted
  //  3   | RUNNING | 1     | RUNNING  (queue copied afresh)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 2);
  tree.haltTree();
  EXPECT_EQ(x->halts, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 1);
}

TEST_F(LoopInt, CopiesVectorOnce_WhenEntryIsVector) {
  bb->set("q", std::vector<int>{4, 5, 6});
  auto tree = create(
      R"(<LoopInt name="loop" queue="{q}" value="{v}"><SyncAction name="X"/></LoopInt>)");
  // tick | q          | loop    | value
  //  1   | {4,5,6}    | RUNNING | 4
  //  2   | {9} (set)  | RUNNING | 5   (the copy made at activation is used)
  //  3   |            | RUNNING | 6
  //  4   |            | SUCCESS | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 4);
  EXPECT_EQ(bb->get<std::vector<int>>("q").size(), 3u);  // blackboard vector untouched
  bb->set("q", std::vector<int>{9});
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 5);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 6);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopInt, CopiesTheCurrentVector_WhenReactivated) {
  bb->set("q", std::vector<int>{4, 5});
  auto tree = create(
      R"(<LoopInt name="loop" queue="{q}" value="{v}"><SyncAction name="X"/></LoopInt>)");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  // The next activation copies the vector the entry holds then.
  bb->set("q", std::vector<int>{7});
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 7);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  // An empty vector: if_empty at once, every time.
  bb->set("q", std::vector<int>{});
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("v"), 7);
}

TEST_F(LoopInt, ConsumesBlackboardQueue_WhenEntryIsSharedQueue) {
  auto queue = std::make_shared<std::deque<int>>(std::deque<int>{7, 8});
  bb->set("q", queue);
  auto tree = create(
      R"(<LoopInt name="loop" queue="{q}" value="{v}"><SyncAction name="X"/></LoopInt>)");
  // tick | deque before | loop    | value | deque after
  //  1   | {7,8}        | RUNNING | 7     | {8}
  //  2   | {8,9} (push) | RUNNING | 8     | {9}
  //  3   | {9}          | RUNNING | 9     | {}
  //  4   | {}           | SUCCESS | -     | {}
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 7);
  EXPECT_EQ(queue->size(), 1u);
  queue->push_back(9);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 8);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 9);
  EXPECT_TRUE(queue->empty());
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopInt, ParsesList_WhenEntryIsString) {
  bb->set("q", std::string("3;4"));
  auto tree = create(
      R"(<LoopInt name="loop" queue="{q}" value="{v}"><SyncAction name="X"/></LoopInt>)");
  // tick | loop    | value
  //  1   | RUNNING | 3
  //  2   | RUNNING | 4
  //  3   | SUCCESS | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 3);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 4);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopInt, ThrowsRuntimeError_WhenEntryHasUnsupportedType) {
  bb->set("q", 5);
  auto tree =
      create(R"(<LoopInt name="loop" queue="{q}" value="{v}"><SyncAction/></LoopInt>)");
  // tick | loop
  //  1   | throws (wrapped RuntimeError)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "loop",
                  "LoopNode: port 'queue' must contain either SharedQueue<T>, "
                  "std::vector<T>, or a string");
}

TEST_F(LoopInt, Throws_WhenEntryNeverWritten) {
  auto tree = create(
      R"(<LoopInt name="loop" queue="{missing}" value="{v}"><SyncAction/></LoopInt>)");
  // tick | loop
  //  1   | throws ("Any::cast failed because it is empty", wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "loop",
                  "Any::cast failed because it is empty");
}

TEST_F(LoopInt, Throws_WhenIfEmptyIsAnEntryThatCannotBeRead) {
  // The port's default is SUCCESS; a remapped entry that is missing is an
  // error naming the port (it silently gave SUCCESS).
  bb->set("q", std::vector<int>{});
  auto tree = create(
      R"(<LoopInt name="loop" queue="{q}" if_empty="{st}" value="{v}"><SyncAction/></LoopInt>)");
  expectNodeError([&] { tree.tickExactlyOnce(); }, "loop",
                  "Missing parameter [if_empty] in LoopNode");
  bb->set("st", NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(LoopInt, ThrowsNamingTheNode_WhenBuiltByHandWithoutAChild) {
  BT::NodeConfig config;
  config.blackboard = BT::Blackboard::create();
  config.input_ports["queue"] = "1;2";
  BT::LoopNode<int> loop("loop", config);
  // It dereferenced a null child.
  try {
    loop.executeTick();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& error) {
    EXPECT_NE(std::string(error.what()).find("Decorator [loop] has no child to tick"),
              std::string::npos)
        << error.what();
  }
}

TEST_F(LoopInt, ThrowsLogicErrorAtCreation_WhenQueuePortMissing) {
  try {
    auto tree = create(R"(<LoopInt name="loop" value="{v}"><SyncAction/></LoopInt>)");
    ADD_FAILURE() << "tree created";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("[queue] not found"), std::string::npos)
        << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected std::logic_error, got: " << e.what();
  }
}

// ------------------------------------------------- LoopBool/Double/String

TEST_F(LoopBool, PopsEachItem_WhenQueueIsLiteral) {
  auto tree =
      create(R"(<LoopBool queue="true;false;1" value="{v}"><SyncAction/></LoopBool>)");
  // tick | loop    | value
  //  1-3 | RUNNING | true, false, true
  //  4   | SUCCESS | -
  for (bool expected : {true, false, true}) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(bb->get<bool>("v"), expected);
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopDouble, PopsEachItem_WhenQueueIsLiteral) {
  auto tree =
      create(R"(<LoopDouble queue="1.5;-2.25" value="{v}"><SyncAction/></LoopDouble>)");
  // tick | loop    | value
  //  1-2 | RUNNING | 1.5, -2.25
  //  3   | SUCCESS | -
  for (double expected : {1.5, -2.25}) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_DOUBLE_EQ(bb->get<double>("v"), expected);
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopDouble, CopiesVector_WhenEntryIsVector) {
  bb->set("q", std::vector<double>{0.5});
  auto tree = create(R"(<LoopDouble queue="{q}" value="{v}"><SyncAction/></LoopDouble>)");
  // tick | loop    | value
  //  1   | RUNNING | 0.5
  //  2   | SUCCESS | -
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_DOUBLE_EQ(bb->get<double>("v"), 0.5);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopString, PopsEachItem_WhenQueueIsLiteral) {
  auto tree =
      create(R"(<LoopString queue="a;bc;d" value="{v}"><SyncAction/></LoopString>)");
  // tick | loop    | value
  //  1-3 | RUNNING | "a", "bc", "d"
  //  4   | SUCCESS | -
  for (const char* expected : {"a", "bc", "d"}) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(bb->get<std::string>("v"), expected);
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopString, GivesEveryItemOnEachActivation_WhenEntryIsVectorOfLongStrings) {
  const std::string first(40, 'a');
  const std::string second(40, 'b');
  bb->set("q", std::vector<std::string>{first, second});
  auto tree = create(
      R"(<LoopString name="loop" queue="{q}" value="{v}"><SyncAction name="X"/></LoopString>)");
  for (int activation = 0; activation < 2; activation++) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(bb->get<std::string>("v"), first);
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(bb->get<std::string>("v"), second);
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  }
  // The items are taken from the loop's copy: the entry keeps them.
  EXPECT_EQ(bb->get<std::vector<std::string>>("q"),
            (std::vector<std::string>{first, second}));
}

TEST_F(LoopString, GivesEveryLiteralItemOnEachActivation) {
  auto tree = create(
      R"(<LoopString name="loop" queue="alpha;beta" value="{v}"><SyncAction name="X"/></LoopString>)");
  for (int activation = 0; activation < 2; activation++) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(bb->get<std::string>("v"), "alpha");
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(bb->get<std::string>("v"), "beta");
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  }
}

TEST_F(LoopString, ParsesTheEntrysCurrentText_OnEachActivation) {
  // The text is parsed over the previous loop's items: a shorter text after a
  // longer one gives only its own items, empty parts included, as splitString.
  bb->set("q", std::string("first item of a long plan;second item;;"));
  auto tree = create(
      R"(<LoopString name="loop" queue="{q}" value="{v}"><SyncAction name="X"/></LoopString>)");
  std::vector<std::string> seen;
  auto run = [&] {
    seen.clear();
    while (tree.tickExactlyOnce() == NodeStatus::RUNNING) {
      seen.push_back(bb->get<std::string>("v"));
    }
  };
  run();
  EXPECT_EQ(seen, (std::vector<std::string>{"first item of a long plan", "second item", ""}));
  bb->set("q", std::string("only;"));
  run();
  EXPECT_EQ(seen, (std::vector<std::string>{"only"}));
  bb->set("q", std::string(""));
  run();
  EXPECT_TRUE(seen.empty());
  bb->set("q", std::string("a;b;c;d"));
  run();
  EXPECT_EQ(seen, (std::vector<std::string>{"a", "b", "c", "d"}));
}

TEST_F(LoopString, ConsumesBlackboardQueue_WhenEntryIsSharedQueue) {
  auto queue =
      std::make_shared<std::deque<std::string>>(std::deque<std::string>{"x", "y"});
  bb->set("q", queue);
  auto tree = create(R"(<LoopString queue="{q}" value="{v}"><SyncAction/></LoopString>)");
  // tick | loop    | value | deque after
  //  1   | RUNNING | "x"   | {"y"}
  //  2   | RUNNING | "y"   | {}
  //  3   | SUCCESS | -     | {}
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<std::string>("v"), "x");
  EXPECT_EQ(queue->size(), 1u);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_TRUE(queue->empty());
}

// An item that records, when it is moved, whether the queue's entry is locked.
struct LockWitness {
  static inline BT::Blackboard::Entry* queue_entry = nullptr;
  static inline int moved_under_lock = 0;
  int id = 0;
  LockWitness() = default;
  explicit LockWitness(int item_id) : id(item_id) {}
  LockWitness(const LockWitness&) = default;
  LockWitness& operator=(const LockWitness&) = default;
  LockWitness(LockWitness&& other) noexcept : id(other.id) {
    if (queue_entry != nullptr && !queue_entry->entry_mutex.try_lock()) {
      moved_under_lock++;  // the entry's lock is held (single thread: by the loop)
    } else if (queue_entry != nullptr) {
      queue_entry->entry_mutex.unlock();
    }
  }
  LockWitness& operator=(LockWitness&&) = default;
};

// 03 §4.10: the item is taken off a SharedQueue entry under the entry's lock,
// which a producer pushing through getLockedPortContent and Groot2's
// blackboard dump take too (the deque was popped unlocked).
TEST_F(LoopFixture, PopsASharedQueueEntryUnderTheEntrysLock) {
  factory.registerNodeType<BT::LoopNode<LockWitness>>("LoopWitness");
  auto queue = std::make_shared<std::deque<LockWitness>>();
  for (int id = 1; id <= 3; id++) {
    queue->emplace_back(id);
  }
  bb->set("q", queue);
  LockWitness::queue_entry = bb->getEntry("q").get();
  LockWitness::moved_under_lock = 0;
  auto tree =
      create(R"(<LoopWitness queue="{q}" value="{v}"><SyncAction/></LoopWitness>)");
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  LockWitness::queue_entry = nullptr;
  EXPECT_TRUE(queue->empty());
  EXPECT_EQ(LockWitness::moved_under_lock, 3);  // each item, as it was taken off
  EXPECT_EQ(bb->get<LockWitness>("v").id, 3);
}

// ------------------------------------------------- PopFromQueue / QueueSize

TEST_F(PopFromQueue, PopsFrontItemThenFails_WhenQueueDrains) {
  auto queue = std::make_shared<BT::ProtectedQueue<int>>();
  queue->items = {10, 20};
  bb->set("pq", queue);
  auto tree = create(R"(<PopFromQueueInt queue="{pq}" popped_item="{out}"/>)");
  // tick | pop     | out | items
  //  1   | SUCCESS | 10  | {20}
  //  2   | SUCCESS | 20  | {}
  //  3   | FAILURE | 20  | {}
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("out"), 10);
  EXPECT_EQ(queue->items.size(), 1u);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("out"), 20);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(PopFromQueue, Fails_WhenQueueMissing) {
  auto tree = create(R"(<PopFromQueueInt queue="{pq}" popped_item="{out}"/>)");
  // tick | pop
  //  1   | FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(QueueSize, WritesSizeOrFails_WhenQueueNonEmptyOrEmpty) {
  auto queue = std::make_shared<BT::ProtectedQueue<int>>();
  queue->items = {1, 2, 3};
  bb->set("pq", queue);
  auto tree = create(R"(<QueueSizeInt queue="{pq}" size="{n}"/>)");
  // tick | size    | n
  //  1   | SUCCESS | 3
  //  2   | FAILURE | - (emptied)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("n"), 3);
  queue->items.clear();
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(QueueSize, Fails_WhenQueueMissing) {
  auto tree = create(R"(<QueueSizeInt queue="{pq}" size="{n}"/>)");
  // tick | size
  //  1   | FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

}  // namespace
