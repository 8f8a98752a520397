// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The Tree API: the three tick functions, sleeping and waking, halting,
// visiting, lookup by path, snapshots, moves.
#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include "behaviortree_cpp/behavior_tree.h"
#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::mainTree;
using canopy_test::SyncAction;

namespace {

BT::BehaviorTreeFactory makeFactory() {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  return factory;
}

}  // namespace

TEST(TreeTick, ExactlyOnce_StopsAtEachSynchronousStepOfSequenceWithMemory) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <SequenceWithMemory>
      <AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/>
    </SequenceWithMemory>)"));
  // tick 1: child 1 done, yield -> RUNNING; tick 2: child 2 -> RUNNING; tick 3: SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST(TreeTick, Once_ReticksWhileWokenUp) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <SequenceWithMemory>
      <AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/>
    </SequenceWithMemory>)"));
  // one logical tick: the wake-up signal makes the loop re-tick until done
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);  // completed root is reset
}

TEST(TreeTick, WhileRunning_TicksAnAsyncActionUntilItCompletes) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<AsyncAction name="a"/>)"));
  auto* action = canopy_test::findNode<AsyncAction>(tree, "a");
  // ticks 1-2: RUNNING; tick 3: the post-tick hook turns the result into SUCCESS
  int ticks = 0;
  action->setPostTickFunction([&](BT::TreeNode&, NodeStatus status) {
    return ++ticks == 3 ? NodeStatus::SUCCESS : status;
  });
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(ticks, 3);
  EXPECT_EQ(action->starts, 1);
  EXPECT_EQ(action->runnings, 2);
}

TEST(TreeTick, EmptyTree_Throws) {
  BT::Tree tree;
  EXPECT_EQ(tree.rootNode(), nullptr);
  EXPECT_EQ(tree.rootBlackboard(), nullptr);
  EXPECT_THROW(tree.tickOnce(), BT::RuntimeError);
}

TEST(TreeSleep, WakeUpSignal_EndsTheSleepEarly) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<AsyncAction/>)"));
  std::thread waker([&tree] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    tree.emitWakeUpSignal();
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(tree.sleep(std::chrono::seconds(30)));
  waker.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  // No pending signal: a short sleep times out.
  EXPECT_FALSE(tree.sleep(std::chrono::milliseconds(1)));
}

TEST(TreeSleep, SignalEmittedBeforeTheWait_IsNotLost) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<AsyncAction/>)"));
  tree.emitWakeUpSignal();
  EXPECT_TRUE(tree.sleep(std::chrono::seconds(30)));
}

TEST(TreeHalt, HaltTree_HaltsOnlyRunningNodesAndLeavesAllIdle) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Parallel success_count="-1">
      <AsyncAction name="running"/>
      <AsyncAction name="done"/>
    </Parallel>)"));
  auto* running = canopy_test::findNode<AsyncAction>(tree, "running");
  auto* done = canopy_test::findNode<AsyncAction>(tree, "done");
  done->result = NodeStatus::SUCCESS;
  // tick 1: running RUNNING, done SUCCESS -> Parallel RUNNING
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(done->status(), NodeStatus::SUCCESS);
  tree.haltTree();
  EXPECT_EQ(running->halts, 1);
  EXPECT_EQ(done->halts, 0);  // it was not running
  tree.applyVisitor([](const BT::TreeNode* node) { EXPECT_EQ(node->status(), NodeStatus::IDLE); });
}

TEST(TreeHalt, DestroyingATreeWithRunningNodes_HaltsThem) {
  int halts = 0;
  {
    auto factory = makeFactory();
    auto tree = factory.createTreeFromText(mainTree(R"(<AsyncAction name="a"/>)"));
    auto* action = canopy_test::findNode<AsyncAction>(tree, "a");
    tree.tickOnce();
    auto subscriber = action->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode&, NodeStatus prev, NodeStatus next) {
          if (prev == NodeStatus::RUNNING && next == NodeStatus::IDLE) {
            halts++;
          }
        });
    tree = BT::Tree();  // move-assigning an empty tree destroys the old one
    EXPECT_EQ(halts, 1);
  }
  EXPECT_EQ(halts, 1);
}

TEST(TreeVisit, ApplyVisitor_IsPreOrderThroughSubtrees) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence name="root">
      <SyncAction name="a"/>
      <SubTree ID="Sub" name="sub"/>
      <SyncAction name="d"/>
    </Sequence>)",
                                                  R"(<BehaviorTree ID="Sub">
      <Inverter name="b"><SyncAction name="c"/></Inverter>
    </BehaviorTree>)"));
  std::vector<std::string> names;
  tree.applyVisitor([&](const BT::TreeNode* node) { names.push_back(node->name()); });
  EXPECT_EQ(names, (std::vector<std::string>{"root", "a", "sub", "b", "c", "d"}));
  ASSERT_EQ(tree.subtrees.size(), 2u);
  EXPECT_EQ(tree.subtrees[1]->instance_name, "sub");
  EXPECT_EQ(tree.subtrees[1]->tree_ID, "Sub");
  EXPECT_EQ(tree.subtrees[1]->nodes.front()->name(), "b");
}

TEST(TreeVisit, ConstVisitorRefusesADecoratorWithoutChild_TheOtherSkipsIt) {
  // 06 §2: as in 4.x, only the const applyRecursiveVisitor throws there.
  BT::InverterNode lonely("lonely");
  std::vector<std::string> seen;
  try {
    BT::applyRecursiveVisitor(static_cast<const BT::TreeNode*>(&lonely),
                              [&](const BT::TreeNode* node) { seen.push_back(node->name()); });
    FAIL() << "no exception";
  } catch (const BT::LogicError& error) {
    EXPECT_STREQ(error.what(), "One of the children of a DecoratorNode or ControlNode is nullptr");
  }
  EXPECT_EQ(seen, std::vector<std::string>{"lonely"});
  seen.clear();
  BT::applyRecursiveVisitor(static_cast<BT::TreeNode*>(&lonely),
                            [&](BT::TreeNode* node) { seen.push_back(node->name()); });
  EXPECT_EQ(seen, std::vector<std::string>{"lonely"});
}

TEST(TreeVisit, GetNodesByPath_MatchesWildcardsAndType) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence name="root">
      <SubTree ID="Sub" name="left"/>
      <SubTree ID="Sub" name="right"/>
    </Sequence>)",
                                                  R"(<BehaviorTree ID="Sub">
      <SyncAction name="move"/>
    </BehaviorTree>)"));
  EXPECT_EQ(tree.getNodesByPath("*/move").size(), 2u);
  EXPECT_EQ(tree.getNodesByPath("left/mov?").size(), 1u);
  EXPECT_EQ(tree.getNodesByPath<BT::ControlNode>("*").size(), 1u);
  EXPECT_TRUE(tree.getNodesByPath("nothing").empty());
}

TEST(TreeVisit, PrintTreeRecursively_IndentsByDepth) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence name="root"><Inverter name="inv"><SyncAction name="x"/></Inverter></Sequence>)"));
  std::ostringstream out;
  BT::printTreeRecursively(tree.rootNode(), out);
  EXPECT_EQ(out.str(), "----------------\nroot\n   inv\n      x\n----------------\n");
}

TEST(TreeVisit, StatusSnapshot_ListsUidAndStatusInPreOrder) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><AsyncAction name="a"/><SyncAction name="b"/></Sequence>)"));
  tree.tickOnce();
  BT::SerializedTreeStatus snapshot;
  BT::buildSerializedStatusSnapshot(tree.rootNode(), snapshot);
  ASSERT_EQ(snapshot.size(), 3u);
  EXPECT_EQ(snapshot[0], std::make_pair(uint16_t(1), uint8_t(NodeStatus::RUNNING)));
  EXPECT_EQ(snapshot[1], std::make_pair(uint16_t(2), uint8_t(NodeStatus::RUNNING)));
  EXPECT_EQ(snapshot[2], std::make_pair(uint16_t(3), uint8_t(NodeStatus::IDLE)));
}

TEST(TreeMove, MovedTree_TicksLikeTheOriginal) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<AsyncAction name="a"/>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  BT::Tree moved(std::move(tree));
  auto* action = canopy_test::findNode<AsyncAction>(moved, "a");
  ASSERT_NE(action, nullptr);
  action->result = NodeStatus::SUCCESS;
  EXPECT_EQ(moved.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(action->runnings, 1);
  ASSERT_NE(moved.wakeUpSignal(), nullptr);
}

TEST(TreeBlackboard, RootBlackboard_IsTheOnePassedToCreateTree) {
  auto factory = makeFactory();
  auto bb = BT::Blackboard::create();
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction/>)"), bb);
  EXPECT_EQ(tree.rootBlackboard(), bb);
}

TEST(FreeFunctions, WildcardMatch_MatchesTheWholeStringAsSubstitutionRulesDo) {
  // 06 §2 lists it among behavior_tree.h's free functions; it was missing.
  EXPECT_TRUE(BT::WildcardMatch("a/b::3", "a/*"));
  EXPECT_TRUE(BT::WildcardMatch("Main/door", "*/do?r"));
  EXPECT_FALSE(BT::WildcardMatch("Main/door", "door"));  // whole string, not a substring
  EXPECT_FALSE(BT::WildcardMatch("abc", "a?"));
  EXPECT_TRUE(BT::WildcardMatch("", "*"));
}

TEST(FreeFunctions, WildcardMatch_AStarInTheTextIsAnOrdinaryCharacter) {
  // A node may be named "*wip*" (05 §8). The pattern's '*' met the text's '*'
  // and was taken as that literal character: "*" did not match "*wip*", and
  // getNodesByPath("sub/*") and a substitution rule "sub/*" missed "sub/*todo".
  EXPECT_TRUE(BT::WildcardMatch("*wip*", "*"));
  EXPECT_TRUE(BT::WildcardMatch("sub/*todo", "sub/*"));
  EXPECT_TRUE(BT::WildcardMatch("*/", "*"));
  EXPECT_TRUE(BT::WildcardMatch("a/*ab", "*/*b"));
  EXPECT_TRUE(BT::WildcardMatch("x*y", "x?y"));
  EXPECT_FALSE(BT::WildcardMatch("*wip", "*wip*x"));
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(R"(<root BTCPP_format="4" main_tree_to_execute="M">
      <BehaviorTree ID="M"><Sequence><AlwaysSuccess name="*wip*"/>
        <SubTree ID="S" name="sub"/></Sequence></BehaviorTree>
      <BehaviorTree ID="S"><AlwaysSuccess name="*todo"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.getNodesByPath<BT::TreeNode>("*").size(), 4u);
  ASSERT_EQ(tree.getNodesByPath<BT::TreeNode>("sub/*").size(), 1u);
  EXPECT_EQ(tree.getNodesByPath<BT::TreeNode>("sub/*").front()->name(), "*todo");
}
