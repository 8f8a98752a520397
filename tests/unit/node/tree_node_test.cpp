// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// TreeNode: statuses, the IDLE rule, exception wrapping, observers and the
// injected tick callbacks.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::mainTree;
using canopy_test::SyncAction;

namespace {

class ReturnsIdle : public BT::ConditionNode {
 public:
  ReturnsIdle(const std::string& name, const BT::NodeConfig& config)
      : BT::ConditionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return NodeStatus::IDLE; }
};

class Thrower : public BT::SyncActionNode {
 public:
  Thrower(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override { throw std::out_of_range("the original problem"); }
};

class RunningSync : public BT::SyncActionNode {
 public:
  RunningSync(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return NodeStatus::RUNNING; }
};

BT::BehaviorTreeFactory makeFactory() {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.registerNodeType<ReturnsIdle>("ReturnsIdle");
  factory.registerNodeType<Thrower>("Thrower");
  factory.registerNodeType<RunningSync>("RunningSync");
  return factory;
}

}  // namespace

TEST(NodeStatusHelpers, ActiveAndCompleted_MatchTheSpec) {
  EXPECT_FALSE(BT::isStatusActive(NodeStatus::IDLE));
  EXPECT_FALSE(BT::isStatusActive(NodeStatus::SKIPPED));
  EXPECT_TRUE(BT::isStatusActive(NodeStatus::RUNNING));
  EXPECT_TRUE(BT::isStatusActive(NodeStatus::SUCCESS));
  EXPECT_TRUE(BT::isStatusCompleted(NodeStatus::FAILURE));
  EXPECT_FALSE(BT::isStatusCompleted(NodeStatus::RUNNING));
  EXPECT_EQ(static_cast<int>(NodeStatus::SKIPPED), 4);
}

TEST(TreeNode, TickReturningIdle_ThrowsNamingTheNode) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<ReturnsIdle name="lazy"/>)"));
  try {
    tree.tickOnce();
    FAIL() << "expected an exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_NE(std::string(err.what()).find("Node [lazy]: you are not allowed to set manually "
                                           "the status to IDLE"),
              std::string::npos)
        << err.what();
  }
}

TEST(TreeNode, ExceptionInTick_IsWrappedWithPathAndOriginalKept) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <SyncAction name="first"/>
      <RetryUntilSuccessful num_attempts="2"><Thrower name="thrower"/></RetryUntilSuccessful>
    </Sequence>)"));
  try {
    tree.tickOnce();
    FAIL() << "expected NodeExecutionError";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_name, "thrower");
    EXPECT_EQ(err.failedNode().registration_name, "Thrower");
    EXPECT_EQ(err.originalMessage(), "the original problem");
    EXPECT_EQ(std::string(err.what()),
              "Exception in node 'thrower' [Thrower]: the original problem");
    ASSERT_TRUE(err.originalException());
    EXPECT_THROW(std::rethrow_exception(err.originalException()), std::out_of_range);
  }
}

TEST(TreeNode, ExceptionInSubtree_PathHasSubtreePrefix) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" name="subtree_call"/>)",
      R"(<BehaviorTree ID="Sub"><Thrower name="subtree_thrower"/></BehaviorTree>)"));
  try {
    tree.tickOnce();
    FAIL() << "expected NodeExecutionError";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_path, "subtree_call/subtree_thrower");
  }
}

TEST(TreeNode, AfterAnException_HaltTreeResetsAndTheTreeTicksAgain) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <AsyncAction name="async"/>
      <SyncAction name="later"/>
    </Sequence>)"));
  auto* async = canopy_test::findNode<AsyncAction>(tree, "async");
  auto* later = canopy_test::findNode<SyncAction>(tree, "later");
  // tick 1: async RUNNING -> root RUNNING
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  // haltTree: async halted once, everything IDLE
  tree.haltTree();
  EXPECT_EQ(async->halts, 1);
  EXPECT_EQ(async->status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  // tick 2: async starts again (a second onStart), then succeeds with later
  async->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(async->starts, 2);
  EXPECT_EQ(later->ticks, 1);
}

TEST(SyncActionNode, ReturningRunning_Throws) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<RunningSync/>)"));
  // At the root the LogicError reaches the caller unwrapped.
  EXPECT_THROW(tree.tickOnce(), BT::LogicError);

  auto wrapped = factory.createTreeFromText(mainTree(R"(<Sequence><RunningSync/></Sequence>)"));
  // Under a parent it is wrapped by the parent.
  EXPECT_THROW(wrapped.tickOnce(), BT::NodeExecutionError);
}

TEST(TreeNode, StatusSubscription_SeesTransitionsAndEndsWhenDropped) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="a"/>)"));
  std::vector<std::pair<NodeStatus, NodeStatus>> seen;
  auto subscriber = tree.rootNode()->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode& node, NodeStatus prev, NodeStatus next) {
        EXPECT_EQ(node.name(), "a");
        seen.emplace_back(prev, next);
      });
  // tick: IDLE->SUCCESS, then the tick loop resets the root SUCCESS->IDLE
  tree.tickOnce();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], std::make_pair(NodeStatus::IDLE, NodeStatus::SUCCESS));
  EXPECT_EQ(seen[1], std::make_pair(NodeStatus::SUCCESS, NodeStatus::IDLE));
  subscriber.reset();
  tree.tickOnce();
  EXPECT_EQ(seen.size(), 2u);
}

TEST(TreeNode, WaitValidStatus_ReturnsWhenAnotherThreadTicks) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<AsyncAction name="a"/>)"));
  BT::TreeNode* root = tree.rootNode();
  std::atomic<bool> started{false};
  NodeStatus observed = NodeStatus::IDLE;
  std::thread waiter([&] {
    started = true;
    observed = root->waitValidStatus();
  });
  while (!started) {
    std::this_thread::yield();
  }
  tree.tickExactlyOnce();
  waiter.join();
  EXPECT_EQ(observed, NodeStatus::RUNNING);
  tree.haltTree();
}

TEST(TreeNode, PreTickCallback_SubstitutesTheResult) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="a"/>)"));
  auto* action = canopy_test::findNode<SyncAction>(tree, "a");
  action->setPreTickFunction([](BT::TreeNode&) { return NodeStatus::FAILURE; });
  // tick: the callback answers FAILURE, the node's tick() is not called
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(action->ticks, 0);
  // a RUNNING/IDLE answer means "no substitution"
  action->setPreTickFunction([](BT::TreeNode&) { return NodeStatus::IDLE; });
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(action->ticks, 1);
}

TEST(TreeNode, PostTickAndMonitorCallbacks_SeeTheRealResult) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="a"/>)"));
  auto* action = canopy_test::findNode<SyncAction>(tree, "a");
  NodeStatus monitored = NodeStatus::IDLE;
  action->setTickMonitorCallback(
      [&](BT::TreeNode&, NodeStatus status, std::chrono::microseconds) { monitored = status; });
  action->setPostTickFunction([](BT::TreeNode&, NodeStatus) { return NodeStatus::FAILURE; });
  // tick: tick() says SUCCESS (seen by the monitor), the post-tick hook says FAILURE
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(monitored, NodeStatus::SUCCESS);
}

TEST(TreeNode, Accessors_ReportNameIdUidAndPath) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <SyncAction name="a"/>
      <SyncAction/>
    </Sequence>)"));
  const BT::TreeNode* root = tree.rootNode();
  EXPECT_EQ(root->name(), "Sequence");
  EXPECT_EQ(root->registrationName(), "Sequence");
  EXPECT_EQ(root->UID(), 1);
  EXPECT_EQ(root->fullPath(), "Sequence::1");
  EXPECT_EQ(root->type(), BT::NodeType::CONTROL);
  const auto nodes = tree.getNodesByPath<SyncAction>("*");
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_EQ(nodes[0]->fullPath(), "a");
  EXPECT_EQ(nodes[1]->fullPath(), "SyncAction::3");
  EXPECT_TRUE(root->requiresWakeUp());
  EXPECT_TRUE(root->isHalted());
}

TEST(TreeNode, NodeBuiltByHand_WorksWithoutATree) {
  BT::NodeConfig config;
  SyncAction action("manual", config);
  EXPECT_FALSE(action.requiresWakeUp());
  EXPECT_EQ(action.executeTick(), NodeStatus::SUCCESS);
  EXPECT_EQ(action.status(), NodeStatus::SUCCESS);
  action.emitWakeUpSignal();  // no tree: a no-op
  EXPECT_EQ(action.ticks, 1);
}

TEST(TreeNode, SetRegistrationID_AcceptsAViewOfItsOwnID) {
  SyncAction node("node", BT::NodeConfig{});
  node.setRegistrationID("MyLongerRegistrationID");  // on the heap (over 15 characters)
  node.setRegistrationID(node.registrationName());
  EXPECT_EQ(node.registrationName(), "MyLongerRegistrationID");
  node.setRegistrationID(BT::StringView(node.registrationName()).substr(2, 6));
  EXPECT_EQ(node.registrationName(), "Longer");
  node.setRegistrationID(BT::StringView(node.registrationName()).substr(6));  // empty, at the end
  EXPECT_EQ(node.registrationName(), "");
  node.setRegistrationID("Short");
  node.setRegistrationID(BT::StringView(node.registrationName()).substr(1));  // in the SSO buffer
  EXPECT_EQ(node.registrationName(), "hort");
}
