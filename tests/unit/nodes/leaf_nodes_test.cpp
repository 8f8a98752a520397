// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Leaf nodes (spec 03 §5, 02 §7, 07 §2-§3, §6): AlwaysSuccess/AlwaysFailure,
// SetBlackboard, UnsetBlackboard, WasEntryUpdated, the SyncActionNode RUNNING
// check, the StatefulActionNode callbacks, SimpleActionNode transitions and
// the NodeExecutionError wrapping of exceptions thrown by a tick.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_observer.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::mainTree;
using canopy_test::SyncAction;

/// Records isHaltRequested() as seen by each callback.
class HaltFlagAction : public BT::StatefulActionNode {
 public:
  HaltFlagAction(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override {
    seen.push_back(std::string("start:") + (isHaltRequested() ? "1" : "0"));
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override {
    seen.push_back(std::string("running:") + (isHaltRequested() ? "1" : "0"));
    return NodeStatus::RUNNING;
  }
  void onHalted() override {
    seen.push_back(std::string("halted:") + (isHaltRequested() ? "1" : "0"));
  }
  std::vector<std::string> seen;
};

/// A StatefulActionNode whose onStart / onRunning return configurable statuses.
class IdleReturningAction : public BT::StatefulActionNode {
 public:
  IdleReturningAction(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return start_result; }
  NodeStatus onRunning() override { return running_result; }
  void onHalted() override {}
  NodeStatus start_result = NodeStatus::IDLE;
  NodeStatus running_result = NodeStatus::IDLE;
};

class LeafFixture : public ::testing::Test {
 protected:
  LeafFixture() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<HaltFlagAction>("HaltFlagAction");
    factory.registerNodeType<IdleReturningAction>("IdleReturningAction");
    factory.registerSimpleAction(
        "Thrower", [](BT::TreeNode&) -> NodeStatus { throw std::runtime_error("boom"); });
  }

  BT::Tree create(const std::string& body, const std::string& extra = {}) {
    return factory.createTreeFromText(mainTree(body, extra), bb);
  }

  static NodeStatus status(BT::Tree& tree, const std::string& name) {
    auto* node = findNode<BT::TreeNode>(tree, name);
    EXPECT_NE(node, nullptr) << name;
    return node ? node->status() : NodeStatus::IDLE;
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

using AlwaysSuccess = LeafFixture;
using AlwaysFailure = LeafFixture;
using SetBlackboard = LeafFixture;
using UnsetBlackboard = LeafFixture;
using WasEntryUpdated = LeafFixture;
using SyncActionNode = LeafFixture;
using StatefulActionNode = LeafFixture;
using SimpleActionNode = LeafFixture;
using NodeExecutionError = LeafFixture;

// ------------------------------------------------- AlwaysSuccess / Failure

TEST_F(AlwaysSuccess, ReturnsSuccess_WhenTicked) {
  auto tree = create(R"(
    <Sequence><AlwaysSuccess name="ok"/><AsyncAction name="R"/></Sequence>)");
  // tick | Sequence | ok      | R
  //  1   | RUNNING  | SUCCESS | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "ok"), NodeStatus::SUCCESS);
  tree.haltTree();
}

TEST_F(AlwaysFailure, ReturnsFailure_WhenTicked) {
  auto tree =
      create(R"(<Fallback><AlwaysFailure name="ko"/><AsyncAction name="R"/></Fallback>)");
  // tick | Fallback | ko      | R
  //  1   | RUNNING  | FAILURE | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "ko"), NodeStatus::FAILURE);
  tree.haltTree();
  auto single = create(R"(<AlwaysFailure/>)");
  // tick | AlwaysFailure
  //  1   | FAILURE
  EXPECT_EQ(single.tickExactlyOnce(), NodeStatus::FAILURE);
}

// ----------------------------------------------------------- SetBlackboard

TEST_F(SetBlackboard, WritesLiteralString_WhenDestinationMissing) {
  auto tree = create(R"(<SetBlackboard value="hello" output_key="k"/>)");
  // tick | SetBlackboard | k
  //  1   | SUCCESS       | "hello"
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<std::string>("k"), "hello");
}

TEST_F(SetBlackboard, CopiesSourceEntryWithItsType_WhenValueIsPointer) {
  bb->set("src", 42);
  auto tree = create(R"(<SetBlackboard value="{src}" output_key="dst"/>)");
  // tick | SetBlackboard | dst
  //  1   | SUCCESS       | int 42
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("dst"), 42);
  ASSERT_NE(bb->entryInfo("dst"), nullptr);
  EXPECT_EQ(bb->entryInfo("dst")->type(), std::type_index(typeid(int)));
}

TEST_F(SetBlackboard, ConvertsString_WhenDestinationIsTyped) {
  bb->set("k", 1);
  auto tree = create(R"(<SetBlackboard value="42" output_key="k"/>)");
  // tick | SetBlackboard | k
  //  1   | SUCCESS       | int 42 (converted with the entry's converter)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("k"), 42);
}

TEST_F(SetBlackboard, OverwritesTextEntriesAndCountsTheWrite_WhenDestinationHoldsText) {
  // The in-place write of a literal into an entry that holds text: a string
  // entry keeps its type, an untyped one stays untyped, and each write is a
  // new version of the entry (what WasEntryUpdated and the loggers see).
  bb->createEntry("typed", BT::TypeInfo::Create<std::string>());
  bb->set("typed", std::string("idle"));
  bb->set("plain", std::string("off"));  // a std::string creates an untyped entry
  auto tree = create(R"(<Sequence>
      <SetBlackboard value="waiting for the docking station" output_key="typed"/>
      <SetBlackboard value="" output_key="plain"/></Sequence>)");
  const auto typed_before = bb->getEntry("typed")->sequence_id;
  const auto plain_before = bb->getEntry("plain")->sequence_id;
  // tick | typed                              | plain
  //  1   | "waiting for the docking station"  | ""
  //  2   | same text, second write            | same, second write
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<std::string>("typed"), "waiting for the docking station");
  EXPECT_EQ(bb->get<std::string>("plain"), "");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->getEntry("typed")->sequence_id, typed_before + 2);
  EXPECT_EQ(bb->getEntry("plain")->sequence_id, plain_before + 2);
  EXPECT_EQ(bb->entryInfo("typed")->type(), std::type_index(typeid(std::string)));
  EXPECT_FALSE(bb->entryInfo("plain")->isStronglyTyped());
}

TEST_F(SetBlackboard, ThrowsLogicError_WhenStringCannotBeConverted) {
  bb->set("k", 1);
  auto tree = create(R"(<SetBlackboard name="set" value="abc" output_key="k"/>)");
  // tick | set
  //  1   | throws "Can't convert string [abc] to type [int]: ..." (wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "set",
                  "Can't convert string [abc] to type [");
  EXPECT_EQ(bb->get<int>("k"), 1);
}

TEST_F(SetBlackboard, UsesEntryContentAsKey_WhenOutputKeyIsPointer) {
  bb->set("p", std::string("target"));
  auto tree = create(R"(<SetBlackboard value="v" output_key="{p}"/>)");
  // tick | SetBlackboard | target
  //  1   | SUCCESS       | "v"
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<std::string>("target"), "v");
}

TEST_F(SetBlackboard, ReturnsFailure_WhenSourceEntryIsEmpty) {
  bb->createEntry("src", BT::TypeInfo::Create<int>());
  auto tree = create(R"(<SetBlackboard value="{src}" output_key="dst"/>)");
  // tick | SetBlackboard
  //  1   | FAILURE (nothing to copy)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(SetBlackboard, ReturnsFailure_WhenSourceEntryOnlyCreatedByThePort) {
  auto tree = create(R"(<SetBlackboard name="set" value="{nope}" output_key="dst"/>)");
  // Tree creation creates the missing {nope} entry (empty) for the port.
  // tick | set
  //  1   | FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(SetBlackboard, ThrowsRuntimeError_WhenSourceEntryMissing) {
  auto tree = create(R"(<SetBlackboard name="set" value="{nope}" output_key="dst"/>)");
  bb->unset("nope");
  // tick | set
  //  1   | throws "Can't find the port referred by [value]" (wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "set",
                  "Can't find the port referred by [value]");
}

// --------------------------------------------------------- UnsetBlackboard

TEST_F(UnsetBlackboard, RemovesEntry_WhenKeyExists) {
  bb->set("k", 1);
  auto tree = create(R"(<UnsetBlackboard key="k"/>)");
  // tick | UnsetBlackboard | k
  //  1   | SUCCESS         | removed
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_FALSE(bb->getEntry("k")) << "k exists";
}

TEST_F(UnsetBlackboard, Succeeds_WhenKeyMissing) {
  auto tree = create(R"(<UnsetBlackboard key="nope"/>)");
  // tick | UnsetBlackboard
  //  1   | SUCCESS (no-op)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

// --------------------------------------------------------- WasEntryUpdated

TEST_F(WasEntryUpdated, ReturnsFailure_WhenEntryMissing) {
  auto tree = create(R"(<WasEntryUpdated entry="k"/>)");
  // tick | WasEntryUpdated
  //  1   | FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(WasEntryUpdated, SucceedsOncePerWrite_WhenEntryWritten) {
  for (const char* entry : {"k", "{k}"}) {
    auto bb2 = BT::Blackboard::create();
    bb2->set("k", 1);
    auto tree = factory.createTreeFromText(
        mainTree(std::string("<WasEntryUpdated entry=\"") + entry + "\"/>"), bb2);
    // tick | write | WasEntryUpdated
    //  1   | (k=1) | SUCCESS
    //  2   | -     | FAILURE
    //  3   | k=2   | SUCCESS
    //  4   | -     | FAILURE
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS) << entry;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE) << entry;
    bb2->set("k", 2);
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS) << entry;
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE) << entry;
  }
}

TEST_F(WasEntryUpdated, ThrowsLogicErrorAtCreation_WhenEntryPortMissing) {
  try {
    auto tree = create(R"(<WasEntryUpdated name="w"/>)");
    ADD_FAILURE() << "tree created";
  } catch (const BT::LogicError& e) {
    EXPECT_NE(std::string(e.what()).find("Missing port 'entry' in"), std::string::npos)
        << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected LogicError, got: " << e.what();
  }
}

// ---------------------------------------------------------- SyncActionNode

TEST_F(SyncActionNode, ThrowsRawLogicError_WhenRootReturnsRunning) {
  auto tree = create(R"(<SyncAction name="X"/>)");
  findNode<SyncAction>(tree, "X")->result = NodeStatus::RUNNING;
  // tick | X
  //  1   | RUNNING stored, then LogicError (not wrapped at the root)
  try {
    tree.tickExactlyOnce();
    ADD_FAILURE() << "no exception thrown";
  } catch (const BT::NodeExecutionError& e) {
    ADD_FAILURE() << "unexpectedly wrapped: " << e.what();
  } catch (const BT::LogicError& e) {
    EXPECT_NE(std::string(e.what()).find("SyncActionNode MUST never return RUNNING"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(SyncActionNode, ThrowsNodeExecutionErrorFromParent_WhenChildReturnsRunning) {
  auto tree = create(R"(<Sequence name="seq"><SyncAction name="X"/></Sequence>)");
  findNode<SyncAction>(tree, "X")->result = NodeStatus::RUNNING;
  // tick | seq            | X
  //  1   | throws (wraps) | RUNNING + LogicError
  expectNodeError([&] { tree.tickExactlyOnce(); }, "seq",
                  "SyncActionNode MUST never return RUNNING");
}

// The same check on the observed path (a logger attached), and not for an
// action that may run: the node's family is read from its vtable there.
TEST_F(SyncActionNode, ThrowsFromParent_WhenChildReturnsRunningWhileObserved) {
  auto tree = create(R"(<Sequence name="seq"><SyncAction name="X"/></Sequence>)");
  BT::TreeObserver observer(tree);
  findNode<SyncAction>(tree, "X")->result = NodeStatus::RUNNING;
  expectNodeError([&] { tree.tickExactlyOnce(); }, "seq",
                  "SyncActionNode MUST never return RUNNING");
}

TEST_F(SyncActionNode, AnAsyncSiblingMayReturnRunning_WithOrWithoutObserver) {
  for (const bool observed : {false, true}) {
    auto tree = create(R"(<Sequence><SyncAction name="X"/><AsyncAction name="R"/></Sequence>)");
    std::unique_ptr<BT::TreeObserver> observer;
    if (observed) {
      observer = std::make_unique<BT::TreeObserver>(tree);
    }
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << observed;
    EXPECT_EQ(status(tree, "R"), NodeStatus::RUNNING) << observed;
    tree.haltTree();
  }
}

TEST_F(SyncActionNode, StaysIdle_WhenReturningSkipped) {
  auto tree =
      create(R"(<Sequence><SyncAction name="X"/><AsyncAction name="R"/></Sequence>)");
  findNode<SyncAction>(tree, "X")->result = NodeStatus::SKIPPED;
  // tick | Sequence | X              | R
  //  1   | RUNNING  | SKIPPED (IDLE) | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  tree.haltTree();
}

// ------------------------------------------------------ StatefulActionNode

TEST_F(StatefulActionNode, CallsOnStartThenOnRunning_WhenTickedRepeatedly) {
  auto tree = create(R"(<AsyncAction name="A"/>)");
  auto* a = findNode<AsyncAction>(tree, "A");
  // tick | A
  //  1   | RUNNING (onStart)
  //  2   | RUNNING (onRunning)
  //  3   | SUCCESS (onRunning) -> root reset to IDLE
  //  4   | SUCCESS (onStart: a new execution)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->starts, 1);
  EXPECT_EQ(a->runnings, 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->runnings, 1);
  a->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->runnings, 2);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->starts, 2);
  EXPECT_EQ(a->halts, 0);
}

TEST_F(StatefulActionNode, CallsOnHaltedOnlyWhenRunning_WhenHalted) {
  auto tree = create(R"(
    <Sequence><AsyncAction name="A1"/><AsyncAction name="A2"/></Sequence>)");
  auto* a1 = findNode<AsyncAction>(tree, "A1");
  auto* a2 = findNode<AsyncAction>(tree, "A2");
  a1->result = NodeStatus::SUCCESS;
  // tick | Sequence | A1      | A2
  //  1   | RUNNING  | SUCCESS | RUNNING
  // halt | IDLE     | IDLE (no onHalted) | IDLE (onHalted)
  // halt | IDLE     | IDLE     | IDLE (nothing RUNNING: no onHalted)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(a1->halts, 0);
  EXPECT_EQ(a2->halts, 1);
  EXPECT_EQ(status(tree, "A1"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "A2"), NodeStatus::IDLE);
  tree.haltTree();
  EXPECT_EQ(a2->halts, 1);
}

TEST_F(StatefulActionNode, ClearsHaltRequested_WhenStartedAgain) {
  auto tree = create(R"(<HaltFlagAction name="H"/>)");
  auto* h = findNode<HaltFlagAction>(tree, "H");
  // tick | H
  //  1   | RUNNING (onStart, flag false)
  // halt | IDLE    (onHalted, flag true)
  //  2   | RUNNING (onStart, flag cleared)
  //  3   | RUNNING (onRunning, flag false)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_FALSE(h->isHaltRequested());
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(h->seen,
            (std::vector<std::string>{"start:0", "halted:1", "start:0", "running:0"}));
  tree.haltTree();
}

TEST_F(StatefulActionNode,
       ReturnsStoredStatusWithoutCallbacks_WhenTickedAfterCompletion) {
  auto tree = create(R"(
    <WhileDoElse><AsyncAction name="C"/><AsyncAction name="D"/></WhileDoElse>)");
  auto* c = findNode<AsyncAction>(tree, "C");
  c->result = NodeStatus::SUCCESS;
  // tick | WhileDoElse | C                                  | D
  //  1   | RUNNING     | SUCCESS (onStart)                  | RUNNING
  //  2   | RUNNING     | SUCCESS (stored, no user callback) | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(c->starts, 1);
  EXPECT_EQ(c->runnings, 0);
  tree.haltTree();
}

TEST_F(StatefulActionNode, StaysIdleAndRestarts_WhenOnStartReturnsSkipped) {
  auto tree =
      create(R"(<Sequence><AsyncAction name="A"/><SyncAction name="B"/></Sequence>)");
  auto* a = findNode<AsyncAction>(tree, "A");
  a->result = NodeStatus::SKIPPED;
  // tick | Sequence | A              | B
  //  1   | SUCCESS  | SKIPPED (IDLE) | SUCCESS
  //  2   | SUCCESS  | SKIPPED (onStart again) | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(status(tree, "A"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->starts, 2);
  EXPECT_EQ(a->runnings, 0);
}

TEST_F(StatefulActionNode, ThrowsLogicError_WhenOnStartReturnsIdle) {
  auto tree = create(R"(<IdleReturningAction name="I"/>)");
  // tick | I
  //  1   | throws "StatefulActionNode::onStart() must not return IDLE"
  expectNodeError([&] { tree.tickExactlyOnce(); }, "I",
                  "StatefulActionNode::onStart() must not return IDLE");
}

TEST_F(StatefulActionNode, ThrowsLogicError_WhenOnRunningReturnsIdle) {
  auto tree = create(R"(<IdleReturningAction name="I"/>)");
  findNode<IdleReturningAction>(tree, "I")->start_result = NodeStatus::RUNNING;
  // tick | I
  //  1   | RUNNING (onStart)
  //  2   | throws "StatefulActionNode::onRunning() must not return IDLE"
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  expectNodeError([&] { tree.tickExactlyOnce(); }, "I",
                  "StatefulActionNode::onRunning() must not return IDLE");
  tree.haltTree();
}

// -------------------------------------------------------- SimpleActionNode

TEST_F(SimpleActionNode, GoesThroughRunning_WhenTickedSynchronously) {
  int calls = 0;
  NodeStatus result = NodeStatus::SUCCESS;
  factory.registerSimpleAction("Simple", [&](BT::TreeNode&) {
    calls++;
    return result;
  });
  auto tree = create(R"(<Simple name="s"/>)");
  canopy_test::TransitionRecorder recorder(tree);
  // tick | s
  //  1   | IDLE -> RUNNING -> SUCCESS, then reset by the tree -> IDLE
  //  2   | IDLE -> RUNNING -> FAILURE -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(recorder.transitions,
            (std::vector<std::string>{"s:IDLE->RUNNING", "s:RUNNING->SUCCESS",
                                      "s:SUCCESS->IDLE"}));
  recorder.transitions.clear();
  result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(recorder.transitions,
            (std::vector<std::string>{"s:IDLE->RUNNING", "s:RUNNING->FAILURE",
                                      "s:FAILURE->IDLE"}));
  EXPECT_EQ(calls, 2);
}

TEST_F(SimpleActionNode, KeepsCompletedStatus_WhenParentDoesNotReset) {
  factory.registerSimpleAction("Simple",
                               [](BT::TreeNode&) { return NodeStatus::SUCCESS; });
  auto tree = create(R"(<Sequence><Simple name="s"/><AsyncAction name="R"/></Sequence>)");
  canopy_test::TransitionRecorder recorder(tree);
  // tick | Sequence | s                         | R
  //  1   | RUNNING  | IDLE -> RUNNING -> SUCCESS | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  std::vector<std::string> s;
  for (const auto& t : recorder.transitions) {
    if (t.rfind("s:", 0) == 0) {
      s.push_back(t);
    }
  }
  EXPECT_EQ(s, (std::vector<std::string>{"s:IDLE->RUNNING", "s:RUNNING->SUCCESS"}));
  tree.haltTree();
}

// ------------------------------------------------------ NodeExecutionError

TEST_F(NodeExecutionError, ReportsThrowingNode_WhenThrownAtRoot) {
  auto tree = create(R"(<Thrower name="thrower"/>)");
  // tick | thrower
  //  1   | throws -> NodeExecutionError wrapped by the node itself
  try {
    tree.tickExactlyOnce();
    ADD_FAILURE() << "no exception thrown";
  } catch (const BT::NodeExecutionError& e) {
    EXPECT_EQ(e.failedNode().node_name, "thrower");
    EXPECT_EQ(e.failedNode().registration_name, "Thrower");
    EXPECT_EQ(e.originalMessage(), "boom");
    EXPECT_NE(std::string(e.what()).find("Exception in node '"), std::string::npos)
        << e.what();
  }
}

TEST_F(NodeExecutionError, ReportsInnermostNode_WhenThrownUnderDecorators) {
  auto tree = create(R"(
    <Sequence name="seq">
      <RetryUntilSuccessful num_attempts="3"><Thrower name="thrower"/>
          </RetryUntilSuccessful>
    </Sequence>)");
  // tick | seq    | Retry  | thrower
  //  1   | throws | throws | throws  (one NodeExecutionError, naming thrower)
  try {
    tree.tickExactlyOnce();
    ADD_FAILURE() << "no exception thrown";
  } catch (const BT::NodeExecutionError& e) {
    EXPECT_EQ(e.failedNode().node_name, "thrower");
    EXPECT_EQ(e.failedNode().registration_name, "Thrower");
    EXPECT_EQ(e.originalMessage(), "boom");
    EXPECT_NE(std::string(e.what()).find(e.failedNode().node_path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[Thrower]: boom"), std::string::npos)
        << e.what();
  }
}

TEST_F(NodeExecutionError, IncludesSubtreePrefixInPath_WhenThrownInsideSubtree) {
  auto tree = create(
      R"(<Sequence><SubTree ID="Sub" name="subtree_call"/></Sequence>)",
      R"(<BehaviorTree ID="Sub"><Thrower name="subtree_thrower"/></BehaviorTree>)");
  // tick | Sequence | subtree_call | subtree_thrower
  //  1   | throws   | throws       | throws
  try {
    tree.tickExactlyOnce();
    ADD_FAILURE() << "no exception thrown";
  } catch (const BT::NodeExecutionError& e) {
    EXPECT_EQ(e.failedNode().node_name, "subtree_thrower");
    EXPECT_EQ(e.failedNode().node_path, "subtree_call/subtree_thrower");
  }
}

TEST_F(NodeExecutionError, IsCatchableAsRuntimeError_WhenCallerCatchesBaseClass) {
  auto tree = create(R"(<Sequence><Thrower/></Sequence>)");
  // tick | Sequence | Thrower
  //  1   | throws   | throws
  EXPECT_THROW(tree.tickExactlyOnce(), BT::RuntimeError);
}

}  // namespace
