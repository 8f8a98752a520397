// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// BehaviorTreeFactory: registration, built-ins, substitution rules, moves.
#include <gtest/gtest.h>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;
using canopy_test::SyncAction;

namespace {

class WithExtraArgument : public BT::SyncActionNode {
 public:
  WithExtraArgument(const std::string& name, const BT::NodeConfig& config, int* counter)
      : BT::SyncActionNode(name, config), counter_(counter) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    (*counter_)++;
    return NodeStatus::SUCCESS;
  }

 private:
  int* counter_;
};

class WithMetadata : public BT::SyncActionNode {
 public:
  WithMetadata(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  static BT::KeyValueVector metadata() { return {{"category", "test"}}; }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

}  // namespace

TEST(Factory, Builtins_AreTheFortyTwoIdsOf4x) {
  BT::BehaviorTreeFactory factory;
  const auto& builtins = factory.builtinNodes();
  EXPECT_EQ(builtins.size(), 42u);
  for (const char* id :
       {"Sequence", "AsyncSequence", "SequenceWithMemory", "Fallback", "AsyncFallback",
        "ReactiveSequence", "ReactiveFallback", "Parallel", "ParallelAll", "IfThenElse",
        "WhileDoElse", "TryCatch", "Switch2", "Switch3", "Switch4", "Switch5", "Switch6",
        "Inverter", "ForceSuccess", "ForceFailure", "Repeat", "RetryUntilSuccessful",
        "KeepRunningUntilFailure", "Delay", "Timeout", "RunOnce", "Precondition", "LoopInt",
        "LoopBool", "LoopDouble", "LoopString", "SkipUnlessUpdated", "WaitValueUpdate",
        "SubTree", "AlwaysSuccess", "AlwaysFailure", "Script", "SetBlackboard",
        "UnsetBlackboard", "Sleep", "WasEntryUpdated", "ScriptCondition"}) {
    EXPECT_EQ(builtins.count(id), 1u) << id;
    EXPECT_EQ(factory.manifests().count(id), 1u) << id;
  }
  EXPECT_EQ(factory.manifests().at("Parallel").type, BT::NodeType::CONTROL);
  EXPECT_EQ(factory.manifests().at("SubTree").type, BT::NodeType::SUBTREE);
  EXPECT_EQ(factory.manifests().at("ScriptCondition").type, BT::NodeType::CONDITION);
}

TEST(Factory, RegisteringAnIdTwice_Throws) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<SyncAction>("Mine");
  EXPECT_THROW(factory.registerNodeType<SyncAction>("Mine"), BT::BehaviorTreeException);
  EXPECT_THROW(factory.registerNodeType<SyncAction>("Sequence"), BT::BehaviorTreeException);
  EXPECT_EQ(factory.builtinNodes().count("Mine"), 0u);
}

// No XML element can be named "": the registration could only be a slip.
TEST(Factory, AnEmptyRegistrationId_IsRefused) {
  BT::BehaviorTreeFactory factory;
  const auto ids_before = factory.builders().size();
  const auto tick = [](BT::TreeNode&) { return BT::NodeStatus::SUCCESS; };
  try {
    factory.registerSimpleAction("", tick);
    FAIL() << "no exception";
  } catch (const BT::BehaviorTreeException& err) {
    EXPECT_STREQ(err.what(), "registerBuilder: the registration ID is empty");
  }
  EXPECT_THROW(factory.registerSimpleCondition("", tick), BT::BehaviorTreeException);
  EXPECT_EQ(factory.builders().size(), ids_before);
  EXPECT_EQ(factory.manifests().count(""), 0u);
}

TEST(Factory, Unregister_RemovesUserIdsButNotBuiltins) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<SyncAction>("Mine");
  EXPECT_TRUE(factory.unregisterBuilder("Mine"));
  EXPECT_FALSE(factory.unregisterBuilder("Mine"));
  EXPECT_THROW(factory.unregisterBuilder("Sequence"), BT::LogicError);
  EXPECT_EQ(factory.manifests().count("Mine"), 0u);
}

TEST(Factory, ExtraConstructorArguments_AreForwarded) {
  BT::BehaviorTreeFactory factory;
  int counter = 0;
  factory.registerNodeType<WithExtraArgument>("Counting", &counter);
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><Counting/><Counting/></Sequence>)"));
  tree.tickOnce();
  EXPECT_EQ(counter, 2);
}

TEST(Factory, Metadata_IsPartOfTheManifestAndReplaceable) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<WithMetadata>("Meta");
  EXPECT_EQ(factory.manifests().at("Meta").metadata,
            (BT::KeyValueVector{{"category", "test"}}));
  factory.addMetadataToManifest("Meta", {{"a", "b"}});
  EXPECT_EQ(factory.manifests().at("Meta").metadata, (BT::KeyValueVector{{"a", "b"}}));
  EXPECT_THROW(factory.addMetadataToManifest("Nope", {}), std::runtime_error);
}

TEST(Factory, SimpleNodes_HaveTheirTypesAndPorts) {
  BT::BehaviorTreeFactory factory;
  factory.registerSimpleAction(
      "Say", [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
      {BT::InputPort<std::string>("msg")});
  factory.registerSimpleCondition("Check", [](BT::TreeNode&) { return NodeStatus::FAILURE; });
  factory.registerSimpleDecorator("Flip", [](NodeStatus child, BT::TreeNode&) {
    return child == NodeStatus::SUCCESS ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
  });
  EXPECT_EQ(factory.manifests().at("Say").type, BT::NodeType::ACTION);
  EXPECT_EQ(factory.manifests().at("Say").ports.count("msg"), 1u);
  EXPECT_EQ(factory.manifests().at("Check").type, BT::NodeType::CONDITION);
  EXPECT_EQ(factory.manifests().at("Flip").type, BT::NodeType::DECORATOR);
  auto tree = factory.createTreeFromText(mainTree(R"(<Flip><Check/></Flip>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(Factory, MovedFactory_StillCreatesTrees) {
  BT::BehaviorTreeFactory original;
  canopy_test::registerTestNodes(original);
  original.registerBehaviorTreeFromText(mainTree(R"(<SyncAction/>)"));
  BT::BehaviorTreeFactory moved(std::move(original));
  auto tree = moved.createTree("Main");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  BT::BehaviorTreeFactory assigned;
  assigned = std::move(moved);
  auto again = assigned.createTreeFromText(mainTree(R"(<SyncAction/>)"));
  EXPECT_EQ(again.tickOnce(), NodeStatus::SUCCESS);
}

TEST(Factory, TreeOutlivesTheFactory) {
  BT::Tree tree;
  {
    BT::BehaviorTreeFactory factory;
    canopy_test::registerTestNodes(factory);
    tree = factory.createTreeFromText(mainTree(R"(<Sequence><SyncAction/></Sequence>)"));
  }
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  const BT::TreeNode* root = tree.rootNode();
  EXPECT_EQ(root->config().manifest->registration_ID, "Sequence");
}

TEST(Factory, InstantiateUnknownId_Throws) {
  BT::BehaviorTreeFactory factory;
  EXPECT_THROW(static_cast<void>(factory.instantiateTreeNode("x", "Nope", {})),
               BT::RuntimeError);
}

TEST(Factory, StringSubstitution_ReplacesMatchingNodes) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.addSubstitutionRule("bad*", "AlwaysSuccess");
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <AlwaysFailure name="bad_one"/>
      <AlwaysFailure name="bad_two"/>
    </Sequence>)"));
  // both failing nodes were replaced by AlwaysSuccess, keeping their IDs
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  const auto nodes = tree.getNodesByPath("bad_one");
  ASSERT_EQ(nodes.size(), 1u);
  EXPECT_EQ(nodes[0]->registrationName(), "AlwaysFailure");
  // Rules are tried in insertion order: "bad*" still wins for bad_two.
  factory.addSubstitutionRule("bad_two", "NotRegistered");
  EXPECT_EQ(factory.createTree("Main").tickOnce(), NodeStatus::SUCCESS);
  factory.clearSubstitutionRules();
  factory.addSubstitutionRule("bad_two", "NotRegistered");
  EXPECT_THROW(static_cast<void>(factory.createTree("Main")), BT::RuntimeError);
}

TEST(Factory, TestNodeSubstitution_ReturnsTheConfiguredStatusAndRunsScripts) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  BT::TestNodeConfig mock;
  mock.return_status = NodeStatus::FAILURE;
  mock.failure_script = "mocked := 1";
  factory.addSubstitutionRule("hardware", mock);
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="hardware"/>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("mocked"), 1);
  EXPECT_EQ(factory.substitutionRules().size(), 1u);
  factory.clearSubstitutionRules();
  EXPECT_TRUE(factory.substitutionRules().empty());
}

TEST(Factory, ScriptingEnums_RegisteringAnotherValueThrows) {
  BT::BehaviorTreeFactory factory;
  factory.registerScriptingEnum("RED", 1);
  factory.registerScriptingEnum("RED", 1);
  EXPECT_THROW(factory.registerScriptingEnum("RED", 2), BT::LogicError);
  EXPECT_EQ(factory.scriptingEnums()->at("RED"), 1);
}

TEST(Factory, LibraryVersion_Is4100) {
  EXPECT_EQ(BT::LibraryVersionNumber(), 41000);
  EXPECT_STREQ(BT::LibraryVersionString(), "4.10.0");
}

TEST(Factory, BuilderReturningNoNode_IsALocatedError) {
  BT::BehaviorTreeFactory factory;
  factory.registerBuilder(
      {BT::NodeType::ACTION, "Nothing", {}, {}},
      [](const std::string&, const BT::NodeConfig&) { return std::unique_ptr<BT::TreeNode>(); });
  try {
    (void)factory.createTreeFromText(mainTree("<Sequence>\n<Nothing name=\"void\"/></Sequence>"));
    FAIL() << "a tree with a missing node must not build";
  } catch (const BT::RuntimeError& err) {
    const std::string message = err.what();
    EXPECT_NE(message.find("The builder of node type [Nothing] returned no node"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find(":4:"), std::string::npos) << message;  // the element's line
  }
  EXPECT_THROW((void)factory.instantiateTreeNode("void", "Nothing", {}), BT::RuntimeError);
}
