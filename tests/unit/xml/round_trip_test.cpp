// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// XML -> tree -> XML -> tree: WriteTreeToXML keeps what defines the tree
// (names, remapping, _autoremap, conditions, the main tree), so its output
// loads back as the same tree, and writing that tree again gives the same text.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;

// What makes two trees "the same": per node, in pre-order, its path, type,
// registration ID, UID and ports; per subtree, its ID and instance path.
std::vector<std::string> structureOf(const BT::Tree& tree) {
  std::vector<std::string> out;
  for (const auto& subtree : tree.subtrees) {
    out.push_back("tree " + subtree->tree_ID + " @" + subtree->instance_name);
  }
  tree.applyVisitor([&out](const BT::TreeNode* node) {
    std::string line = node->fullPath() + " [" + node->registrationName() + "] uid=" +
                       std::to_string(node->UID()) + " name=" + node->name();
    // (Sorted: a hash map's order says nothing about the tree.)
    const auto sorted = [](const BT::PortsRemapping& ports) {
      return std::map<std::string, std::string>(ports.begin(), ports.end());
    };
    for (const auto& [port, value] : sorted(node->config().input_ports)) {
      line += " in:" + port + "=" + value;
    }
    for (const auto& [port, value] : sorted(node->config().output_ports)) {
      line += " out:" + port + "=" + value;
    }
    for (const auto& [cond, script] : node->config().pre_conditions) {
      line += " " + BT::toStr(cond) + "=" + script;
    }
    for (const auto& [cond, script] : node->config().post_conditions) {
      line += " " + BT::toStr(cond) + "=" + script;
    }
    out.push_back(line);
  });
  return out;
}

void expectRoundTrip(const BT::Tree& original) {
  for (bool metadata : {true, false}) {
    const std::string first_xml = BT::WriteTreeToXML(original, metadata, true);
    BT::BehaviorTreeFactory reader_factory;
    canopy_test::registerTestNodes(reader_factory);
    auto copy = reader_factory.createTreeFromText(first_xml);  // a fresh factory
    EXPECT_EQ(structureOf(copy), structureOf(original)) << first_xml;
    EXPECT_EQ(BT::WriteTreeToXML(copy, metadata, true), first_xml);
  }
}

}  // namespace

TEST(RoundTrip, MissionFileWithSubtreesScriptsAndBothNodeForms) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree =
      factory.createTreeFromFile(std::filesystem::path(CANOPY_TEST_DATA_DIR) / "mission.xml");
  expectRoundTrip(tree);
}

TEST(RoundTrip, SubtreeUsedTwiceWithRemappingAndAutoremap) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence>
           <Script code="x := 1; y := 2; v := 3"/>
           <SubTree ID="Step" name="first" v="{x}"/>
           <SubTree ID="Step" _autoremap="true"/>
           <SubTree ID="Outer" name="outer" v="{y}"/>
         </Sequence>)",
      R"(<BehaviorTree ID="Step">
           <ScriptCondition code="v &gt; 0" _onSuccess="done := true"/>
         </BehaviorTree>
         <BehaviorTree ID="Outer">
           <SubTree ID="Step" name="inner" v="{v}"/>
         </BehaviorTree>)"));
  expectRoundTrip(tree);
  // and the copy behaves like the original
  auto copy = factory.createTreeFromText(BT::WriteTreeToXML(tree, false, false));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(copy.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(copy.rootBlackboard()->get<bool>("done"), true);  // through _autoremap
}

TEST(RoundTrip, SubtreeNamedLikeItsId_KeepsItsName) {
  // name="Step" gives the node the path an unnamed one has ("Step::<uid>"),
  // but the instance is "Step", not "Step::<uid>": the name was dropped.
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence>
           <SubTree ID="Step" name="Step"/>
           <SubTree ID="Step"/>
           <SubTree ID="Outer"/>
         </Sequence>)",
      R"(<BehaviorTree ID="Step"><AlwaysSuccess/></BehaviorTree>
         <BehaviorTree ID="Outer"><SubTree ID="Step" name="Step"/></BehaviorTree>)"));
  ASSERT_EQ(tree.subtrees[1]->instance_name, "Step");
  ASSERT_EQ(tree.subtrees[2]->instance_name, "Step::4");
  ASSERT_EQ(tree.subtrees[4]->instance_name, "Outer::6/Step");
  expectRoundTrip(tree);
}

TEST(RoundTrip, WrittenDocumentNamesItsMainTree) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4" main_tree_to_execute="B">
           <BehaviorTree ID="A"><AlwaysFailure/></BehaviorTree>
           <BehaviorTree ID="B"><SubTree ID="A"/></BehaviorTree>
         </root>)");
  const std::string xml = BT::WriteTreeToXML(tree, false, false);
  EXPECT_NE(xml.find("main_tree_to_execute=\"B\""), std::string::npos) << xml;
  BT::BehaviorTreeFactory other;
  auto copy = other.createTreeFromText(xml);
  EXPECT_EQ(copy.subtrees.front()->tree_ID, "B");
}

TEST(RoundTrip, DistinctDefinitionsWithOneIdAreStillAnError) {
  // Only the instance copies written by WriteTreeToXML (both with _fullpath)
  // may repeat an ID.
  BT::BehaviorTreeFactory factory;
  EXPECT_THROW(factory.registerBehaviorTreeFromText(
                   R"(<root BTCPP_format="4">
                        <BehaviorTree ID="A"><AlwaysFailure/></BehaviorTree>
                        <BehaviorTree ID="A" _fullpath="x"><AlwaysSuccess/></BehaviorTree>
                      </root>)"),
               BT::RuntimeError);
}

TEST(RoundTrip, SubtreeModelDefaultsAreWrittenOnTheSubTreeElement) {
  // Ports of a <SubTree> model that the element does not remap take the
  // model's default. Written back without them, the output loaded into a
  // factory that has not seen the model lost both.
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main"><SubTree ID="Sub" other="{o}"/></BehaviorTree>
      <BehaviorTree ID="Sub">
        <Sequence><ScriptCondition code="p == 7"/><Script code="r := 5; other := 1"/></Sequence>
      </BehaviorTree>
      <TreeNodesModel>
        <SubTree ID="Sub">
          <input_port name="p" default="7"/>
          <output_port name="r" default="{res}"/>
          <input_port name="other" default="{unused}"/>
        </SubTree>
      </TreeNodesModel>
    </root>)");
  const std::string xml = BT::WriteTreeToXML(tree, false, false);
  EXPECT_NE(xml.find(R"(<SubTree ID="Sub" other="{o}" p="7" r="{res}"/>)"), std::string::npos)
      << xml;
  BT::BehaviorTreeFactory fresh;
  auto copy = fresh.createTreeFromText(xml);
  // tick 1: Main -> SUCCESS; Sub: p == 7 is true, r (= res) := 5, other (= o) := 1
  EXPECT_EQ(copy.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(copy.rootBlackboard()->get<int64_t>("res"), 5);
  EXPECT_EQ(copy.rootBlackboard()->get<int64_t>("o"), 1);
  EXPECT_EQ(BT::WriteTreeToXML(copy, false, false), xml);
}
