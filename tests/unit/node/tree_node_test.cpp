// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// TreeNode: statuses, the IDLE rule, exception wrapping, observers and the
// injected tick callbacks.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/controls/sequence_node.h"
#include "behaviortree_cpp/decorators/inverter_node.h"
#include "behaviortree_cpp/decorators/repeat_node.h"
#include "behaviortree_cpp/utils/signal.h"
#include "behaviortree_cpp/utils/wakeup_signal.hpp"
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

// A subscriber that notifies again (changes the node's status from its
// callback) while an expired subscription is pruned: notify compacted the
// list during its loop, and the nested prune made the outer loop copy the
// next subscriber over a live one, which never heard anything again.
TEST(Signal, ANestedNotifyThatPrunes_LosesNoSubscriberAndNoCall) {
  BT::Signal<int> signal;
  std::vector<int> c_saw;
  std::vector<int> d_saw;
  auto expired = signal.subscribe([](int) {});
  auto c = signal.subscribe([&](int value) {
    c_saw.push_back(value);
    if (value == 1) {
      signal.notify(2);
    }
  });
  auto d = signal.subscribe([&](int value) { d_saw.push_back(value); });
  expired.reset();
  signal.notify(1);
  signal.notify(3);
  EXPECT_EQ(c_saw, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(d_saw, (std::vector<int>{2, 1, 3}));
}

// One callback subscribed twice: the loop finds its own entry again, not
// the other copy (which made it skip the entries in between).
TEST(Signal, ANestedNotifyThatPrunes_KeepsItsPlaceWhenACallbackIsSubscribedTwice) {
  BT::Signal<int> signal;
  std::vector<std::string> calls;
  auto expired_1 = signal.subscribe([](int) {});
  auto expired_2 = signal.subscribe([](int) {});
  auto a = signal.subscribe([&](int value) {
    calls.push_back("A" + std::to_string(value));
    if (value == 1) {
      signal.notify(2);
    }
  });
  auto b =
      signal.subscribe([&](int value) { calls.push_back("B" + std::to_string(value)); });
  signal.subscribe(a);
  expired_1.reset();
  expired_2.reset();
  signal.notify(1);
  EXPECT_EQ(calls, (std::vector<std::string>{"A1", "A2", "B2", "A2", "B1", "A1", "A2",
                                             "B2", "A2"}));
}

// A subscriber that throws kept the call from the ones after it (4.10):
// now they are all called, and the first error is thrown after the last.
TEST(Signal, ASubscriberThatThrowsKeepsTheCallFromNobody_TheFirstErrorIsThrown) {
  BT::Signal<int> signal;
  std::vector<std::string> calls;
  auto expired = signal.subscribe([](int) {});
  auto a = signal.subscribe([&](int value) {
    calls.push_back("A" + std::to_string(value));
    throw std::out_of_range("first");
  });
  auto b = signal.subscribe([&](int value) {
    calls.push_back("B" + std::to_string(value));
    throw std::runtime_error("second");
  });
  auto c =
      signal.subscribe([&](int value) { calls.push_back("C" + std::to_string(value)); });
  expired.reset();
  try {
    signal.notify(1);
    FAIL() << "no exception";
  } catch (const std::out_of_range& err) {
    EXPECT_STREQ(err.what(), "first");
  }
  EXPECT_EQ(calls, (std::vector<std::string>{"A1", "B1", "C1"}));
  a.reset();
  b.reset();
  signal.notify(2);  // the expired ones were pruned after the calls; C alone is left
  EXPECT_EQ(calls, (std::vector<std::string>{"A1", "B1", "C1", "C2"}));
  EXPECT_TRUE(signal.hasSubscribers());
}

// Through a tree: the second subscriber of a node sees the change the first
// one threw on, and the tick's caller gets the first one's error.
TEST(TreeNode,
     StatusSubscription_AThrowingSubscriberKeepsTheChangeFromNoOtherSubscriber) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess name="x"/>)"));
  BT::TreeNode* node = tree.rootNode();
  std::vector<NodeStatus> second_saw;
  auto first = node->subscribeToStatusChange(
      [](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
        if (status == NodeStatus::SUCCESS) {
          throw std::runtime_error("first subscriber");
        }
      });
  auto second = node->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
        second_saw.push_back(status);
      });
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const std::exception& err) {
    EXPECT_NE(std::string(err.what()).find("first subscriber"), std::string::npos)
        << err.what();
  }
  ASSERT_FALSE(second_saw.empty());
  EXPECT_EQ(second_saw.front(), NodeStatus::SUCCESS);
}

TEST(TreeNode, StatusSubscription_ASubscriberThatHaltsTheTreeKeepsItsSubscription) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<AsyncAction name="x"/>)"));
  BT::TreeNode* node = tree.rootNode();
  std::vector<NodeStatus> c_saw;
  std::vector<NodeStatus> d_saw;
  auto expired = node->subscribeToStatusChange(
      [](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus) {});
  auto c = node->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus next) {
        c_saw.push_back(next);
        if (next == NodeStatus::RUNNING) {
          tree.haltTree();  // RUNNING -> IDLE, told from inside this call
        }
      });
  auto d =
      node->subscribeToStatusChange([&](BT::TimePoint, const BT::TreeNode&, NodeStatus,
                                        NodeStatus next) { d_saw.push_back(next); });
  expired.reset();
  tree.tickOnce();
  tree.tickOnce();
  const std::vector<NodeStatus> twice{NodeStatus::RUNNING, NodeStatus::IDLE,
                                      NodeStatus::RUNNING, NodeStatus::IDLE};
  EXPECT_EQ(c_saw, twice);
  // D hears the halt (told first, from inside C) before the tick's RUNNING.
  EXPECT_EQ(d_saw, (std::vector<NodeStatus>{NodeStatus::IDLE, NodeStatus::RUNNING,
                                            NodeStatus::IDLE, NodeStatus::RUNNING}));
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

//---------------------------------------------------------------- misuse found by an audit

namespace {
std::shared_ptr<BT::TreeNode> keepNode(BT::Tree& tree, const std::string& name) {
  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      if (node->name() == name) {
        return node;
      }
    }
  }
  return nullptr;
}
}  // namespace

// A control or decorator node held past its tree loses the children that
// are freed with it (their pointers would dangle): ticking it is defined.
TEST(KeptNodes, LoseTheChildrenFreedWithTheirTree) {
  BT::BehaviorTreeFactory factory;
  std::shared_ptr<BT::TreeNode> sequence;
  std::shared_ptr<BT::TreeNode> inverter;
  std::shared_ptr<BT::TreeNode> kept_child;
  {
    auto tree = factory.createTreeFromText(mainTree(
        "<Sequence name=\"seq\"><AlwaysSuccess name=\"a\"/><AlwaysFailure name=\"kept\"/>"
        "<Inverter name=\"inv\"><AlwaysSuccess name=\"b\"/></Inverter></Sequence>"));
    sequence = keepNode(tree, "seq");
    inverter = keepNode(tree, "inv");
    kept_child = keepNode(tree, "kept");
    ASSERT_TRUE(sequence && inverter && kept_child);
  }
  auto& control = static_cast<BT::ControlNode&>(*sequence);
  // Of its three children only the one also held survives (and the
  // Inverter, held too).
  ASSERT_EQ(control.childrenCount(), 2u);
  EXPECT_EQ(control.child(0), kept_child.get());
  EXPECT_EQ(control.child(1), inverter.get());
  EXPECT_EQ(static_cast<BT::DecoratorNode&>(*inverter).child(), nullptr);
  // The Sequence ticks its surviving child (AlwaysFailure) and stops there.
  EXPECT_EQ(sequence->executeTick(), NodeStatus::FAILURE);
  try {
    inverter->executeTick();
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& error) {  // wraps the LogicError
    EXPECT_NE(std::string(error.what()).find("Decorator [inv] has no child to tick"),
              std::string::npos)
        << error.what();
  }
}

TEST(ManualNodes, RefuseANullChild_AndADecoratorWithoutOneThrowsWhenTicked) {
  BT::SequenceNode sequence("seq");
  EXPECT_THROW(sequence.addChild(nullptr), BT::LogicError);
  EXPECT_EQ(sequence.childrenCount(), 0u);
  BT::InverterNode inverter("inv");
  EXPECT_THROW(inverter.setChild(nullptr), BT::LogicError);
  // executeTick() wraps the LogicError into a NodeExecutionError naming the node.
  EXPECT_THROW(inverter.executeTick(), BT::NodeExecutionError);
  BT::RepeatNode repeat("rep", 2);
  EXPECT_THROW(repeat.executeTick(), BT::NodeExecutionError);
  // As the child of a parent: the parent's tick reports it, naming the decorator.
  sequence.addChild(&inverter);
  try {
    sequence.executeTick();
    FAIL() << "no exception";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("Decorator [inv] has no child to tick"),
              std::string::npos)
        << error.what();
  }
}

TEST(BlackboardRestore, RefusesANullBlackboardInTheBackup) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree("<AlwaysSuccess/>"));
  std::vector<BT::Blackboard::Ptr> backup(tree.subtrees.size());
  EXPECT_THROW(BT::BlackboardRestore(backup, tree), std::logic_error);
}

// Durations near their type's maximum are "forever", without the overflow
// that converting or adding them to a clock would be.
TEST(TreeSleep, TakesTheLongestDurationsWithoutOverflow) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree("<AlwaysSuccess/>"));
  std::thread waker([&tree] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    tree.emitWakeUpSignal();
  });
  EXPECT_TRUE(tree.sleep(std::chrono::system_clock::duration::max()));
  waker.join();
  BT::WakeUpSignal signal;
  std::thread emitter([&signal] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    signal.emitSignal();
  });
  EXPECT_TRUE(signal.waitFor(std::chrono::microseconds::max()));
  emitter.join();
  // A tick period of milliseconds::max(): the Sleep node's timer wakes the
  // tree, which then completes.
  auto sleeping = factory.createTreeFromText(mainTree("<Sleep msec=\"20\"/>"));
  EXPECT_EQ(sleeping.tickWhileRunning(std::chrono::milliseconds::max()), NodeStatus::SUCCESS);
}

// An empty tree has no root: visiting it says so (4.10's text spoke of a
// null child, which misled).
TEST(EmptyTree, VisitingItSaysItHasNoRoot) {
  BT::Tree tree;
  try {
    tree.applyVisitor([](const BT::TreeNode*) {});
    FAIL() << "no exception";
  } catch (const BT::LogicError& error) {
    EXPECT_NE(std::string(error.what()).find("The tree has no root node"), std::string::npos)
        << error.what();
  }
}

namespace {
/// RUNNING until halted; its halt throws.
class ThrowsOnHalt : public BT::StatefulActionNode {
 public:
  ThrowsOnHalt(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return NodeStatus::RUNNING; }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  void onHalted() override { throw std::runtime_error("halt boom"); }
};

/// RUNNING until halted; counts its halts.
class CountsHalts : public BT::StatefulActionNode {
 public:
  CountsHalts(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return NodeStatus::RUNNING; }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  void onHalted() override { halts++; }
  int halts = 0;
};

BT::NodeStatus statusOf(BT::Tree& tree, const std::string& name) {
  return canopy_test::findNode<BT::TreeNode>(tree, name)->status();
}
}  // namespace

// A halt that throws is reported once: the node that threw is set IDLE, the
// nodes after it are still halted, and the tree ends IDLE (before, every
// later haltTree threw again and the sibling kept running).
TEST(ThrowingHalt, IsReportedOnce_AndTheRestOfTheTreeIsStillHalted) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ThrowsOnHalt>("ThrowsOnHalt");
  factory.registerNodeType<CountsHalts>("CountsHalts");
  auto tree = factory.createTreeFromText(mainTree(
      "<Parallel success_count=\"2\"><ThrowsOnHalt name=\"thrower\"/>"
      "<CountsHalts name=\"counter\"/></Parallel>"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  auto* counter = canopy_test::findNode<CountsHalts>(tree, "counter");
  try {
    tree.haltTree();
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("halt boom"), std::string::npos) << error.what();
  }
  EXPECT_EQ(counter->halts, 1);
  EXPECT_EQ(statusOf(tree, "thrower"), NodeStatus::IDLE);
  EXPECT_EQ(statusOf(tree, "counter"), NodeStatus::IDLE);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  EXPECT_NO_THROW(tree.haltTree());
  EXPECT_EQ(counter->halts, 1);
}

// An observer that throws on the reset after a halt that threw: the halt's
// error reaches the caller (the first error wins, as among observers); the
// observer's replaced it.
TEST(ThrowingHalt, AnObserversErrorOnTheResetAfterIt_DoesNotReplaceIt) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ThrowsOnHalt>("ThrowsOnHalt");
  auto tree = factory.createTreeFromText(mainTree("<ThrowsOnHalt name=\"thrower\"/>"));
  auto subscription = tree.rootNode()->subscribeToStatusChange(
      [](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus now) {
        if (now == NodeStatus::IDLE) {
          throw std::runtime_error("observer failed");
        }
      });
  ASSERT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  try {
    tree.rootNode()->haltNode();
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "halt boom");
  }
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
}

// The same in a reactive parent's reset sweep: the tick that halts the
// child reports the exception, the next tick does not.
TEST(ThrowingHalt, InAReactiveSequencesResetIsReportedOnce) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ThrowsOnHalt>("ThrowsOnHalt");
  factory.registerNodeType<CountsHalts>("CountsHalts");
  auto bb = BT::Blackboard::create();
  bb->set("go", true);
  auto tree = factory.createTreeFromText(
      mainTree("<ReactiveSequence><ScriptCondition code=\"go\"/>"
               "<Parallel success_count=\"2\"><ThrowsOnHalt name=\"thrower\"/>"
               "<CountsHalts name=\"counter\"/></Parallel></ReactiveSequence>"),
      bb);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb->set("go", false);
  EXPECT_ANY_THROW(tree.tickOnce());
  EXPECT_EQ(statusOf(tree, "thrower"), NodeStatus::IDLE);
  EXPECT_EQ(statusOf(tree, "counter"), NodeStatus::IDLE);
  EXPECT_EQ(canopy_test::findNode<CountsHalts>(tree, "counter")->halts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

// A status subscriber that throws when its node goes IDLE: the exception
// reaches the caller of haltTree() or of the tick whose reactive reset halts
// the node, as in 4.x (the reset was noexcept, so the process terminated).
TEST(ThrowingObserver, OnTheTransitionToIdle_ReachesTheCaller) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<CountsHalts>("CountsHalts");
  auto bb = BT::Blackboard::create();
  bb->set("go", true);
  auto tree = factory.createTreeFromText(
      mainTree("<ReactiveSequence><ScriptCondition code=\"go\"/>"
               "<CountsHalts name=\"watched\"/></ReactiveSequence>"),
      bb);
  auto* watched = canopy_test::findNode<CountsHalts>(tree, "watched");
  auto subscription = watched->subscribeToStatusChange(
      [](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus now) {
        if (now == NodeStatus::IDLE) {
          throw std::runtime_error("observer failed");
        }
      });
  ASSERT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_ANY_THROW(tree.haltTree());
  EXPECT_EQ(watched->status(), NodeStatus::IDLE);
  EXPECT_EQ(watched->halts, 1);

  ASSERT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb->set("go", false);
  try {
    tree.tickOnce();
    FAIL() << "no exception";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("observer failed"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(watched->status(), NodeStatus::IDLE);
  EXPECT_EQ(watched->halts, 2);
  subscription.reset();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

// The same where a decorator resets the child that has just completed
// (Inverter, ForceSuccess, ForceFailure, RunOnce): that reset was noexcept too.
TEST(ThrowingObserver, OnADecoratorsResetOfItsCompletedChild_ReachesTheCaller) {
  for (const char* decorator : {"Inverter", "ForceSuccess", "ForceFailure"}) {
    SCOPED_TRACE(decorator);
    BT::BehaviorTreeFactory factory;
    auto tree = factory.createTreeFromText(mainTree(std::string("<") + decorator +
                                                    "><AlwaysSuccess name=\"watched\"/></" +
                                                    decorator + ">"));
    auto* watched = canopy_test::findNode<BT::TreeNode>(tree, "watched");
    auto subscription = watched->subscribeToStatusChange(
        [](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus now) {
          if (now == NodeStatus::IDLE) {
            throw std::runtime_error("observer failed");
          }
        });
    EXPECT_ANY_THROW(tree.tickOnce());
    EXPECT_EQ(watched->status(), NodeStatus::IDLE);
    subscription.reset();
    EXPECT_NE(tree.tickOnce(), NodeStatus::RUNNING);
  }
}

namespace {
/// RUNNING from onStart(); SKIPPED from onRunning(); counts its halts.
class SkipsWhileRunning : public BT::StatefulActionNode {
 public:
  SkipsWhileRunning(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override {
    starts++;
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override { return NodeStatus::SKIPPED; }
  void onHalted() override {
    halts++;
    halt_was_requested = isHaltRequested();
    if (throw_on_halt) {
      throw std::runtime_error("cannot stop");
    }
  }
  int starts = 0;
  int halts = 0;
  bool halt_was_requested = false;
  bool throw_on_halt = false;
};
}  // namespace

// A StatefulActionNode whose onRunning() returns SKIPPED is left IDLE, as
// every node that returns SKIPPED (docs/compat.md), and what its onStart()
// began is stopped: onHalted() runs then, once. 4.x left it RUNNING and its
// parent's reset halted it; left IDLE without a halt, the work went on.
TEST(StatefulActionNode, SkippedFromOnRunning_IsHaltedOnceAndLeftIdle) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<SkipsWhileRunning>("SkipsWhileRunning");
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><SkipsWhileRunning name=\"s\" _onHalted=\"stopped += 1\"/>"
               "<AlwaysSuccess/></Sequence>"));
  tree.rootBlackboard()->set("stopped", 0);
  auto* node = canopy_test::findNode<SkipsWhileRunning>(tree, "s");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->halts, 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);  // passed over
  EXPECT_EQ(node->halts, 1);
  EXPECT_TRUE(node->halt_was_requested);
  EXPECT_EQ(node->status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("stopped"), 1);  // as 4.x's reset ran it
  // The next run starts it anew; the halt is not repeated by a reset.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->starts, 2);
  tree.haltTree();
  EXPECT_EQ(node->halts, 2);
}

// Its onHalted() throwing there still ends the run: the error reaches the
// caller and the node is IDLE, so the next tick starts it anew instead of
// calling onRunning() on work already stopped.
TEST(StatefulActionNode, SkippedFromOnRunning_AThrowingHaltStillEndsTheRun) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<SkipsWhileRunning>("SkipsWhileRunning");
  auto tree = factory.createTreeFromText(mainTree("<SkipsWhileRunning name=\"s\"/>"));
  auto* node = canopy_test::findNode<SkipsWhileRunning>(tree, "s");
  node->throw_on_halt = true;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_THROW(tree.tickExactlyOnce(), std::exception);
  EXPECT_EQ(node->status(), NodeStatus::IDLE);
  node->throw_on_halt = false;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->starts, 2);
  EXPECT_EQ(node->halts, 1);
}
