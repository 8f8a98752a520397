// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Spec 11 §2, §4 and §6 (the tick algorithm around the injected callbacks,
// post-conditions, _onHalted, errors raised by scripts) and spec 02 §3, §5.2,
// §6 (executeTick order, post-conditions, halting). Canopy decisions tested here:
//   6  errors in a node's own pre/post scripts name that node;
//   7  haltTree() and tree destruction run _onHalted only for RUNNING nodes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "pre_post_fixture.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::kNotBool;
using canopy_test::PrePost;
using canopy_test::SyncAction;
using canopy_test::TestCondition;

std::string notAllowedVar(const std::string& key) {
  return "The blackboard entry [" + key +
         "] doesn't exist, yet.\nIf you want to create a new one, use the operator [:=] "
         "instead of [=]";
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

}  // namespace
