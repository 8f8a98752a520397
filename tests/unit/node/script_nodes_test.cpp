// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Spec 11 §7-§9: the Script and ScriptCondition nodes and the Precondition
// decorator, with the fixture of the pre/post-condition tests.
#include <gtest/gtest.h>

#include <string>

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
