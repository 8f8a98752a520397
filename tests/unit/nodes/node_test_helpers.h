// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Helpers shared by the tick-table tests of the built-in controls and
// decorators: a child that returns IDLE, expectNodeError(), and the test
// fixtures (each registers the nodes of test_nodes.h and IdleNode).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

namespace canopy_test {

/// A child that breaks the contract by returning IDLE from executeTick().
class IdleNode : public BT::SyncActionNode {
 public:
  IdleNode(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus executeTick() override { return BT::NodeStatus::IDLE; }
  BT::NodeStatus tick() override { return BT::NodeStatus::IDLE; }
};

/// Registers `id`: an action that throws std::runtime_error("once") on its
/// first tick and returns `then` afterwards (for the ticks that follow an
/// exception).
inline void registerThrowOnce(BT::BehaviorTreeFactory& factory, const std::string& id,
                              BT::NodeStatus then) {
  auto thrown = std::make_shared<bool>(false);
  factory.registerSimpleAction(id, [thrown, then](BT::TreeNode&) {
    if (!*thrown) {
      *thrown = true;
      throw std::runtime_error("once");
    }
    return then;
  });
}

/// Runs `fn`, expecting a NodeExecutionError reported by `failed_node` whose
/// original message contains `text`.
inline void expectNodeError(const std::function<void()>& fn,
                            const std::string& failed_node, const std::string& text) {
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

/// Fixture of the control tests: create(body) builds mainTree(body) on `bb`,
/// status(tree, name) reads the status of a named node.
class ControlFixture : public ::testing::Test {
 protected:
  ControlFixture() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<IdleNode>("IdleNode");
  }

  BT::Tree create(const std::string& body) {
    return factory.createTreeFromText(mainTree(body), bb);
  }

  static BT::NodeStatus status(BT::Tree& tree, const std::string& name) {
    auto* node = findNode<BT::TreeNode>(tree, name);
    EXPECT_NE(node, nullptr) << name;
    return node ? node->status() : BT::NodeStatus::IDLE;
  }

  BT::BehaviorTreeFactory factory;
  BT::Blackboard::Ptr bb = BT::Blackboard::create();
};

/// Fixture names used by the conditional-control and sequence/fallback tests.
using CondFixture = ControlFixture;
using SeqFixture = ControlFixture;

/// Fixture of the decorator tests: the helpers of ControlFixture (create() also
/// takes the extra trees of mainTree()) plus checks of one tick-table row.
class DecoFixture : public ::testing::Test {
 protected:
  DecoFixture() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<IdleNode>("IdleNode");
  }

  BT::Tree create(const std::string& body, const std::string& extra = {}) {
    return factory.createTreeFromText(mainTree(body, extra), bb);
  }

  static BT::NodeStatus status(BT::Tree& tree, const std::string& name) {
    auto* node = findNode<BT::TreeNode>(tree, name);
    EXPECT_NE(node, nullptr) << name;
    return node ? node->status() : BT::NodeStatus::IDLE;
  }

  /// One tick of <`id` name="deco"> over a SyncAction child returning `child`:
  /// checks the decorator's result and that the child is IDLE afterwards.
  void checkSyncRow(const std::string& id, BT::NodeStatus child,
                    BT::NodeStatus expected) {
    auto tree = create("<" + id + " name=\"deco\"><SyncAction name=\"X\"/></" + id + ">");
    auto* x = findNode<SyncAction>(tree, "X");
    x->result = child;
    EXPECT_EQ(tree.tickExactlyOnce(), expected) << id << " child " << BT::toStr(child);
    EXPECT_EQ(x->ticks, 1);
    EXPECT_EQ(status(tree, "X"), BT::NodeStatus::IDLE);
    EXPECT_EQ(status(tree, "deco"), BT::NodeStatus::IDLE);
  }

  /// <`id`> over a RUNNING AsyncAction: RUNNING for 3 ticks, then halted by haltTree().
  void checkRunningRow(const std::string& id) {
    auto tree =
        create("<" + id + " name=\"deco\"><AsyncAction name=\"X\"/></" + id + ">");
    auto* x = findNode<AsyncAction>(tree, "X");
    // tick | deco    | X
    //  1-3 | RUNNING | RUNNING
    // halt | IDLE    | halted -> IDLE
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(tree.tickExactlyOnce(), BT::NodeStatus::RUNNING) << id;
      EXPECT_EQ(status(tree, "deco"), BT::NodeStatus::RUNNING) << id;
    }
    EXPECT_EQ(x->runnings, 2);
    tree.haltTree();
    EXPECT_EQ(x->halts, 1);
    EXPECT_EQ(status(tree, "X"), BT::NodeStatus::IDLE);
  }

  BT::BehaviorTreeFactory factory;
  BT::Blackboard::Ptr bb = BT::Blackboard::create();
};

}  // namespace canopy_test
