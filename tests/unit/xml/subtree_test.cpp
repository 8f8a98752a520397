// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// SubTree elements (spec 05 §5, §6.1, §7; 04 §6.2-6.4): remapping with {key}
// and {=}, typed literals, _autoremap, '@' root keys, nested remapping,
// Tree::subtrees bookkeeping and TreeNodesModel defaults.
#include <gtest/gtest.h>

#include <string>
#include <typeindex>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/decorators/subtree_node.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "test_nodes.h"

namespace {

using canopy_test::mainTree;

const BT::NodeConfig& cfg(const BT::TreeNode* node) { return node->config(); }

/// Writes its `value` input into its `out` output.
class WriteInt : public BT::SyncActionNode {
 public:
  WriteInt(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("value"), BT::OutputPort<int>("out")};
  }
  BT::NodeStatus tick() override {
    auto value = getInput<int>("value");
    if (!value) {
      error = value.error();
      return BT::NodeStatus::FAILURE;
    }
    auto res = setOutput("out", *value);
    if (!res) {
      error = res.error();
      return BT::NodeStatus::FAILURE;
    }
    return BT::NodeStatus::SUCCESS;
  }
  std::string error;
};

/// Reads `in` as int.
class ReadInt : public BT::SyncActionNode {
 public:
  ReadInt(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("in")}; }
  BT::NodeStatus tick() override {
    auto res = getInput<int>("in");
    if (!res) {
      error = res.error();
      return BT::NodeStatus::FAILURE;
    }
    value = *res;
    return BT::NodeStatus::SUCCESS;
  }
  int value = -1;
  std::string error;
};

/// Writes a double through an untyped output port and records a LogicError.
class WriteDoubleUntyped : public BT::SyncActionNode {
 public:
  WriteDoubleUntyped(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::OutputPort("out")}; }
  BT::NodeStatus tick() override {
    try {
      auto res = setOutput("out", 3.5);
      return res ? BT::NodeStatus::SUCCESS : BT::NodeStatus::FAILURE;
    } catch (const BT::LogicError& e) {
      error = e.what();
      return BT::NodeStatus::FAILURE;
    }
  }
  std::string error;
};

class XmlSubTree : public ::testing::Test {
 protected:
  void SetUp() override {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<WriteInt>("WriteInt");
    factory.registerNodeType<ReadInt>("ReadInt");
    factory.registerNodeType<WriteDoubleUntyped>("WriteDoubleUntyped");
  }
  BT::BehaviorTreeFactory factory;
};

std::type_index typeOf(const BT::Blackboard::Ptr& bb, const std::string& key) {
  auto entry = bb->getEntry(key);
  if (!entry) {
    return typeid(void);
  }
  return entry->value.type();
}

//---------------------------------------------------------------- remapping

TEST_F(XmlSubTree, WritesParentEntry_WhenPortRemappedWithBraces) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" inner="{outer}"/>)",
      R"(<BehaviorTree ID="Sub"><WriteInt value="7" out="{inner}"/></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("outer"), 7);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("inner"), nullptr);
  EXPECT_TRUE(tree.subtrees[1]->blackboard->getKeys().empty());
}

TEST_F(XmlSubTree, ReadsParentEntry_WhenPortRemappedWithBraces) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" inner="{outer}"/>)",
      R"(<BehaviorTree ID="Sub"><ReadInt name="reader" in="{inner}"/></BehaviorTree>)"));
  tree.rootBlackboard()->set("outer", 11);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(tree, "reader")->value, 11);
}

TEST_F(XmlSubTree, UsesSameName_WhenRemappedWithEquals) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" shared="{=}"/>)",
      R"(<BehaviorTree ID="Sub"><WriteInt value="3" out="{shared}"/></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("shared"), 3);
}

TEST_F(XmlSubTree, KeepsKeysLocal_WhenNotRemappedAndNoAutoremap) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub"/>)",
      R"(<BehaviorTree ID="Sub"><WriteInt value="3" out="{local}"/></BehaviorTree>)"));
  tree.rootBlackboard()->set("local", 100);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("local"), 100);
  EXPECT_EQ(tree.subtrees[1]->blackboard->get<int>("local"), 3);
}

TEST_F(XmlSubTree, StoresLiteralsWithPreservedNumericType) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" i="42" neg="-7" big="3000000000" d="3.5" e="1e3" s="hello" t="true" v="1;2;3" mixed="12abc"/>)",
      R"(<BehaviorTree ID="Sub"><AlwaysSuccess/></BehaviorTree>)"));
  auto bb = tree.subtrees[1]->blackboard;
  EXPECT_EQ(typeOf(bb, "i"), std::type_index(typeid(int)));
  EXPECT_EQ(bb->get<int>("i"), 42);
  EXPECT_EQ(typeOf(bb, "neg"), std::type_index(typeid(int)));
  EXPECT_EQ(bb->get<int>("neg"), -7);
  EXPECT_EQ(typeOf(bb, "big"), std::type_index(typeid(int64_t)));
  EXPECT_EQ(bb->get<int64_t>("big"), 3000000000LL);
  EXPECT_EQ(typeOf(bb, "d"), std::type_index(typeid(double)));
  EXPECT_DOUBLE_EQ(bb->get<double>("d"), 3.5);
  EXPECT_EQ(typeOf(bb, "e"), std::type_index(typeid(double)));
  EXPECT_DOUBLE_EQ(bb->get<double>("e"), 1000.0);
  EXPECT_EQ(typeOf(bb, "s"), std::type_index(typeid(std::string)));
  EXPECT_EQ(bb->get<std::string>("s"), "hello");
  EXPECT_EQ(typeOf(bb, "t"), std::type_index(typeid(std::string)));
  EXPECT_EQ(typeOf(bb, "v"), std::type_index(typeid(std::string)));
  EXPECT_EQ(bb->get<std::string>("v"), "1;2;3");
  EXPECT_EQ(typeOf(bb, "mixed"), std::type_index(typeid(std::string)));
  EXPECT_EQ(tree.rootBlackboard()->getEntry("i"), nullptr);
}

TEST_F(XmlSubTree, NumericLiteralEntries_TakeTextWritesAsAnEntryOfTheirTypeDoes) {
  // 04 §6.4 (a): text written into a typed entry is converted by the type's
  // converter. The literal's entry had none, so SetBlackboard was refused
  // ("once declared, the type of a port shall not change").
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" count="0" big="3000000000" ratio="0.5"/>)",
      R"(<BehaviorTree ID="Sub"><Sequence>
           <SetBlackboard output_key="count" value="5"/>
           <SetBlackboard output_key="big" value="4000000000"/>
           <SetBlackboard output_key="ratio" value="2.25"/>
         </Sequence></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  auto bb = tree.subtrees[1]->blackboard;
  EXPECT_EQ(typeOf(bb, "count"), std::type_index(typeid(int)));
  EXPECT_EQ(bb->get<int>("count"), 5);
  EXPECT_EQ(bb->get<int64_t>("big"), 4000000000LL);
  EXPECT_DOUBLE_EQ(bb->get<double>("ratio"), 2.25);
  // Text that is not a number is still refused, naming the key.
  EXPECT_THROW(bb->set("count", std::string("many")), std::exception);
}

TEST_F(XmlSubTree, PassesLiteralToInnerPort) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" param="21"/>)",
      R"(<BehaviorTree ID="Sub"><ReadInt name="reader" in="{param}"/></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(tree, "reader")->value, 21);
}

TEST_F(XmlSubTree, KeepsRawRemappingInSubTreeNodePorts) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<SubTree ID="Sub" name="sub" a="{x}" b="5"/>)",
               R"(<BehaviorTree ID="Sub"><AlwaysSuccess/></BehaviorTree>)"));
  auto* node = canopy_test::findNode<BT::SubTreeNode>(tree, "sub");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(cfg(node).input_ports.at("a"), "{x}");
  EXPECT_EQ(cfg(node).input_ports.at("b"), "5");
  EXPECT_EQ(node->registrationName(), "SubTree");
}

//---------------------------------------------------------------- autoremap

TEST_F(XmlSubTree, SharesParentKeys_WhenAutoremapTrue) {
  for (const char* flag : {"true", "1"}) {
    auto tree = factory.createTreeFromText(mainTree(
        std::string("<SubTree ID=\"Sub\" _autoremap=\"") + flag + "\"/>",
        R"(<BehaviorTree ID="Sub"><Sequence><ReadInt name="reader" in="{a}"/><WriteInt value="5" out="{b}"/></Sequence></BehaviorTree>)"));
    tree.rootBlackboard()->set("a", 9);
    EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS) << flag;
    EXPECT_EQ(canopy_test::findNode<ReadInt>(tree, "reader")->value, 9) << flag;
    EXPECT_EQ(tree.rootBlackboard()->get<int>("b"), 5) << flag;
    EXPECT_EQ(tree.subtrees[1]->blackboard->getEntry("b"),
              tree.rootBlackboard()->getEntry("b"));
  }
}

TEST_F(XmlSubTree, KeepsKeysLocal_WhenAutoremapFalse) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" _autoremap="false"/>)",
      R"(<BehaviorTree ID="Sub"><WriteInt value="5" out="{b}"/></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("b"), nullptr);
  EXPECT_EQ(tree.subtrees[1]->blackboard->get<int>("b"), 5);
}

TEST_F(XmlSubTree, KeepsUnderscoreKeysPrivate_WhenAutoremapTrue) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" _autoremap="true"/>)",
      R"(<BehaviorTree ID="Sub"><WriteInt value="5" out="{_private}"/></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("_private"), nullptr);
  EXPECT_EQ(tree.subtrees[1]->blackboard->get<int>("_private"), 5);
}

TEST_F(XmlSubTree, PrefersExplicitRemappingAndStoresLiterals_WhenAutoremapTrue) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub" _autoremap="true" b="{elsewhere}" lit="5"/>)",
      R"(<BehaviorTree ID="Sub"><WriteInt value="{lit}" out="{b}"/></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("elsewhere"), 5);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("b"), nullptr);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("lit"), nullptr);
  auto keys = tree.subtrees[1]->blackboard->getKeys();
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0], "lit");
}

//---------------------------------------------------------------- '@' and nesting

TEST_F(XmlSubTree, ReachesRootBlackboard_WhenKeyStartsWithAt) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<SubTree ID="Outer"/>)",
               R"(<BehaviorTree ID="Outer"><SubTree ID="Inner"/></BehaviorTree>
<BehaviorTree ID="Inner"><Sequence><ReadInt name="reader" in="{@config}"/><WriteInt value="{@config}" out="{@result}"/></Sequence></BehaviorTree>)"));
  tree.rootBlackboard()->set("config", 4);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(tree, "reader")->value, 4);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("result"), 4);
  ASSERT_EQ(tree.subtrees.size(), 3u);
  EXPECT_TRUE(tree.subtrees[1]->blackboard->getKeys().empty());
  EXPECT_TRUE(tree.subtrees[2]->blackboard->getKeys().empty());
}

TEST_F(XmlSubTree, PropagatesWriteToRoot_WhenThreeLevelsRemapped) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<SubTree ID="A" x="{top}"/>)",
               R"(<BehaviorTree ID="A"><SubTree ID="B" y="{x}"/></BehaviorTree>
<BehaviorTree ID="B"><SubTree ID="C" z="{y}"/></BehaviorTree>
<BehaviorTree ID="C"><WriteInt value="99" out="{z}"/></BehaviorTree>)"));
  ASSERT_EQ(tree.subtrees.size(), 4u);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("top"), 99);
  for (size_t i = 1; i < 4; ++i) {
    EXPECT_TRUE(tree.subtrees[i]->blackboard->getKeys().empty()) << i;
  }
  EXPECT_EQ(tree.subtrees[3]->blackboard->getEntry("z"),
            tree.rootBlackboard()->getEntry("top"));
  // The entry was created at creation time with the writer's port type.
  EXPECT_EQ(tree.rootBlackboard()->entryInfo("top")->type(),
            std::type_index(typeid(int)));
}

TEST_F(XmlSubTree, ChecksTypes_WhenSubtreeWritesThroughRemappedKey) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<Sequence><WriteInt value="1" out="{num}"/><SubTree ID="Sub" inner="{num}"/></Sequence>)",
      R"(<BehaviorTree ID="Sub"><WriteDoubleUntyped name="w" out="{inner}"/></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::FAILURE);
  auto* writer = canopy_test::findNode<WriteDoubleUntyped>(tree, "w");
  ASSERT_NE(writer, nullptr);
  EXPECT_NE(writer->error.find("once declared, the type of a port shall not change"),
            std::string::npos)
      << writer->error;
  EXPECT_EQ(tree.rootBlackboard()->get<int>("num"), 1);
}

//---------------------------------------------------------------- Tree::subtrees

TEST_F(XmlSubTree, ListsSubtreesInCreationOrderWithInstanceNames) {
  auto tree = factory.createTreeFromText(mainTree(R"(
<Sequence>
  <SubTree ID="A" name="first"/>
  <SubTree ID="B"/>
</Sequence>)",
                                                  R"(
<BehaviorTree ID="A"><Sequence><SubTree ID="C"/></Sequence></BehaviorTree>
<BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
<BehaviorTree ID="C"><AlwaysSuccess/></BehaviorTree>)"));
  // UIDs: Sequence 1, SubTree A 2, A/Sequence 3, SubTree C 4, C/AlwaysSuccess 5,
  // SubTree B 6, B/AlwaysSuccess 7.
  ASSERT_EQ(tree.subtrees.size(), 4u);
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "Main");
  EXPECT_EQ(tree.subtrees[0]->instance_name, "");
  EXPECT_EQ(tree.subtrees[1]->tree_ID, "A");
  EXPECT_EQ(tree.subtrees[1]->instance_name, "first");
  EXPECT_EQ(tree.subtrees[2]->tree_ID, "C");
  EXPECT_EQ(tree.subtrees[2]->instance_name, "first/C::4");
  EXPECT_EQ(tree.subtrees[3]->tree_ID, "B");
  EXPECT_EQ(tree.subtrees[3]->instance_name, "B::6");

  // nodes: pre-order, front() is the root; SubTree nodes belong to the parent.
  ASSERT_EQ(tree.subtrees[0]->nodes.size(), 3u);
  EXPECT_EQ(tree.subtrees[0]->nodes.front()->fullPath(), "Sequence::1");
  EXPECT_EQ(tree.subtrees[0]->nodes[1]->fullPath(), "first");
  EXPECT_EQ(tree.subtrees[0]->nodes[2]->fullPath(), "B::6");
  ASSERT_EQ(tree.subtrees[1]->nodes.size(), 2u);
  EXPECT_EQ(tree.subtrees[1]->nodes.front()->fullPath(), "first/Sequence::3");
  EXPECT_EQ(tree.subtrees[1]->nodes[1]->fullPath(), "first/C::4");
  ASSERT_EQ(tree.subtrees[2]->nodes.size(), 1u);
  EXPECT_EQ(tree.subtrees[2]->nodes.front()->fullPath(), "first/C::4/AlwaysSuccess::5");
  EXPECT_EQ(tree.subtrees[2]->nodes.front()->UID(), 5);
  ASSERT_EQ(tree.subtrees[3]->nodes.size(), 1u);
  EXPECT_EQ(tree.subtrees[3]->nodes.front()->fullPath(), "B::6/AlwaysSuccess::7");
}

TEST_F(XmlSubTree, ChainsBlackboardsToParents) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="A"/>)", R"(<BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
<BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>)"));
  ASSERT_EQ(tree.subtrees.size(), 3u);
  EXPECT_EQ(tree.subtrees[1]->blackboard->parent(), tree.subtrees[0]->blackboard);
  EXPECT_EQ(tree.subtrees[2]->blackboard->parent(), tree.subtrees[1]->blackboard);
  EXPECT_NE(tree.subtrees[1]->blackboard, tree.subtrees[0]->blackboard);
  EXPECT_EQ(tree.subtrees[2]->blackboard->rootBlackboard(), tree.rootBlackboard().get());
}

TEST_F(XmlSubTree, GivesEachInstanceItsOwnBlackboard_WhenSubtreeUsedTwice) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<Sequence><SubTree ID="S" name="one" v="1"/><SubTree ID="S" name="two" v="2"/></Sequence>)",
      R"(<BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree>)"));
  ASSERT_EQ(tree.subtrees.size(), 3u);
  EXPECT_EQ(tree.subtrees[1]->instance_name, "one");
  EXPECT_EQ(tree.subtrees[2]->instance_name, "two");
  EXPECT_EQ(tree.subtrees[1]->blackboard->get<int>("v"), 1);
  EXPECT_EQ(tree.subtrees[2]->blackboard->get<int>("v"), 2);
}

//---------------------------------------------------------------- TreeNodesModel defaults

const char* kModelExtra = R"(
<BehaviorTree ID="Sub"><Sequence><ReadInt name="reader" in="{goal}"/><WriteInt value="{goal}" out="{result}"/></Sequence></BehaviorTree>
<TreeNodesModel>
  <SubTree ID="Sub">
    <input_port name="goal" default="7"/>
    <output_port name="result" default="{res}"/>
  </SubTree>
</TreeNodesModel>)";

TEST_F(XmlSubTree, UsesModelDefaults_WhenPortsNotRemapped) {
  auto tree = factory.createTreeFromText(mainTree(R"(<SubTree ID="Sub"/>)", kModelExtra));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(tree, "reader")->value, 7);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("res"), 7);
}

// A port repeated in a model, or a second model of the same ID (here or in a
// later document), is merged by name, the last one read winning, as in 4.x:
// the list held both, the last default was used, the first written by
// WriteTreeToXML, and a port without a default followed by one with it was
// refused as not remapped.
TEST_F(XmlSubTree, ModelsOfOneIdMergeByPortName_TheLastReadWins) {
  const char* sub =
      R"(<BehaviorTree ID="Sub"><Sequence><ReadInt name="reader" in="{goal}"/>
           <ReadInt name="kept_reader" in="{kept}"/></Sequence></BehaviorTree>)";
  auto repeated =
      factory.createTreeFromText(mainTree(R"(<SubTree ID="Sub"/>)", std::string(sub) + R"(
      <TreeNodesModel>
        <SubTree ID="Sub"><input_port name="goal"/><input_port name="goal" default="5"/>
                          <input_port name="kept" default="3"/></SubTree>
      </TreeNodesModel>)"));
  EXPECT_EQ(repeated.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(repeated, "reader")->value, 5);
  const std::string written = BT::WriteTreeToXML(repeated, false, false);
  EXPECT_NE(written.find(R"(goal="5")"), std::string::npos) << written;

  // A later document's model of the same ID: its port replaces this one's,
  // a port it does not name stays, and its new port is required.
  factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4"><TreeNodesModel>
      <SubTree ID="Sub"><input_port name="goal" default="8"/>
                        <input_port name="extra"/></SubTree>
    </TreeNodesModel></root>)");
  EXPECT_THROW(factory.createTree("Main"), BT::RuntimeError);  // extra is not remapped
  auto merged = factory.createTreeFromText(
      mainTree(R"(<SubTree ID="Sub" extra="1"/>)", std::string(sub)));
  EXPECT_EQ(merged.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(merged, "reader")->value, 8);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(merged, "kept_reader")->value, 3);
}

TEST_F(XmlSubTree, PrefersElementRemapping_OverModelDefaults) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<SubTree ID="Sub" goal="9" result="{mine}"/>)", kModelExtra));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(tree, "reader")->value, 9);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("mine"), 9);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("res"), nullptr);
}

TEST_F(XmlSubTree, IgnoresModelDefaults_WhenAutoremapOn) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<SubTree ID="Sub" _autoremap="true"/>)", kModelExtra));
  EXPECT_EQ(tree.subtrees[1]->blackboard->getEntry("goal") == nullptr ||
                tree.subtrees[1]->blackboard->getEntry("goal")->value.empty(),
            true);
  tree.rootBlackboard()->set("goal", 3);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(tree, "reader")->value, 3);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("result"), 3);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("res"), nullptr);
}

TEST_F(XmlSubTree, KeepsSubtreeModels_AfterClearRegisteredBehaviorTrees) {
  factory.registerBehaviorTreeFromText(mainTree(R"(<SubTree ID="Sub"/>)", kModelExtra));
  factory.clearRegisteredBehaviorTrees();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<SubTree ID="Sub"/>)",
      R"(<BehaviorTree ID="Sub"><ReadInt name="reader" in="{goal}"/></BehaviorTree>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<ReadInt>(tree, "reader")->value, 7);
}

}  // namespace
