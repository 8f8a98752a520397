// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Parents tick known node kinds inline (src/node/inline_tick.h). What users
// wrote must still run: an executeTick() override, a decorator that forgets
// to reset its child, observers attached after creation.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::mainTree;

int g_override_calls = 0;

// A user leaf that overrides executeTick (allowed in 4.x): must be called.
class CountingExecute : public BT::SyncActionNode {
 public:
  CountingExecute(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus executeTick() override {
    g_override_calls++;
    return BT::SyncActionNode::executeTick();
  }
  BT::NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

// A user decorator that returns its child's result and never resets it.
class Forgetful : public BT::DecoratorNode {
 public:
  Forgetful(const std::string& name, const BT::NodeConfig& config)
      : BT::DecoratorNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return child()->executeTick(); }
};

class InlineTick : public ::testing::Test {
 protected:
  void SetUp() override {
    g_override_calls = 0;
    factory.registerNodeType<CountingExecute>("CountingExecute");
    factory.registerNodeType<Forgetful>("Forgetful");
    factory.registerNodeType<canopy_test::SyncAction>("Leaf");
  }
  BT::BehaviorTreeFactory factory;
};

TEST_F(InlineTick, AnExecuteTickOverrideIsCalledByEveryParent) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <CountingExecute/>
      <Fallback><Inverter><CountingExecute/></Inverter><CountingExecute/></Fallback>
      <ReactiveSequence><CountingExecute/></ReactiveSequence>
      <Parallel success_count="1"><CountingExecute/></Parallel>
    </Sequence>)"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(g_override_calls, 5);
}

TEST_F(InlineTick, AForgetfulDecoratorStillLeavesItsChildIdle) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence><Forgetful><Leaf name="leaf"/></Forgetful><Leaf/></Sequence>)"));
  BT::TreeNode* leaf = nullptr;
  tree.applyVisitor([&](BT::TreeNode* node) {
    if (node->name() == "leaf") {
      leaf = node;
    }
  });
  ASSERT_NE(leaf, nullptr);
  // Observe the child's transitions: it must go back to IDLE after SUCCESS.
  std::vector<NodeStatus> seen;
  auto subscription = leaf->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
        seen.push_back(status);
      });
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(leaf->status(), NodeStatus::IDLE);
  const std::vector<NodeStatus> expected = {NodeStatus::SUCCESS, NodeStatus::IDLE};
  EXPECT_EQ(seen, expected);
}

// A user decorator that does not reset its child keeps the virtual
// executeTick() (whose safety net resets the child) also when it has
// pre-conditions, which send other nodes to the scripted inline path.
TEST_F(InlineTick, AForgetfulDecoratorWithScriptsStillLeavesItsChildIdle) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence><Forgetful _skipIf="false"><Leaf name="leaf"/></Forgetful><Leaf/></Sequence>)"));
  BT::TreeNode* leaf = nullptr;
  tree.applyVisitor([&](BT::TreeNode* node) {
    if (node->name() == "leaf") {
      leaf = node;
    }
  });
  ASSERT_NE(leaf, nullptr);
  for (int tick = 0; tick < 2; tick++) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(leaf->status(), NodeStatus::IDLE) << tick;
  }
}

TEST_F(InlineTick, ObserversAttachedAfterCreationSeeInlineTickedNodes) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence><Leaf/><Inverter><ForceFailure><Leaf/></ForceFailure></Inverter></Sequence>)"));
  std::vector<std::string> transitions;
  std::vector<BT::TreeNode::StatusChangeSubscriber> subscriptions;
  tree.applyVisitor([&](BT::TreeNode* node) {
    subscriptions.push_back(node->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode& changed, NodeStatus, NodeStatus status) {
          transitions.push_back(changed.registrationName() + ":" + BT::toStr(status));
        }));
  });
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  const std::vector<std::string> expected = {
      "Sequence:RUNNING",     "Leaf:SUCCESS",      "Inverter:RUNNING",
      "ForceFailure:RUNNING", "Leaf:SUCCESS",      "Leaf:IDLE",
      "ForceFailure:FAILURE", "ForceFailure:IDLE", "Inverter:SUCCESS",
      "Leaf:IDLE",            "Inverter:IDLE",     "Sequence:SUCCESS",
      "Sequence:IDLE"};
  EXPECT_EQ(transitions, expected);
}

// The reset sweeps store IDLE without testing the status first; an
// observer must still see only real changes (a skipped child, left IDLE by
// its own tick, gets no IDLE -> IDLE), and the root's reset after each tick.
TEST_F(InlineTick, ResetSweepsNotifyOnlyRealChanges) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence><Leaf name="skipped" _skipIf="true"/><Leaf name="ticked"/></Sequence>)"));
  std::vector<std::string> transitions;
  std::vector<BT::TreeNode::StatusChangeSubscriber> subscriptions;
  tree.applyVisitor([&](BT::TreeNode* node) {
    subscriptions.push_back(node->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode& changed, NodeStatus prev, NodeStatus status) {
          EXPECT_NE(prev, status) << changed.name();
          transitions.push_back(changed.name() + ":" + BT::toStr(status));
        }));
  });
  for (int tick = 0; tick < 2; ++tick) {
    transitions.clear();
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
    const std::vector<std::string> expected = {"Sequence:RUNNING", "ticked:SUCCESS",
                                               "ticked:IDLE", "Sequence:SUCCESS",
                                               "Sequence:IDLE"};
    EXPECT_EQ(transitions, expected) << "tick " << tick;
  }
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
}

}  // namespace
