// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// XML writers (spec 14 §1-§4, 05 §9): writeTreeNodesModelXML and
// WriteTreeToXML. Ports are emitted sorted by name. Canopy documents one
// difference: Tree::manifests holds only the manifests the tree uses, so the
// TreeNodesModel written by WriteTreeToXML lists only used node types.
// writeTreeXSD (§5) is tested in xsd_test.cpp.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "test_nodes.h"

namespace {

using canopy_test::mainTree;

struct Opaque {
  int v = 0;
};

class MyAction : public BT::SyncActionNode {
 public:
  MyAction(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("value", 42, "the value"),
            BT::OutputPort<std::string>("out"), BT::BidirectionalPort<double>("io"),
            BT::InputPort("any")};
  }
  static BT::KeyValueVector metadata() {
    return {{"description", "does <things> & \"stuff\""}};
  }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class ManyPorts : public BT::SyncActionNode {
 public:
  ManyPorts(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<unsigned int>("zeta"), BT::InputPort<std::vector<int>>("alpha"),
            BT::InputPort<BT::NodeStatus>("mid", BT::NodeStatus::FAILURE, ""),
            BT::InputPort<Opaque>("opaque", Opaque{}, "no text"),
            BT::OutputPort<int>("beta", "{=}", "a < b & 'c' \"d\"")};
  }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class CondNode : public BT::ConditionNode {
 public:
  CondNode(const std::string& name, const BT::NodeConfig& config)
      : BT::ConditionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) {
    out.push_back(line);
  }
  return out;
}

//---------------------------------------------------------------- writeTreeNodesModelXML

TEST(WriteTreeNodesModel, PrintsEmptyModel_WhenNoUserNodes) {
  BT::BehaviorTreeFactory factory;
  EXPECT_EQ(BT::writeTreeNodesModelXML(factory),
            "<root BTCPP_format=\"4\">\n    <TreeNodesModel/>\n</root>\n");
}

TEST(WriteTreeNodesModel, PrintsPortsSortedWithTypesDefaultsAndDescriptions) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<MyAction>("MyAction");
  const std::string expected =
      "<root BTCPP_format=\"4\">\n"
      "    <TreeNodesModel>\n"
      "        <Action ID=\"MyAction\">\n"
      "            <input_port name=\"any\" type=\"BT::AnyTypeAllowed\"/>\n"
      "            <inout_port name=\"io\" type=\"double\"/>\n"
      "            <output_port name=\"out\" type=\"std::string\"/>\n"
      "            <input_port name=\"value\" type=\"int\" default=\"42\">the "
      "value</input_port>\n"
      "            <MetadataFields>\n"
      "                <Metadata description=\"does &lt;things&gt; &amp; "
      "&quot;stuff&quot;\"/>\n"
      "            </MetadataFields>\n"
      "        </Action>\n"
      "    </TreeNodesModel>\n"
      "</root>\n";
  EXPECT_EQ(BT::writeTreeNodesModelXML(factory), expected);
}

TEST(WriteTreeNodesModel, PrintsTypeNamesDefaultsAndEscapedText) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ManyPorts>("ManyPorts");
  const std::string expected =
      "<root BTCPP_format=\"4\">\n"
      "    <TreeNodesModel>\n"
      "        <Action ID=\"ManyPorts\">\n"
      "            <input_port name=\"alpha\" type=\"std::vector&lt;int, "
      "std::allocator&lt;int&gt; &gt;\"/>\n"
      "            <output_port name=\"beta\" type=\"int\" default=\"{=}\">a &lt; b "
      "&amp; 'c' \"d\"</output_port>\n"
      "            <input_port name=\"mid\" type=\"BT::NodeStatus\" "
      "default=\"FAILURE\"/>\n"
      "            <input_port name=\"opaque\" type=\"(anonymous namespace)::Opaque\" "
      "default=\"\">no text</input_port>\n"
      "            <input_port name=\"zeta\" type=\"unsigned int\"/>\n"
      "        </Action>\n"
      "    </TreeNodesModel>\n"
      "</root>\n";
  EXPECT_EQ(BT::writeTreeNodesModelXML(factory), expected);
}

TEST(WriteTreeNodesModel, SortsByIdBytewiseAndNamesCategories) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<CondNode>("cond");
  factory.registerNodeType<canopy_test::SyncAction>("Act");
  factory.registerSimpleDecorator("Deco",
                                  [](BT::NodeStatus s, BT::TreeNode&) { return s; });
  factory.registerNodeType<BT::SequenceNode>("MySeq");
  factory.addMetadataToManifest("Act", {{"foo", "hello"}, {"bar", "42"}});
  const std::string expected =
      "<root BTCPP_format=\"4\">\n"
      "    <TreeNodesModel>\n"
      "        <Action ID=\"Act\">\n"
      "            <MetadataFields>\n"
      "                <Metadata foo=\"hello\"/>\n"
      "                <Metadata bar=\"42\"/>\n"
      "            </MetadataFields>\n"
      "        </Action>\n"
      "        <Decorator ID=\"Deco\"/>\n"
      "        <Control ID=\"MySeq\"/>\n"
      "        <Condition ID=\"cond\"/>\n"
      "    </TreeNodesModel>\n"
      "</root>\n";
  EXPECT_EQ(BT::writeTreeNodesModelXML(factory), expected);
}

TEST(WriteTreeNodesModel, IncludesBuiltins_WhenRequested) {
  BT::BehaviorTreeFactory factory;
  const std::string text = BT::writeTreeNodesModelXML(factory, true);
  EXPECT_NE(text.find("\n        <Action ID=\"Script\">\n"
                      "            <input_port name=\"code\" type=\"std::string\">"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n        <Control ID=\"Sequence\"/>\n"), std::string::npos);
  EXPECT_NE(
      text.find(
          "\n        <SubTree ID=\"SubTree\">\n"
          "            <input_port name=\"_autoremap\" type=\"bool\" default=\"false\">"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("<Condition ID=\"ScriptCondition\">"), std::string::npos);
  EXPECT_NE(text.find("<Decorator ID=\"Inverter\"/>"), std::string::npos);
  // Sorted: AlwaysFailure is the first built-in ID.
  EXPECT_EQ(lines(text)[2], "        <Action ID=\"AlwaysFailure\"/>");
  EXPECT_LT(text.find("ID=\"Sequence\""), text.find("ID=\"SequenceWithMemory\""));
  EXPECT_LT(text.find("ID=\"Switch2\""), text.find("ID=\"Timeout\""));
}

TEST(WriteTreeNodesModel, ExcludesBuiltins_ButKeepsUserNodes) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<canopy_test::SyncAction>("Zzz");
  const std::string text = BT::writeTreeNodesModelXML(factory);
  EXPECT_EQ(text.find("Sequence"), std::string::npos);
  EXPECT_EQ(text.find("AlwaysSuccess"), std::string::npos);
  EXPECT_NE(text.find("<Action ID=\"Zzz\"/>"), std::string::npos);
}

//---------------------------------------------------------------- WriteTreeToXML

const char* kExampleTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script code="a:=1; msg:='x &lt; y'" _onSuccess="b:=2"/>
      <MyAction value="{a}" io="{d}" out="{msg}" _skipIf="a==5"/>
      <SubTree ID="Sub" name="child" param="{a}" _autoremap="false"/>
      <SubTree ID="Sub" param="3" _description="dropped"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Inverter><AlwaysFailure/></Inverter>
  </BehaviorTree>
</root>)";

TEST(WriteTreeToXml, MatchesReferenceLayout_WithMetadata) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<MyAction>("MyAction");
  auto tree = factory.createTreeFromText(kExampleTree);
  const std::vector<std::string> expected = {
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">",
      "    <BehaviorTree ID=\"Main\" _fullpath=\"\">",
      "        <Sequence name=\"seq\" _uid=\"1\">",
      "            <Script name=\"Script\" _uid=\"2\" code=\"a:=1; msg:=&apos;x &lt; "
      "y&apos;\" _onSuccess=\"b:=2\"/>",
      "            <MyAction name=\"MyAction\" _uid=\"3\" io=\"{d}\" value=\"{a}\" "
      "out=\"{msg}\" _skipIf=\"a==5\"/>",
      "            <SubTree ID=\"Sub\" name=\"child\" _fullpath=\"child\" _uid=\"4\" "
      "param=\"{a}\" _autoremap=\"false\"/>",
      "            <SubTree ID=\"Sub\" _fullpath=\"Sub::7\" _uid=\"7\" param=\"3\"/>",
      "        </Sequence>",
      "    </BehaviorTree>",
      "    <BehaviorTree ID=\"Sub\" _fullpath=\"child\">",
      "        <Inverter name=\"Inverter\" _uid=\"5\">",
      "            <AlwaysFailure name=\"AlwaysFailure\" _uid=\"6\"/>",
      "        </Inverter>",
      "    </BehaviorTree>",
      "    <BehaviorTree ID=\"Sub\" _fullpath=\"Sub::7\">",
      "        <Inverter name=\"Inverter\" _uid=\"8\">",
      "            <AlwaysFailure name=\"AlwaysFailure\" _uid=\"9\"/>",
      "        </Inverter>",
      "    </BehaviorTree>",
      "    <TreeNodesModel>",
      "        <Action ID=\"MyAction\">",
      "            <input_port name=\"any\" type=\"BT::AnyTypeAllowed\"/>",
      "            <inout_port name=\"io\" type=\"double\"/>",
      "            <output_port name=\"out\" type=\"std::string\"/>",
      "            <input_port name=\"value\" type=\"int\" default=\"42\">the "
      "value</input_port>",
      "            <MetadataFields>",
      "                <Metadata description=\"does &lt;things&gt; &amp; "
      "&quot;stuff&quot;\"/>",
      "            </MetadataFields>",
      "        </Action>",
      "    </TreeNodesModel>",
      "</root>"};
  const std::string text = BT::WriteTreeToXML(tree, true, false);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\0'), std::string::npos);
  EXPECT_EQ(lines(text), expected) << text;
}

TEST(WriteTreeToXml, OmitsUidsAndSubtreeFullpath_WhenNoMetadata) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<MyAction>("MyAction");
  auto tree = factory.createTreeFromText(kExampleTree);
  const auto out = lines(BT::WriteTreeToXML(tree, false, false));
  ASSERT_GE(out.size(), 11u);
  EXPECT_EQ(out[1], "    <BehaviorTree ID=\"Main\" _fullpath=\"\">");
  EXPECT_EQ(out[2], "        <Sequence name=\"seq\">");
  EXPECT_EQ(out[5],
            "            <SubTree ID=\"Sub\" name=\"child\" param=\"{a}\" _autoremap=\"false\"/>");
  EXPECT_EQ(out[6], "            <SubTree ID=\"Sub\" param=\"3\"/>");
  EXPECT_EQ(out[9], "    <BehaviorTree ID=\"Sub\" _fullpath=\"child\">");
  EXPECT_EQ(out[10], "        <Inverter name=\"Inverter\">");
  const std::string text = BT::WriteTreeToXML(tree, false, false);
  EXPECT_EQ(text.find("_uid"), std::string::npos);
  EXPECT_EQ(text.find("_description"), std::string::npos);
}

TEST(WriteTreeToXml, ListsOnlyUsedNodeTypesInModel) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<MyAction>("MyAction");
  factory.registerNodeType<canopy_test::SyncAction>("UnusedAction");
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><MyAction/><AlwaysSuccess/></Sequence>"));
  const std::string without_builtins = BT::WriteTreeToXML(tree, false, false);
  EXPECT_NE(without_builtins.find("<Action ID=\"MyAction\">"), std::string::npos);
  EXPECT_EQ(without_builtins.find("UnusedAction"), std::string::npos);
  EXPECT_EQ(without_builtins.find("<Control ID=\"Sequence\"/>"), std::string::npos);

  const std::string with_builtins = BT::WriteTreeToXML(tree, false, true);
  EXPECT_NE(with_builtins.find("<Action ID=\"AlwaysSuccess\"/>"), std::string::npos);
  EXPECT_NE(with_builtins.find("<Control ID=\"Sequence\"/>"), std::string::npos);
  EXPECT_EQ(with_builtins.find("ID=\"AlwaysFailure\""), std::string::npos);
  EXPECT_EQ(with_builtins.find("UnusedAction"), std::string::npos);
  EXPECT_LT(with_builtins.find("ID=\"AlwaysSuccess\"/>"),
            with_builtins.find("ID=\"MyAction\""));
}

TEST(WriteTreeToXml, SelfClosesModel_WhenOnlyBuiltinsUsed) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree("<AlwaysSuccess name=\"ok\"/>"));
  EXPECT_EQ(BT::WriteTreeToXML(tree, false, false),
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
            "    <BehaviorTree ID=\"Main\" _fullpath=\"\">\n"
            "        <AlwaysSuccess name=\"ok\"/>\n"
            "    </BehaviorTree>\n"
            "    <TreeNodesModel/>\n"
            "</root>\n");
}

TEST(WriteTreeToXml, WritesInjectedDefaults_ForBuiltinPorts) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      mainTree("<Precondition if=\"true\"><AlwaysSuccess/></Precondition>"));
  const auto out = lines(BT::WriteTreeToXML(tree, false, false));
  ASSERT_GE(out.size(), 3u);
  EXPECT_EQ(out[2],
            "        <Precondition name=\"Precondition\" else=\"FAILURE\" if=\"true\">");
}

TEST(WriteTreeToXml, WritesConditionsInFixedOrder) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      mainTree("<AlwaysSuccess _post=\"p:=1\" _onHalted=\"h:=1\" _while=\"true\" "
               "_onSuccess=\"s:=1\" "
               "_failureIf=\"false\" _onFailure=\"f:=1\" _skipIf=\"false\" "
               "_successIf=\"false\"/>"));
  const auto out = lines(BT::WriteTreeToXML(tree, false, false));
  ASSERT_GE(out.size(), 3u);
  EXPECT_EQ(out[2],
            "        <AlwaysSuccess name=\"AlwaysSuccess\" _failureIf=\"false\" "
            "_successIf=\"false\" _skipIf=\"false\" _while=\"true\" _onHalted=\"h:=1\" "
            "_onFailure=\"f:=1\" _onSuccess=\"s:=1\" _post=\"p:=1\"/>");
}

TEST(WriteTreeToXml, WritesInOutPortOnce_AndSortsPortAttributes) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<MyAction>("MyAction");
  auto tree = factory.createTreeFromText(mainTree("<MyAction name=\"m\" io=\"{x}\"/>"));
  const auto out = lines(BT::WriteTreeToXML(tree, false, false));
  ASSERT_GE(out.size(), 3u);
  // io (INOUT) appears once; value gets its injected default.
  EXPECT_EQ(out[2], "        <MyAction name=\"m\" io=\"{x}\" value=\"42\"/>");
}

TEST(WriteTreeToXml, EscapesAttributeValues) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      mainTree("<Script name=\"a&amp;b &lt;c&gt;\" code=\"x:='&quot;q&quot;'\"/>"));
  const auto out = lines(BT::WriteTreeToXML(tree, false, false));
  ASSERT_GE(out.size(), 3u);
  EXPECT_EQ(out[2],
            "        <Script name=\"a&amp;b &lt;c&gt;\" "
            "code=\"x:=&apos;&quot;q&quot;&apos;\"/>");
}

TEST(WriteTreeToXml, KeepsSubtreeRegistrationName_AndOmitsChildrenOfSubTree) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      mainTree("<SubTree ID=\"S\" name=\"s\"/>",
               "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>"));
  EXPECT_EQ(BT::WriteTreeToXML(tree, true, false),
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
            "    <BehaviorTree ID=\"Main\" _fullpath=\"\">\n"
            "        <SubTree ID=\"S\" name=\"s\" _fullpath=\"s\" _uid=\"1\"/>\n"
            "    </BehaviorTree>\n"
            "    <BehaviorTree ID=\"S\" _fullpath=\"s\">\n"
            "        <AlwaysSuccess name=\"AlwaysSuccess\" _uid=\"2\"/>\n"
            "    </BehaviorTree>\n"
            "    <TreeNodesModel/>\n"
            "</root>\n");
}

TEST(WriteTreeToXml, WritesOriginalId_WhenNodeSubstituted) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.addSubstitutionRule("act", "AlwaysFailure");
  auto tree = factory.createTreeFromText(mainTree("<SyncAction name=\"act\"/>"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::FAILURE);
  const auto out = lines(BT::WriteTreeToXML(tree, false, false));
  ASSERT_GE(out.size(), 3u);
  EXPECT_EQ(out[2], "        <SyncAction name=\"act\"/>");
}

// An ID that needs the explicit form is written under its own category, the
// one its TreeNodesModel entry has, not the substitute's (TestNode: Action).
TEST(WriteTreeToXml, WritesOriginalCategory_WhenExplicitFormNodeSubstituted) {
  BT::BehaviorTreeFactory factory;
  factory.registerSimpleCondition("Is Ready",
                                  [](BT::TreeNode&) { return BT::NodeStatus::SUCCESS; });
  factory.addSubstitutionRule("ready", BT::TestNodeConfig{});
  auto tree =
      factory.createTreeFromText(mainTree("<Condition ID=\"Is Ready\" name=\"ready\"/>"));
  const auto out = lines(BT::WriteTreeToXML(tree, false, false));
  ASSERT_GE(out.size(), 3u);
  EXPECT_EQ(out[2], "        <Condition ID=\"Is Ready\" name=\"ready\"/>");
}

}  // namespace
