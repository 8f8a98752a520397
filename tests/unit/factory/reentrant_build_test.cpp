// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A node's constructor that uses the factory building it: it registers a
// tree that replaces the one being built, clears the registered trees, or
// builds a tree of its own. The build goes on from the documents it started
// with (they were freed under it) and keeps its own warnings.
#include <gtest/gtest.h>

#include <string>

#include "behaviortree_cpp/bt_factory.h"

using BT::NodeStatus;

namespace {

BT::BehaviorTreeFactory* g_factory = nullptr;

// What the node's constructor does with the factory.
enum class Action { kReplaceMain, kClear, kBuildInner, kReplaceOther, kUnregisterItself };
Action g_action = Action::kReplaceMain;

class UsesTheFactory : public BT::SyncActionNode {
 public:
  UsesTheFactory(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {
    switch (g_action) {
      case Action::kReplaceMain:
        g_factory->registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
            <BehaviorTree ID="Main"><AlwaysFailure/></BehaviorTree></root>)");
        break;
      case Action::kClear:
        g_factory->clearRegisteredBehaviorTrees();
        break;
      case Action::kBuildInner:
        inner_ = g_factory->createTree("Inner");
        break;
      case Action::kReplaceOther:
        g_factory->unregisterBuilder("Other");
        g_factory->registerSimpleAction(
            "Other", [](BT::TreeNode&) { return NodeStatus::FAILURE; });
        break;
      case Action::kUnregisterItself:
        g_factory->unregisterBuilder("UsesTheFactory");
        break;
    }
  }
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    return g_action == Action::kBuildInner ? inner_.tickWhileRunning() : NodeStatus::SUCCESS;
  }

 private:
  BT::Tree inner_;
};

class ReentrantBuild : public ::testing::Test {
 protected:
  ReentrantBuild() {
    g_factory = &factory;
    factory.registerNodeType<UsesTheFactory>("UsesTheFactory");
  }
  ~ReentrantBuild() override { g_factory = nullptr; }
  BT::BehaviorTreeFactory factory;
};

// Nodes after the constructor's element, and a subtree, are read from the
// document being built (ASan: heap-use-after-free in the builder).
const char* const kMain = R"(<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <UsesTheFactory/>
      <AlwaysSuccess name="after"/>
      <Inverter><AlwaysFailure name="deep"/></Inverter>
    </Sequence>
  </BehaviorTree>
</root>)";

}  // namespace

TEST_F(ReentrantBuild, AConstructorReplacingTheTreeBeingBuilt_TheBuildUsesTheOldDefinition) {
  g_action = Action::kReplaceMain;
  factory.registerBehaviorTreeFromText(kMain);
  auto tree = factory.createTree("Main");
  EXPECT_EQ(tree.subtrees[0]->nodes.size(), 5u);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  // The new definition is the registered one from then on.
  g_action = Action::kBuildInner;  // not used: the new Main has no such node
  auto replaced = factory.createTree("Main");
  EXPECT_EQ(replaced.tickWhileRunning(), NodeStatus::FAILURE);
}

TEST_F(ReentrantBuild, AConstructorClearingTheTrees_TheBuildEndsWithItsDocument) {
  g_action = Action::kClear;
  factory.registerBehaviorTreeFromText(kMain);
  auto tree = factory.createTree("Main");
  EXPECT_EQ(tree.subtrees[0]->nodes.size(), 5u);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_TRUE(factory.registeredBehaviorTrees().empty());
}

TEST_F(ReentrantBuild, ATreeBuiltByAConstructor_KeepsTheOuterTreesWarnings) {
  g_action = Action::kBuildInner;
  factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
    <BehaviorTree ID="Inner"><AlwaysSuccess/></BehaviorTree>
    <BehaviorTree ID="Main">
      <Sequence>
        <Repeat><AlwaysSuccess/></Repeat>
        <UsesTheFactory/>
        <Parallel success_count="3"><AlwaysSuccess/></Parallel>
      </Sequence>
    </BehaviorTree>
  </root>)");
  auto tree = factory.createTree("Main");
  const auto& warnings = factory.creationWarnings();
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].message.find("Repeat"), std::string::npos) << warnings[0].message;
  EXPECT_NE(warnings[1].message.find("Parallel"), std::string::npos) << warnings[1].message;
}

// The builder of a node type is found once per tree build, and the build
// keeps its own copy: a constructor that unregisters or replaces a builder
// changes the trees built after this one (ASan: heap-use-after-free of the
// factory's erased entry, also when the builder running is the one erased).
TEST_F(ReentrantBuild, AConstructorReplacingABuilder_TheBuildKeepsTheBuilderItFound) {
  g_action = Action::kReplaceOther;
  factory.registerSimpleAction("Other",
                               [](BT::TreeNode&) { return NodeStatus::SUCCESS; });
  const char* const xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><Other/><UsesTheFactory/><Other/></Sequence></BehaviorTree></root>)";
  auto tree = factory.createTreeFromText(xml);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);  // both Other: the old builder
  g_action = Action::kClear;  // the next build's constructor leaves the builders alone
  auto next = factory.createTreeFromText(xml);
  EXPECT_EQ(next.tickWhileRunning(), NodeStatus::FAILURE);  // the new one
}

TEST_F(ReentrantBuild, AConstructorUnregisteringItsOwnBuilder_TheBuildFinishes) {
  g_action = Action::kUnregisterItself;
  auto tree =
      factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><UsesTheFactory/><UsesTheFactory/></Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.subtrees[0]->nodes.size(), 3u);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(factory.builders().count("UsesTheFactory"), 0u);
  EXPECT_THROW(
      factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <UsesTheFactory/></BehaviorTree></root>)"),
      BT::RuntimeError);
}

// A node a substitution rule builds goes through the factory's builder too.
class UnregistersItselfWhenSubstituted : public BT::SyncActionNode {
 public:
  UnregistersItselfWhenSubstituted(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {
    g_factory->unregisterBuilder("Substitute");
  }
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    return label == "kept" ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
  std::string label;
};

TEST_F(ReentrantBuild, ASubstituteUnregisteringItsOwnBuilder_TheBuildFinishes) {
  const std::string label = "kept";  // read by the builder after the constructor
  factory.registerBuilder(
      BT::CreateManifest<UnregistersItselfWhenSubstituted>("Substitute"),
      [label](const std::string& name, const BT::NodeConfig& config) {
        auto node = std::make_unique<UnregistersItselfWhenSubstituted>(name, config);
        node->label = label;
        return node;
      });
  factory.registerSimpleAction("Target",
                               [](BT::TreeNode&) { return NodeStatus::FAILURE; });
  factory.addSubstitutionRule("Target", "Substitute");
  auto tree =
      factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><Target/></Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(factory.builders().count("Substitute"), 0u);
}

TEST_F(ReentrantBuild,
       ASubstituteBuilderUnregisteringTheOriginal_TheOriginalStillBuildsTheNode) {
  // A substitute's builder that returns no node leaves the node to the
  // original type's builder, which that builder's own code just erased.
  factory.registerSimpleAction("Target",
                               [](BT::TreeNode&) { return NodeStatus::FAILURE; });
  factory.registerBuilder(BT::CreateManifest<BT::AlwaysSuccessNode>("GivesNothing"),
                          [](const std::string&, const BT::NodeConfig&) {
                            g_factory->unregisterBuilder("Target");
                            return std::unique_ptr<BT::TreeNode>();
                          });
  factory.addSubstitutionRule("Target", "GivesNothing");
  auto tree =
      factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><Target/></Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::FAILURE);  // Target's own action
  EXPECT_EQ(factory.builders().count("Target"), 0u);
}
