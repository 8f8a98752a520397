// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Spec 11 (pre-conditions, post-conditions, script nodes) and spec 02 §3-§6
// (executeTick order, SKIPPED, halting). Canopy decisions tested here:
//   6  errors in a node's own pre/post scripts name that node;
//   7  haltTree() and tree destruction run _onHalted only for RUNNING nodes;
//   8  a node whose tick returns SKIPPED is left IDLE.
#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::mainTree;
using canopy_test::SyncAction;
using canopy_test::TestCondition;

/// Ticks its only child twice per tick without resetting it in between, so the
/// second tick reaches a child whose status is still SUCCESS/FAILURE.
class TickTwice : public BT::ControlNode {
 public:
  TickTwice(const std::string& name, const BT::NodeConfig& config)
      : BT::ControlNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }

 private:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    children_nodes_[0]->executeTick();
    const NodeStatus second = children_nodes_[0]->executeTick();
    resetChildren();
    return second;
  }
};

class PrePost : public ::testing::Test {
 protected:
  PrePost() {
    canopy_test::registerTestNodes(factory_);
    factory_.registerNodeType<TickTwice>("TickTwice");
  }

  BT::Tree build(const std::string& body, const std::string& extra = {}) {
    return factory_.createTreeFromText(mainTree(body, extra), bb_);
  }
  bool has(const std::string& key) const { return bb_->getEntry(key) != nullptr; }
  std::string log() const { return bb_->get<std::string>("log"); }

  /// The what() of the NodeExecutionError thrown by tree.tickOnce(), or a failure note.
  static std::string tickError(BT::Tree& tree) {
    try {
      tree.tickOnce();
    } catch (const BT::NodeExecutionError& err) {
      return err.what();
    } catch (const std::exception& err) {
      return std::string("not a NodeExecutionError (") + BT::demangle(typeid(err)) +
             "): " + err.what();
    }
    return "no exception";
  }

  BT::BehaviorTreeFactory factory_;
  BT::Blackboard::Ptr bb_ = BT::Blackboard::create();
};

std::string notAllowedVar(const std::string& key) {
  return "The blackboard entry [" + key +
         "] doesn't exist, yet.\nIf you want to create a new one, use the operator [:=] "
         "instead of [=]";
}

// ---------------------------------------------------------------------------
// §1: names and storage of the attributes.

TEST(PrePostNames, MatchSpec_WhenConvertedToText) {
  EXPECT_EQ(static_cast<int>(BT::PreCond::FAILURE_IF), 0);
  EXPECT_EQ(static_cast<int>(BT::PreCond::WHILE_TRUE), 3);
  EXPECT_EQ(static_cast<int>(BT::PostCond::ON_HALTED), 0);
  EXPECT_EQ(static_cast<int>(BT::PostCond::ALWAYS), 3);
  EXPECT_EQ(BT::toStr(BT::PreCond::FAILURE_IF), "_failureIf");
  EXPECT_EQ(BT::toStr(BT::PreCond::SUCCESS_IF), "_successIf");
  EXPECT_EQ(BT::toStr(BT::PreCond::SKIP_IF), "_skipIf");
  EXPECT_EQ(BT::toStr(BT::PreCond::WHILE_TRUE), "_while");
  EXPECT_EQ(BT::toStr(BT::PostCond::ON_HALTED), "_onHalted");
  EXPECT_EQ(BT::toStr(BT::PostCond::ON_FAILURE), "_onFailure");
  EXPECT_EQ(BT::toStr(BT::PostCond::ON_SUCCESS), "_onSuccess");
  EXPECT_EQ(BT::toStr(BT::PostCond::ALWAYS), "_post");
  EXPECT_EQ(BT::PreCondNames[2], "_skipIf");
  EXPECT_EQ(BT::PostCondNames[3], "_post");
}

TEST_F(PrePost, StoresRawScripts_WhenAttributesArePresent) {
  auto tree = build("<SyncAction name=\"a\" _skipIf=\"s == 1\" _post=\"p := 1\" _foo=\"bar\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  ASSERT_NE(a, nullptr);
  const BT::NodeConfig& config = static_cast<const BT::TreeNode&>(*a).config();
  EXPECT_EQ(config.pre_conditions.at(BT::PreCond::SKIP_IF), "s == 1");
  EXPECT_EQ(config.post_conditions.at(BT::PostCond::ALWAYS), "p := 1");
  EXPECT_EQ(config.pre_conditions.count(BT::PreCond::FAILURE_IF), 0u);
  EXPECT_EQ(config.other_attributes.count("_skipIf"), 0u);
  EXPECT_EQ(config.other_attributes.count("_post"), 0u);
  EXPECT_TRUE(static_cast<bool>(a->preConditionsScripts()[size_t(BT::PreCond::SKIP_IF)]));
  EXPECT_FALSE(static_cast<bool>(a->preConditionsScripts()[size_t(BT::PreCond::WHILE_TRUE)]));
  EXPECT_TRUE(static_cast<bool>(a->postConditionsScripts()[size_t(BT::PostCond::ALWAYS)]));
}

// ---------------------------------------------------------------------------
// §3: order of the pre-conditions; the first decisive one wins.

TEST_F(PrePost, FailureIfWins_WhenFailureSuccessAndSkipAreAllTrue) {
  auto tree = build("<SyncAction name=\"a\" _failureIf=\"true\" _successIf=\"true\" "
                    "_skipIf=\"true\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: a -> FAILURE (decided by _failureIf, tick() not called)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->ticks, 0);
}

TEST_F(PrePost, UsesEnumOrder_WhenAttributesAreWrittenInAnotherOrder) {
  auto tree = build("<Sequence>\n"
                    "  <SyncAction name=\"a\" _while=\"false\" _skipIf=\"true\" "
                    "_successIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\" _skipIf=\"true\" _failureIf=\"true\"/>\n"
                    "</Sequence>");
  // tick 1: Sequence -> FAILURE; a -> SUCCESS (_successIf before _skipIf/_while);
  //         b -> FAILURE (_failureIf before _skipIf)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 0);
}

TEST_F(PrePost, DoesNotEvaluateLaterScripts_WhenSuccessIfDecides) {
  auto tree = build("<SyncAction name=\"a\" _failureIf=\"(f := 1) == 0\" "
                    "_successIf=\"(s := 1) == 1\" _skipIf=\"(k := 1) == 1\" "
                    "_while=\"(w := 1) == 1\"/>");
  // tick 1: a -> SUCCESS (_failureIf false, _successIf true; _skipIf and _while not run)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_TRUE(has("f"));
  EXPECT_TRUE(has("s"));
  EXPECT_FALSE(has("k"));
  EXPECT_FALSE(has("w"));
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
}

TEST_F(PrePost, DoesNotEvaluateWhile_WhenSkipIfDecides) {
  auto tree = build("<SyncAction name=\"a\" _failureIf=\"(f := 1) == 0\" "
                    "_successIf=\"(s := 1) == 0\" _skipIf=\"(k := 1) == 1\" "
                    "_while=\"(w := 1) == 1\"/>");
  // tick 1: a -> SKIPPED (by _skipIf; _while not run)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_TRUE(has("f"));
  EXPECT_TRUE(has("s"));
  EXPECT_TRUE(has("k"));
  EXPECT_FALSE(has("w"));
}

TEST_F(PrePost, TicksNode_WhenNoPreConditionDecides) {
  auto tree = build("<SyncAction name=\"a\" _failureIf=\"false\" _successIf=\"false\" "
                    "_skipIf=\"false\" _while=\"true\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  a->result = NodeStatus::FAILURE;
  // tick 1: a -> FAILURE (from tick())
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->ticks, 1);
}

TEST_F(PrePost, ReturnsSkipped_WhenWhileIsFalseAtStart) {
  auto tree = build("<SyncAction name=\"a\" _while=\"false\" _onHalted=\"h := 1\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: a -> SKIPPED (never started, so not halted)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(a->ticks, 0);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_FALSE(has("h"));
}

// ---------------------------------------------------------------------------
// §3: _failureIf/_successIf/_skipIf only from IDLE, _while also while RUNNING.

TEST_F(PrePost, IgnoresFailureSuccessSkip_WhileNodeIsRunning) {
  bb_->set<bool>("stop", false);
  bb_->set<bool>("win", false);
  bb_->set<bool>("skip", false);
  auto tree = build("<AsyncAction name=\"a\" _failureIf=\"stop\" _successIf=\"win\" "
                    "_skipIf=\"skip\"/>");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: a -> RUNNING (onStart)
  // tick 2: a -> RUNNING (conditions now true but ignored; onRunning)
  // tick 3: a -> SUCCESS (onRunning)
  // tick 4: a -> FAILURE (root was reset to IDLE, so _failureIf is evaluated)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->starts, 1);
  bb_->set<bool>("stop", true);
  bb_->set<bool>("win", true);
  bb_->set<bool>("skip", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->runnings, 1);
  a->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->runnings, 2);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->starts, 1);
  EXPECT_EQ(a->halts, 0);
}

TEST_F(PrePost, IgnoresSkipIf_WhileKeepRunningUntilFailureIsRunning) {
  bb_->set<bool>("skip", false);
  auto tree = build("<KeepRunningUntilFailure name=\"k\" _skipIf=\"skip\">\n"
                    "  <SyncAction name=\"a\"/>\n"
                    "</KeepRunningUntilFailure>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: k -> RUNNING; a -> SUCCESS
  // tick 2: k -> RUNNING (skip now true but k is RUNNING); a -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb_->set<bool>("skip", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
}

TEST_F(PrePost, HaltsRunningNode_WhenWhileTurnsFalse) {
  bb_->set<bool>("go", true);
  auto tree = build("<Sequence name=\"seq\">\n"
                    "  <AsyncAction name=\"a\" _while=\"go\" _onHalted=\"halted := true\" "
                    "_post=\"post := true\" _onSuccess=\"ok := true\"/>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  auto* a = findNode<AsyncAction>(tree, "a");
  auto* b = findNode<SyncAction>(tree, "b");
  // tick 1: seq -> RUNNING; a -> RUNNING (onStart); b not ticked
  // tick 2: seq -> RUNNING; a -> RUNNING (_while still true, onRunning)
  // tick 3: seq -> SUCCESS; a -> SKIPPED (_while false: halted, _onHalted); b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->status(), NodeStatus::RUNNING);
  EXPECT_EQ(b->ticks, 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->runnings, 1);
  EXPECT_FALSE(has("halted"));
  bb_->set<bool>("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->runnings, 1);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(b->ticks, 1);
  EXPECT_TRUE(has("halted"));
  EXPECT_FALSE(has("post")) << "_post ran for a halted node";
  EXPECT_FALSE(has("ok"));
}

TEST_F(PrePost, ReturnsSkippedFromRoot_WhenWhileTurnsFalseWhileRunning) {
  bb_->set<bool>("go", true);
  auto tree = build("<AsyncAction name=\"a\" _while=\"go\" _onHalted=\"halted := 1\"/>");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: a -> RUNNING
  // tick 2: a -> SKIPPED (halted, _onHalted ran, left IDLE)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb_->set<bool>("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(bb_->get<int64_t>("halted"), 1);
}

TEST_F(PrePost, HaltsRunningChild_WhenParentWhileTurnsFalse) {
  bb_->set<bool>("go", true);
  auto tree = build("<Sequence name=\"outer\">\n"
                    "  <Sequence name=\"guarded\" _while=\"go\" _onHalted=\"hg := 1\">\n"
                    "    <AsyncAction name=\"a\" _onHalted=\"ha := 1\"/>\n"
                    "  </Sequence>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  auto* a = findNode<AsyncAction>(tree, "a");
  auto* guarded = findNode<BT::TreeNode>(tree, "guarded");
  // tick 1: outer -> RUNNING; guarded -> RUNNING; a -> RUNNING; b not ticked
  // tick 2: outer -> SUCCESS; guarded -> SKIPPED (halted: a halted, both _onHalted run);
  //         b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(guarded->status(), NodeStatus::RUNNING);
  bb_->set<bool>("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->runnings, 0);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(guarded->status(), NodeStatus::IDLE);
  EXPECT_TRUE(has("ha"));
  EXPECT_TRUE(has("hg"));
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 1);
}

TEST_F(PrePost, DoesNotEvaluatePreConditions_WhenNodeIsCompletedButNotReset) {
  auto tree = build("<TickTwice>\n"
                    "  <SyncAction name=\"a\" _failureIf=\"n > 0\" _while=\"n == 0\" "
                    "_onSuccess=\"n = n + 1\"/>\n"
                    "</TickTwice>",
                    "");
  bb_->set<double>("n", 0.0);
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: TickTwice -> SUCCESS;
  //         a (1st, IDLE) -> SUCCESS via tick(); _onSuccess makes n = 1
  //         a (2nd, still SUCCESS) -> SUCCESS via tick(): _failureIf and _while not run
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 2);
  EXPECT_DOUBLE_EQ(bb_->get<double>("n"), 2.0);  // post-conditions ran after both ticks
}

TEST_F(PrePost, UsesContainingBlackboard_WhenAttributeIsOnSubTree) {
  bb_->set<bool>("skip_sub", true);
  auto tree = build("<Sequence>\n"
                    "  <SubTree ID=\"Sub\" _skipIf=\"skip_sub\" _onSuccess=\"done := 1\"/>\n"
                    "  <SyncAction name=\"after\"/>\n"
                    "</Sequence>",
                    "<BehaviorTree ID=\"Sub\">\n  <SyncAction name=\"inner\"/>\n"
                    "</BehaviorTree>\n");
  auto* inner = findNode<SyncAction>(tree, "inner");
  // tick 1: Sequence -> SUCCESS; Sub -> SKIPPED (inner not ticked); after -> SUCCESS
  // tick 2: Sequence -> SUCCESS; Sub -> SUCCESS (inner -> SUCCESS); after -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(inner->ticks, 0);
  EXPECT_FALSE(has("done"));
  bb_->set<bool>("skip_sub", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(inner->ticks, 1);
  EXPECT_TRUE(has("done")) << "_onSuccess of the SubTree must write the outer blackboard";
}

TEST_F(PrePost, SkipsWholeBranch_WhenSkipIfIsOnControlNode) {
  auto tree = build("<Sequence>\n"
                    "  <Sequence name=\"inner\" _skipIf=\"true\">\n"
                    "    <SyncAction name=\"a\"/>\n"
                    "  </Sequence>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  // tick 1: Sequence -> SUCCESS; inner -> SKIPPED (a not ticked); b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 1);
}

// ---------------------------------------------------------------------------
// §2 and §3: interaction with the injected callbacks.

TEST_F(PrePost, SkipsPreTickAndMonitor_WhenPreConditionDecides) {
  bb_->set<bool>("skip", true);
  auto tree = build("<SyncAction name=\"a\" _skipIf=\"skip\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  int pre_calls = 0;
  int monitor_calls = 0;
  a->setPreTickFunction([&](BT::TreeNode&) {
    ++pre_calls;
    return NodeStatus::IDLE;
  });
  a->setTickMonitorCallback(
      [&](BT::TreeNode&, NodeStatus, std::chrono::microseconds) { ++monitor_calls; });
  // tick 1: a -> SKIPPED (pre-tick hook and monitor not called)
  // tick 2: a -> SUCCESS (hook called, no substitution; tick() and monitor run)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(pre_calls, 0);
  EXPECT_EQ(monitor_calls, 0);
  bb_->set<bool>("skip", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(pre_calls, 1);
  EXPECT_EQ(monitor_calls, 1);
  EXPECT_EQ(a->ticks, 1);
}

TEST_F(PrePost, RunsPostConditionsForOriginalStatus_WhenPostTickHookReplacesIt) {
  bb_->set<std::string>("log", "");
  auto tree = build("<SyncAction name=\"a\" _onSuccess=\"log := log .. 'S'\" "
                    "_onFailure=\"log := log .. 'F'\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  a->setPostTickFunction([](BT::TreeNode&, NodeStatus) { return NodeStatus::FAILURE; });
  // tick 1: a -> FAILURE (tick() gave SUCCESS, _onSuccess ran, hook replaced the result)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(log(), "S");
}

TEST_F(PrePost, RunsPostConditionsBeforeTransitionIsPublished_WhenNodeCompletes) {
  bb_->set<std::string>("log", "");
  auto tree = build("<SyncAction name=\"a\" _onSuccess=\"log := log .. 'S'\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  std::vector<std::string> seen;
  auto sub = a->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
        if (status == NodeStatus::SUCCESS) {
          seen.push_back(bb_->get<std::string>("log"));
        }
      });
  // tick 1: a -> SUCCESS (_onSuccess runs before the IDLE->SUCCESS notification)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(seen, std::vector<std::string>{"S"});
}

// ---------------------------------------------------------------------------
// §4.1: post-conditions after a completed tick.

TEST_F(PrePost, RunsOnSuccessThenPost_WhenAsyncNodeSucceeds) {
  bb_->set<std::string>("log", "");
  auto tree = build("<AsyncAction name=\"a\" _onSuccess=\"log := log .. 'S'\" "
                    "_onFailure=\"log := log .. 'F'\" _post=\"log := log .. 'P'\"/>");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: a -> RUNNING (no post-condition runs)
  // tick 2: a -> SUCCESS (_onSuccess, then _post)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(log(), "");
  a->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(log(), "SP");
}

TEST_F(PrePost, RunsOnFailureThenPost_WhenNodeFails) {
  bb_->set<std::string>("log", "");
  auto tree = build("<SyncAction name=\"a\" _post=\"log := log .. 'P'\" "
                    "_onSuccess=\"log := log .. 'S'\" _onFailure=\"log := log .. 'F'\"/>");
  findNode<SyncAction>(tree, "a")->result = NodeStatus::FAILURE;
  // tick 1: a -> FAILURE (_onFailure, then _post)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(log(), "FP");
}

TEST_F(PrePost, ProducesSPsfp_WhenRunningSpecExample) {
  auto tree = build(
      "<Sequence>\n"
      "  <Script code=\"log:=''\"/>\n"
      "  <SyncAction name=\"A\" _onSuccess=\"log := log .. 'S'\" _post=\"log := log .. 'P'\" "
      "_onFailure=\"log := log .. 'F'\"/>\n"
      "  <SyncAction name=\"B\" _successIf=\"true\" _onSuccess=\"log := log .. 's'\"/>\n"
      "  <ForceSuccess>\n"
      "    <SyncAction name=\"C\" _onFailure=\"log := log .. 'f'\" _post=\"log := log .. 'p'\"/>\n"
      "  </ForceSuccess>\n"
      "  <SyncAction name=\"D\" _skipIf=\"true\" _post=\"log := log .. 'X'\"/>\n"
      "</Sequence>");
  findNode<SyncAction>(tree, "C")->result = NodeStatus::FAILURE;
  // tick 1: Sequence -> SUCCESS; Script -> SUCCESS; A -> SUCCESS ("SP");
  //         B -> SUCCESS by _successIf ("s"); ForceSuccess -> SUCCESS, C -> FAILURE ("fp");
  //         D -> SKIPPED (nothing)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(log(), "SPsfp");
  EXPECT_EQ(findNode<SyncAction>(tree, "B")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "D")->ticks, 0);
}

TEST_F(PrePost, RunsPostConditions_WhenPreConditionDecidesSuccessOrFailure) {
  bb_->set<std::string>("log", "");
  auto tree = build(
      "<Sequence>\n"
      "  <SyncAction name=\"a\" _successIf=\"true\" _onSuccess=\"log := log .. 'S'\" "
      "_onFailure=\"log := log .. 'F'\" _post=\"log := log .. 'P'\"/>\n"
      "  <ForceSuccess>\n"
      "    <SyncAction name=\"b\" _failureIf=\"true\" _onSuccess=\"log := log .. 's'\" "
      "_onFailure=\"log := log .. 'f'\" _post=\"log := log .. 'p'\"/>\n"
      "  </ForceSuccess>\n"
      "  <SyncAction name=\"c\" _skipIf=\"true\" _post=\"log := log .. 'X'\"/>\n"
      "  <SyncAction name=\"d\" _while=\"false\" _post=\"log := log .. 'Y'\"/>\n"
      "</Sequence>");
  // tick 1: Sequence -> SUCCESS; a -> SUCCESS ("SP"); ForceSuccess -> SUCCESS, b -> FAILURE
  //         ("fp"); c -> SKIPPED (nothing); d -> SKIPPED (nothing)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(log(), "SPfp");
}

// ---------------------------------------------------------------------------
// §4.2: _onHalted.

TEST_F(PrePost, RunsOnHaltedButNotPost_WhenParentHaltsRunningChild) {
  auto tree = build("<ReactiveSequence>\n"
                    "  <TestCondition name=\"c\"/>\n"
                    "  <AsyncAction name=\"a\" _onHalted=\"h := 1\" _post=\"p := 1\" "
                    "_onFailure=\"f := 1\"/>\n"
                    "</ReactiveSequence>");
  auto* c = findNode<TestCondition>(tree, "c");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: ReactiveSequence -> RUNNING; c -> SUCCESS; a -> RUNNING
  // tick 2: ReactiveSequence -> FAILURE; c -> FAILURE; a halted (_onHalted only)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_FALSE(has("h"));
  c->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_TRUE(has("h"));
  EXPECT_FALSE(has("p"));
  EXPECT_FALSE(has("f"));
}

TEST_F(PrePost, RunsOnHaltedOnlyForRunningNodes_WhenTreeIsHalted) {
  bb_->set<int>("hs", 0);
  bb_->set<int>("ha", 0);
  auto tree = build("<Sequence name=\"seq\" _onHalted=\"hs += 1\">\n"
                    "  <SyncAction name=\"done\" _onHalted=\"hd := 1\"/>\n"
                    "  <AsyncAction name=\"a\" _onHalted=\"ha += 1\"/>\n"
                    "  <SyncAction name=\"idle\" _onHalted=\"hi := 1\"/>\n"
                    "</Sequence>");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: seq -> RUNNING; done -> SUCCESS; a -> RUNNING; idle not ticked
  // haltTree: seq and a were RUNNING -> their _onHalted run once each; done, idle untouched
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(bb_->get<int>("hs"), 1) << "the root's _onHalted must run exactly once";
  EXPECT_EQ(bb_->get<int>("ha"), 1);
  EXPECT_EQ(a->halts, 1);
  EXPECT_FALSE(has("hd"));
  EXPECT_FALSE(has("hi"));
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
}

TEST_F(PrePost, RunsNoOnHalted_WhenHaltingOrDestroyingCompletedTree) {
  bb_->set<int>("n", 0);
  {
    auto tree = build("<Sequence _onHalted=\"n += 100\">\n"
                      "  <AlwaysSuccess _onHalted=\"n += 10\"/>\n"
                      "  <AlwaysSuccess _onHalted=\"n += 1\"/>\n"
                      "</Sequence>");
    // tick 1: Sequence -> SUCCESS; both AlwaysSuccess -> SUCCESS
    EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
    tree.haltTree();
    EXPECT_EQ(bb_->get<int>("n"), 0) << "_onHalted ran for nodes that were not RUNNING";
  }
  EXPECT_EQ(bb_->get<int>("n"), 0) << "_onHalted ran while destroying an idle tree";
}

TEST_F(PrePost, RunsOnHalted_WhenTreeIsDestroyedWhileRunning) {
  {
    auto tree = build("<Sequence>\n"
                      "  <AsyncAction name=\"a\" _onHalted=\"ha := 1\"/>\n"
                      "  <SyncAction name=\"b\" _onHalted=\"hb := 1\"/>\n"
                      "</Sequence>");
    // tick 1: Sequence -> RUNNING; a -> RUNNING; b not ticked
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
    EXPECT_FALSE(has("ha"));
  }
  EXPECT_TRUE(has("ha"));
  EXPECT_FALSE(has("hb"));
}

TEST_F(PrePost, RunsOnHalted_WhenHaltNodeIsCalledDirectly) {
  auto tree = build("<AsyncAction name=\"a\" _onHalted=\"h := 1\" _post=\"p := 1\"/>");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: a -> RUNNING; then haltNode(): halt() and _onHalted
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  a->haltNode();
  EXPECT_EQ(a->halts, 1);
  EXPECT_TRUE(has("h"));
  EXPECT_FALSE(has("p"));
}

// ---------------------------------------------------------------------------
// §5: strict conversion of a pre-condition result to bool.

struct BoolCase {
  const char* name;
  std::string script;           // used as _skipIf of node "a"
  NodeStatus expected;          // SKIPPED (true) or SUCCESS (false: node ticked)
  std::string error;            // non-empty: the reason of the NodeExecutionError
};

void PrintTo(const BoolCase& c, std::ostream* os) { *os << c.name; }

class PreConditionBool : public PrePost, public ::testing::WithParamInterface<BoolCase> {};

TEST_P(PreConditionBool, ConvertsStrictly_WhenSkipIfResultIsCast) {
  const BoolCase& c = GetParam();
  bb_->set<bool>("flag_true", true);
  bb_->set<bool>("flag_false", false);
  bb_->set<int>("count", 2);
  bb_->set<int>("one", 1);
  bb_->createEntry("never_written", BT::TypeInfo::Create<int>());
  factory_.registerScriptingEnum("TWO", 2);
  std::string attr = c.script;
  auto tree = build("<SyncAction name=\"a\" _skipIf=\"" + attr + "\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  if (!c.error.empty()) {
    // tick 1: a -> throws (the script result is not a bool)
    EXPECT_EQ(tickError(tree), "Exception in node 'a' [SyncAction]: " + c.error);
    EXPECT_EQ(a->ticks, 0);
    return;
  }
  // tick 1: a -> SKIPPED when the script is true, else SUCCESS from tick()
  EXPECT_EQ(tree.tickOnce(), c.expected);
  EXPECT_EQ(a->ticks, c.expected == NodeStatus::SKIPPED ? 0 : 1);
}

const char* const kNotBool = "Implicit casting to bool is not allowed";

INSTANTIATE_TEST_SUITE_P(
    Spec11Section5, PreConditionBool,
    ::testing::Values(
        BoolCase{"TrueLiteral", "true", NodeStatus::SKIPPED, ""},
        BoolCase{"FalseLiteral", "false", NodeStatus::SUCCESS, ""},
        BoolCase{"NonZeroDouble", "0.5", NodeStatus::SKIPPED, ""},
        BoolCase{"DoubleTwo", "2.0", NodeStatus::SKIPPED, ""},
        BoolCase{"ZeroDouble", "0.0", NodeStatus::SUCCESS, ""},
        BoolCase{"Comparison", "3 &gt; 2", NodeStatus::SKIPPED, ""},
        BoolCase{"EnumNameIsDouble", "TWO", NodeStatus::SKIPPED, ""},
        BoolCase{"IntegerOne", "1", NodeStatus::SKIPPED, ""},
        BoolCase{"IntegerZero", "0", NodeStatus::SUCCESS, ""},
        BoolCase{"IntegerTwo", "2", NodeStatus::IDLE, kNotBool},
        BoolCase{"BoolEntryTrue", "flag_true", NodeStatus::SKIPPED, ""},
        BoolCase{"BoolEntryFalse", "flag_false", NodeStatus::SUCCESS, ""},
        BoolCase{"IntEntryOne", "one", NodeStatus::SKIPPED, ""},
        BoolCase{"IntEntryTwo", "count", NodeStatus::IDLE, kNotBool},
        BoolCase{"IntEntryCompared", "count &gt; 0", NodeStatus::SKIPPED, ""},
        BoolCase{"IntegerAssignment", "x := 5", NodeStatus::IDLE, kNotBool},
        BoolCase{"String", "'yes'", NodeStatus::IDLE,
                 "[Any::convert]: no known safe conversion between [std::string] and [bool]"},
        BoolCase{"EmptyEntry", "never_written", NodeStatus::IDLE,
                 "Any::cast failed because it is empty"}),
    [](const ::testing::TestParamInfo<BoolCase>& info) { return std::string(info.param.name); });

TEST_F(PrePost, ConvertsStrictly_WhenWhileResultIsInteger) {
  auto tree = build("<SyncAction name=\"a\" _while=\"2\"/>");
  // tick 1: a -> throws
  EXPECT_EQ(tickError(tree), std::string("Exception in node 'a' [SyncAction]: ") + kNotBool);
}

// ---------------------------------------------------------------------------
// §6: errors from pre/post scripts name the node that owns the attribute (decision 6).

TEST_F(PrePost, NamesOwningNode_WhenPreConditionResultIsNotBool) {
  auto tree = build("<Sequence>\n"
                    "  <Script code=\"c := 2\"/>\n"
                    "  <SyncAction name=\"A\" _skipIf=\"c\"/>\n"
                    "</Sequence>");
  // tick 1: Sequence -> throws; Script -> SUCCESS; A -> throws (int64 2 is not a bool)
  EXPECT_EQ(tickError(tree), std::string("Exception in node 'A' [SyncAction]: ") + kNotBool);
}

TEST_F(PrePost, NamesOwningNode_WhenPreConditionScriptFails) {
  auto tree = build("<Sequence>\n  <SyncAction name=\"A\" _skipIf=\"missing\"/>\n</Sequence>");
  auto* a = findNode<SyncAction>(tree, "A");
  // tick 1: Sequence -> throws; A -> throws (missing does not exist), tick() not called
  EXPECT_EQ(tickError(tree),
            "Exception in node 'A' [SyncAction]: Error in script [missing]\n"
            "Variable not found: missing");
  EXPECT_EQ(a->ticks, 0);
}

TEST_F(PrePost, NamesOwningNode_WhenPostConditionScriptFails) {
  auto tree = build("<Sequence>\n  <SyncAction name=\"A\" _onSuccess=\"x = 1\"/>\n</Sequence>");
  auto* a = findNode<SyncAction>(tree, "A");
  // tick 1: Sequence -> throws; A -> tick() SUCCESS, then _onSuccess throws
  EXPECT_EQ(tickError(tree),
            "Exception in node 'A' [SyncAction]: Error in script [x = 1]\n" + notAllowedVar("x"));
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(a->status(), NodeStatus::IDLE) << "the status of a failing tick must not be stored";
}

TEST_F(PrePost, NamesRootNode_WhenRootPreConditionFails) {
  auto tree = build("<Sequence name=\"top\" _failureIf=\"'a' - 1\">\n"
                    "  <AlwaysSuccess/>\n</Sequence>");
  // tick 1: top -> throws (Operation not permitted)
  EXPECT_EQ(tickError(tree),
            "Exception in node 'top' [Sequence]: Error in script ['a' - 1]\n"
            "Operation not permitted");
}

TEST_F(PrePost, UsesNodePath_WhenFailingNodeIsInsideSubTree) {
  auto tree = build("<Sequence>\n  <SubTree ID=\"Sub\"/>\n</Sequence>",
                    "<BehaviorTree ID=\"Sub\">\n  <SyncAction _post=\"y = 2\"/>\n"
                    "</BehaviorTree>\n");
  // tick 1: Sequence -> throws; Sub::2 -> throws; SyncAction::3 -> _post throws
  EXPECT_EQ(tickError(tree),
            "Exception in node 'Sub::2/SyncAction::3' [SyncAction]: Error in script [y = 2]\n" +
                notAllowedVar("y"));
}

// ---------------------------------------------------------------------------
// SKIPPED: ignored by parents, all-skipped parent is SKIPPED, skipped node stays IDLE.

TEST_F(PrePost, IgnoresSkippedChild_WhenParentIsSequence) {
  auto tree = build("<Sequence>\n"
                    "  <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  canopy_test::TransitionRecorder recorder(tree);
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: Sequence -> SUCCESS; a -> SKIPPED (stays IDLE); b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 0);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 1);
  for (const auto& t : recorder.transitions) {
    EXPECT_NE(t.rfind("a:", 0), 0u) << "skipped node published " << t;
  }
}

TEST_F(PrePost, IgnoresSkippedChild_WhenParentIsFallback) {
  auto tree = build("<Fallback>\n"
                    "  <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Fallback>");
  auto* b = findNode<SyncAction>(tree, "b");
  b->result = NodeStatus::FAILURE;
  // tick 1: Fallback -> FAILURE; a -> SKIPPED; b -> FAILURE
  // tick 2: Fallback -> SUCCESS; a -> SKIPPED; b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  b->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(b->ticks, 2);
}

TEST_F(PrePost, ReturnsSkippedAndStaysIdle_WhenAllChildrenOfSequenceAreSkipped) {
  auto tree = build("<Sequence name=\"seq\">\n"
                    "  <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\" _while=\"false\"/>\n"
                    "</Sequence>");
  // tick 1: seq -> SKIPPED (left IDLE, decision 8); a -> SKIPPED; b -> SKIPPED
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->status(), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->status(), NodeStatus::IDLE);
}

TEST_F(PrePost, ReturnsSkipped_WhenAllChildrenOfFallbackAreSkipped) {
  auto tree = build("<Fallback name=\"fb\">\n"
                    "  <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\" _skipIf=\"true\"/>\n"
                    "</Fallback>");
  // tick 1: fb -> SKIPPED (left IDLE); a -> SKIPPED; b -> SKIPPED
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
}

TEST_F(PrePost, DoesNotHaltSkippedInnerSequence_WhenOuterSequenceContinues) {
  auto tree = build("<Sequence>\n"
                    "  <Sequence name=\"inner\" _onHalted=\"hi := 1\">\n"
                    "    <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  </Sequence>\n"
                    "  <SyncAction name=\"c\"/>\n"
                    "</Sequence>");
  // tick 1: Sequence -> SUCCESS; inner -> SKIPPED (IDLE); a -> SKIPPED; c -> SUCCESS
  // tick 2: same
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<BT::TreeNode>(tree, "inner")->status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_FALSE(has("hi")) << "a skipped inner Sequence was halted as if RUNNING";
  EXPECT_EQ(findNode<SyncAction>(tree, "c")->ticks, 2);
}

TEST_F(PrePost, ReturnsSkippedFromTickOnce_WhenRootSkipIfIsTrue) {
  auto tree = build("<Sequence _skipIf=\"true\">\n  <SyncAction name=\"a\"/>\n</Sequence>");
  // tick 1: Sequence -> SKIPPED (a not ticked)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
}

TEST_F(PrePost, EvaluatesAgain_WhenSkippedNodeIsTickedNextTime) {
  bb_->set<bool>("skip", true);
  auto tree = build("<Sequence>\n"
                    "  <SyncAction name=\"a\" _skipIf=\"skip\"/>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: Sequence -> SUCCESS; a -> SKIPPED; b -> SUCCESS
  // tick 2: Sequence -> SUCCESS; a -> SUCCESS (skip now false); b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 0);
  bb_->set<bool>("skip", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);
}

// ---------------------------------------------------------------------------
// §7-§9: Script, ScriptCondition, Precondition.

TEST_F(PrePost, ScriptReturnsSuccess_WhenScriptValueIsFalse) {
  auto tree = build("<Script code=\"x := 7; false\"/>");
  // tick 1: Script -> SUCCESS (value ignored)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb_->get<int64_t>("x"), 7);
}

TEST_F(PrePost, ScriptReparses_WhenCodeFromBlackboardChanges) {
  bb_->set<std::string>("code", "v := 1");
  auto tree = build("<Script code=\"{code}\"/>");
  // tick 1: Script -> SUCCESS (v := 1)
  // tick 2: Script -> SUCCESS (new text: v = 2)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb_->get<int64_t>("v"), 1);
  bb_->set<std::string>("code", "v = 2");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb_->get<int64_t>("v"), 2);
}

TEST_F(PrePost, ScriptConditionFollowsResult_WhenResultIsBoolLike) {
  bb_->set<int>("n", 3);
  auto tree = build("<ScriptCondition code=\"n &gt; 2\"/>");
  // tick 1: ScriptCondition -> SUCCESS (n = 3)
  // tick 2: ScriptCondition -> FAILURE (n = 1)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  bb_->set<int>("n", 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(PrePost, PreconditionTicksChild_WhenConditionIsTrue) {
  bb_->set<bool>("go", true);
  auto tree = build("<Precondition if=\"go\">\n  <SyncAction name=\"a\"/>\n</Precondition>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: Precondition -> SUCCESS; a -> SUCCESS
  // tick 2: Precondition -> FAILURE (go false, default else); a not ticked
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);
  bb_->set<bool>("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->ticks, 1);
}

TEST_F(PrePost, PreconditionReturnsElse_WhenConditionIsFalse) {
  auto tree = build("<Sequence>\n"
                    "  <Precondition name=\"p1\" if=\"false\" else=\"SUCCESS\">\n"
                    "    <SyncAction name=\"a\"/>\n  </Precondition>\n"
                    "  <Precondition name=\"p2\" if=\"false\" else=\"SKIPPED\">\n"
                    "    <SyncAction name=\"b\"/>\n  </Precondition>\n"
                    "</Sequence>");
  // tick 1: Sequence -> SUCCESS; p1 -> SUCCESS (else); p2 -> SKIPPED (else); a, b not ticked
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 0);
}

TEST_F(PrePost, PreconditionEvaluatesOnce_WhileChildIsRunning) {
  bb_->set<bool>("go", true);
  auto tree = build("<Precondition if=\"go\">\n  <AsyncAction name=\"a\"/>\n</Precondition>");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: Precondition -> RUNNING; a -> RUNNING (started)
  // tick 2: Precondition -> RUNNING (go false, not re-evaluated); a -> RUNNING
  // tick 3: Precondition -> SUCCESS; a -> SUCCESS
  // tick 4: Precondition -> FAILURE (evaluated again: go false); a not ticked
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb_->set<bool>("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->runnings, 1);
  a->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->starts, 1);
  EXPECT_EQ(a->runnings, 2);
}

TEST_F(PrePost, PreconditionWaits_WhenElseIsRunning) {
  bb_->set<bool>("go", false);
  auto tree = build("<Precondition if=\"go\" else=\"RUNNING\">\n"
                    "  <SyncAction name=\"a\"/>\n</Precondition>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: Precondition -> RUNNING (go false); a not ticked
  // tick 2: Precondition -> RUNNING (re-evaluated, still false)
  // tick 3: Precondition -> SUCCESS (go true); a -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 0);
  bb_->set<bool>("go", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);
}

TEST_F(PrePost, PreconditionThrows_WhenConditionIsIntegerTwo) {
  auto tree = build("<Precondition name=\"p\" if=\"2\">\n  <SyncAction/>\n</Precondition>");
  // tick 1: p -> throws
  EXPECT_EQ(tickError(tree), std::string("Exception in node 'p' [Precondition]: ") + kNotBool);
}

}  // namespace
