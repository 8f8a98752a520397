// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// XML -> tree -> XML -> tree: WriteTreeToXML keeps what defines the tree
// (names, remapping, _autoremap, conditions, the main tree), so its output
// loads back as the same tree, and writing that tree again gives the same text.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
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

// ------------------------------------------------- values and names XML limits

namespace {
class TextPorts : public BT::SyncActionNode {
 public:
  TextPorts(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<std::string>("tabbed", "col1\tcol2", "two columns")};
  }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

class Control01Default : public TextPorts {
 public:
  using TextPorts::TextPorts;
  static BT::PortsList providedPorts() {
    return {BT::InputPort<std::string>("odd", "a\x01" "b", "")};
  }
};

std::string errorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const BT::RuntimeError& error) {
    return error.what();
  }
  return "no error";
}
}  // namespace

TEST(RoundTrip, NewlinesTabsAndReturnsInValuesSurvive) {
  // The reader normalises a raw newline, tab or return in an attribute to a
  // space (XML 1.0 §3.3.3), so the writer gives them as character
  // references; written raw, the reloaded tree read "line1 line2".
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<TextPorts>("TextPorts");
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence name="two&#10;lines">
           <Script code="x := 1;&#10;y := 'a&#9;b'"/>
           <SetBlackboard value="carriage&#13;return" output_key="r"/>
           <TextPorts/>
         </Sequence>)"));
  const std::string xml = BT::WriteTreeToXML(tree, false, false);
  EXPECT_NE(xml.find(R"(name="two&#10;lines")"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(tabbed="col1&#9;col2")"), std::string::npos) << xml;
  auto copy = factory.createTreeFromText(xml);
  EXPECT_EQ(structureOf(copy), structureOf(tree)) << xml;
  EXPECT_EQ(BT::WriteTreeToXML(copy, false, false), xml);
  ASSERT_EQ(copy.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(copy.rootBlackboard()->get<std::string>("y"), "a\tb");
  EXPECT_EQ(copy.rootBlackboard()->get<std::string>("r"), "carriage\rreturn");
}

TEST(RoundTrip, AValueXmlCannotHoldIsAnErrorNamingIt_NotABrokenDocument) {
  // XML 1.0 has no form for most control characters (not even &#1;): the
  // output did not load ("not well-formed").
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Control01Default>("Control01Default");
  auto tree = factory.createTreeFromText(canopy_test::mainTree("<Control01Default/>"));
  const std::string error = errorOf([&] { (void)BT::WriteTreeToXML(tree, false, false); });
  EXPECT_NE(error.find("attribute [odd] of <Control01Default>"), std::string::npos) << error;
  EXPECT_NE(error.find("0x01"), std::string::npos) << error;
  // In a model too: a description is element text.
  BT::BehaviorTreeFactory described;
  BT::PortsList ports = {BT::InputPort<int>("p", "bad \x02 text")};
  described.registerSimpleAction(
      "Described", [](BT::TreeNode&) { return NodeStatus::SUCCESS; }, ports);
  const std::string model_error = errorOf([&] { (void)BT::writeTreeNodesModelXML(described); });
  EXPECT_NE(model_error.find("0x02"), std::string::npos) << model_error;
}

// A byte that is not part of a UTF-8 character has no form in the UTF-8
// document either: written raw, a reader refused it or read it as Latin-1
// ("K\xfcche" came back as "Küche", another text).
TEST(RoundTrip, AByteThatIsNotUtf8IsAnErrorNamingIt_NotAnotherText) {
  BT::BehaviorTreeFactory factory;
  BT::PortsList latin1 = {BT::InputPort<std::string>("room", "K\xfc" "che", "")};
  factory.registerSimpleAction(
      "Latin1Default", [](BT::TreeNode&) { return NodeStatus::SUCCESS; }, latin1);
  auto tree = factory.createTreeFromText(canopy_test::mainTree("<Latin1Default/>"));
  const std::string error = errorOf([&] { (void)BT::WriteTreeToXML(tree, false, false); });
  EXPECT_NE(error.find(
                "attribute [room] of <Latin1Default> in <BehaviorTree ID=\"Main\"> holds "
                "the byte 0xFC, not part of a UTF-8 character"),
            std::string::npos)
      << error;
  // A description (element text), a stray continuation byte, an overlong
  // form, a surrogate and U+FFFF: each refused; valid UTF-8 is written as it is.
  for (const char* bad : {"f\xfcr", "a\x80", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80"}) {
    BT::BehaviorTreeFactory described;
    BT::PortsList ports = {BT::InputPort<int>("p", bad)};
    described.registerSimpleAction(
        "Described", [](BT::TreeNode&) { return NodeStatus::SUCCESS; }, ports);
    const std::string model_error = errorOf([&] { (void)BT::writeTreeNodesModelXML(described); });
    EXPECT_NE(model_error.find("not part of a UTF-8 character"), std::string::npos)
        << model_error;
  }
  // U+FFFF is UTF-8, but no XML character: named as a character.
  BT::BehaviorTreeFactory non_character;
  BT::PortsList ffff = {BT::InputPort<int>("p", "x\xEF\xBF\xBFy")};
  non_character.registerSimpleAction(
      "Described", [](BT::TreeNode&) { return NodeStatus::SUCCESS; }, ffff);
  const std::string ffff_error =
      errorOf([&] { (void)BT::writeTreeNodesModelXML(non_character); });
  EXPECT_NE(ffff_error.find("holds the character U+FFFF"), std::string::npos) << ffff_error;
  // A default the schema cannot hold is left out (it is optional there).
  BT::BehaviorTreeFactory coloured;
  coloured.registerSimpleAction("Coloured", [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
                                {BT::InputPort<std::string>("prefix", "\x1b[31m", "")});
  const std::string xsd = BT::writeTreeXSD(coloured);
  EXPECT_NE(xsd.find("<xs:attribute name=\"prefix\" type=\"stringOrBlackboardType\"/>"),
            std::string::npos)
      << xsd;
  BT::BehaviorTreeFactory fine;
  BT::PortsList ports = {BT::InputPort<int>("p", "K\xC3\xBC" "che \xE2\x82\xAC \xF0\x9F\x8C\xB2 \xEF\xBF\xBD")};
  fine.registerSimpleAction("Described", [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
                            ports);
  EXPECT_NE(BT::writeTreeNodesModelXML(fine).find("K\xC3\xBC" "che \xE2\x82\xAC \xF0\x9F\x8C\xB2 \xEF\xBF\xBD"),
            std::string::npos);
}

// An error of the writers names the element by what tells it apart, and
// the nearest enclosing element that has such a thing: in a tree or a model
// of hundreds of nodes the tag alone said nothing. Not a name that repeats
// the tag (every unnamed node has one), nor a value that cannot be written
// (copied raw, it broke the message too).
TEST(RoundTrip, WriterErrorsNameTheElementAndTheNearestEnclosingNamedOne) {
  BT::BehaviorTreeFactory factory;
  factory.registerSimpleAction("Latin1Default",
                               [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
                               {BT::InputPort<std::string>("room",
                                                           "K\xfc"
                                                           "che",
                                                           "")});
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence><Fallback name=\"fb\"><Sequence><Latin1Default/></Sequence></Fallback>"
      "</Sequence>"));
  std::string error = errorOf([&] { (void)BT::WriteTreeToXML(tree, false, false); });
  EXPECT_NE(
      error.find("the attribute [room] of <Latin1Default> in <Fallback name=\"fb\"> "
                 "holds the byte 0xFC"),
      std::string::npos)
      << error;

  BT::BehaviorTreeFactory odd_id;
  odd_id.registerSimpleAction("Red\x1b[31m",
                              [](BT::TreeNode&) { return NodeStatus::SUCCESS; });
  error = errorOf([&] { (void)BT::writeTreeNodesModelXML(odd_id); });
  EXPECT_NE(error.find("the attribute [ID] of <Action> holds the control character 0x1B"),
            std::string::npos)
      << error;
  EXPECT_EQ(error.find('\x1b'), std::string::npos) << "the raw value is in the message";

  BT::BehaviorTreeFactory tagged;
  tagged.registerNodeType<TextPorts>("TextPorts");
  tagged.addMetadataToManifest("TextPorts", {{"my key", "v"}});
  error = errorOf([&] { (void)BT::writeTreeNodesModelXML(tagged); });
  EXPECT_NE(error.find("the attribute name [my key] of <Metadata> in <Action "
                       "ID=\"TextPorts\"> is not an XML name"),
            std::string::npos)
      << error;
}

TEST(RoundTrip, AMetadataKeyThatIsNotAnXmlNameIsAnErrorNamingIt) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<TextPorts>("TextPorts");
  factory.addMetadataToManifest("TextPorts", {{"my key", "v"}});
  const std::string error = errorOf([&] { (void)BT::writeTreeNodesModelXML(factory); });
  EXPECT_NE(error.find("[my key]"), std::string::npos) << error;
  EXPECT_NE(error.find("not an XML name"), std::string::npos) << error;
}

TEST(RoundTrip, ANulInAValueIsAnErrorNotACutValue) {
  // tinyxml2 takes C strings: the value ended at the NUL, and "a" was
  // written for "a\0b" without a word (the tree loaded back read "a").
  const std::string with_nul("a\0b", 3);
  BT::BehaviorTreeFactory factory;
  factory.registerSimpleAction("Nul", [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
                               {BT::InputPort<std::string>("s", with_nul, "text")});
  auto tree = factory.createTreeFromText(canopy_test::mainTree("<Nul/>"));
  std::string error = errorOf([&] { (void)BT::WriteTreeToXML(tree, false, false); });
  EXPECT_NE(error.find("attribute [s] of <Nul> in <BehaviorTree ID=\"Main\"> holds the "
                       "control character 0x00"),
            std::string::npos)
      << error;
  error = errorOf([&] { (void)BT::writeTreeNodesModelXML(factory); });
  EXPECT_NE(
      error.find("attribute [default] of <input_port name=\"s\"> in <Action ID=\"Nul\"> "
                 "holds the control character 0x00"),
      std::string::npos)
      << error;
  // In a description (element text) and in a metadata value.
  BT::BehaviorTreeFactory described;
  described.registerSimpleAction(
      "Described", [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
      {BT::InputPort<int>("p", 1, std::string("desc\0hidden", 11))});
  error = errorOf([&] { (void)BT::writeTreeNodesModelXML(described); });
  // Named by its port and node: in a model of hundreds of nodes, the tag
  // alone did not say where.
  EXPECT_NE(error.find("the text of <input_port name=\"p\"> in <Action ID=\"Described\"> "
                       "holds the control character 0x00"),
            std::string::npos)
      << error;
  BT::BehaviorTreeFactory tagged;
  tagged.registerNodeType<TextPorts>("TextPorts");
  tagged.addMetadataToManifest("TextPorts", {{"k", with_nul}});
  error = errorOf([&] { (void)BT::writeTreeNodesModelXML(tagged); });
  EXPECT_NE(
      error.find("attribute [k] of <Metadata> in <Action ID=\"TextPorts\"> holds the "
                 "control character 0x00"),
      std::string::npos)
      << error;
}

TEST(RoundTrip, IdsThatAreNotElementNamesAreWrittenInTheExplicitForm) {
  // The loader accepts <Action ID="My Action"/>; the writer wrote
  // <My Action .../>, and <Action name=.../> for a node registered as
  // "Action": neither loaded back.
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<TextPorts>("My Action");
  factory.registerNodeType<TextPorts>("3D");
  factory.registerNodeType<TextPorts>("Action");
  factory.registerNodeType<BT::SequenceNode>("Control");
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Control ID="Control" name="all">
           <Action ID="My Action"/><Action ID="3D" name="three"/><Action ID="Action"/>
         </Control>)"));
  const std::string xml = BT::WriteTreeToXML(tree, false, false);
  EXPECT_NE(xml.find(R"(<Action ID="My Action" name="My Action")"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<Action ID="3D" name="three")"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<Control ID="Control" name="all">)"), std::string::npos) << xml;
  auto copy = factory.createTreeFromText(xml);
  EXPECT_EQ(structureOf(copy), structureOf(tree)) << xml;
  EXPECT_EQ(BT::WriteTreeToXML(copy, false, false), xml);
}

// An ID with a character that is not a name character for the reader
// (U+00D7, U+00B7 first, U+3000) is written in the explicit form: written as
// an element name, the output did not load back. A non-ASCII ID the reader
// takes stays an element name.
TEST(RoundTrip, NonAsciiIdsTheReaderRefusesAsNamesAreWrittenInTheExplicitForm) {
  BT::BehaviorTreeFactory factory;
  for (const char* id : {"Move\xC3\x97To", "\xC2\xB7Move", "Move\xE3\x80\x80To",
                         "Gr\xC3\xBC\xC3\x9F"}) {
    factory.registerNodeType<TextPorts>(id);
  }
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      "<Sequence><Action ID=\"Move\xC3\x97To\"/><Action ID=\"\xC2\xB7Move\"/>"
      "<Action ID=\"Move\xE3\x80\x80To\"/><Action ID=\"Gr\xC3\xBC\xC3\x9F\"/></Sequence>"));
  const std::string xml = BT::WriteTreeToXML(tree, false, false);
  EXPECT_NE(xml.find("<Action ID=\"Move\xC3\x97To\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Action ID=\"\xC2\xB7Move\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Gr\xC3\xBC\xC3\x9F "), std::string::npos) << xml;
  auto copy = factory.createTreeFromText(xml);
  EXPECT_EQ(structureOf(copy), structureOf(tree)) << xml;
}

TEST(RoundTrip, ASubTreeReplacedByASubstitutionKeepsItsId) {
  // The substitute was written <SubTree name="mocked" p="1"/>, which no
  // loader accepts (a SubTree needs its ID).
  BT::BehaviorTreeFactory factory;
  factory.addSubstitutionRule("mocked", "AlwaysSuccess");
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence><SubTree ID="Sub" name="mocked" p="1"/></Sequence>)",
      R"(<BehaviorTree ID="Sub"><AlwaysFailure/></BehaviorTree>)"));
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  const std::string xml = BT::WriteTreeToXML(tree, true, false);
  EXPECT_NE(xml.find(R"(<SubTree ID="Sub" name="mocked" _uid="2" p="1"/>)"), std::string::npos)
      << xml;
  auto copy = factory.createTreeFromText(xml);
  EXPECT_EQ(copy.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(BT::WriteTreeToXML(copy, true, false), xml);
}

// A SubTree replaced in one instance only of its enclosing tree: its copy
// for that instance said name="Leaf" where the other instance's said none,
// and the loader refuses copies of one tree that differ.
TEST(RoundTrip, ASubTreeReplacedInOneInstanceOnlyKeepsTheCopiesAlike) {
  const auto make = [](BT::BehaviorTreeFactory& factory) {
    factory.addSubstitutionRule("A/Leaf::*", "AlwaysSuccess");
  };
  // Unnamed, and named like its ID (which gives the node the name and path
  // no name gives, but the instance "A/Leaf", not "A/Leaf::<uid>").
  for (const char* leaf :
       {R"(<SubTree ID="Leaf"/>)", R"(<SubTree ID="Leaf" name="Leaf"/>)"}) {
    SCOPED_TRACE(leaf);
    BT::BehaviorTreeFactory factory;
    make(factory);
    auto tree = factory.createTreeFromText(canopy_test::mainTree(
        R"(<Sequence><SubTree ID="Mid" name="A"/><SubTree ID="Mid" name="B"/></Sequence>)",
        std::string(R"(<BehaviorTree ID="Mid">)") + leaf +
            R"(</BehaviorTree><BehaviorTree ID="Leaf"><AlwaysFailure/></BehaviorTree>)"));
    ASSERT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // B's Leaf is the real one
    for (const bool metadata : {false, true}) {
      const std::string xml = BT::WriteTreeToXML(tree, metadata, false);
      BT::BehaviorTreeFactory reader;
      make(reader);
      auto copy = reader.createTreeFromText(xml);
      EXPECT_EQ(structureOf(copy), structureOf(tree)) << xml;
      EXPECT_EQ(copy.tickOnce(), NodeStatus::FAILURE);
      EXPECT_EQ(BT::WriteTreeToXML(copy, metadata, false), xml);
    }
  }
}

// The name of a SubTree was taken for a generated one when a parent
// instance's name looked like it ("S::5" holding the SubTree S of UID 5):
// written without it, the copy's instance was "S::5/S::5".
TEST(RoundTrip, ASubTreeNameIsKeptWhenAParentInstanceLooksGenerated) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence><AlwaysSuccess/><AlwaysSuccess/><SubTree ID="X" name="S::5"/></Sequence>)",
      R"(<BehaviorTree ID="X"><SubTree ID="S" name="S"/></BehaviorTree>
         <BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree>)"));
  ASSERT_EQ(tree.subtrees.size(), 3u);
  ASSERT_EQ(tree.subtrees[2]->instance_name, "S::5/S");
  expectRoundTrip(tree);
}

TEST(RoundTrip, InstanceCopiesThatDifferAreAnError_NotSilentlyReplaced) {
  // The second copy of "A" was skipped unread: instance "two" ran the first
  // copy's AlwaysSuccess. Copies may differ only in _uid and _fullpath.
  BT::BehaviorTreeFactory factory;
  const std::string edited = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main" _fullpath=""><Sequence>
        <SubTree ID="A" name="one"/><SubTree ID="A" name="two"/></Sequence></BehaviorTree>
      <BehaviorTree ID="A" _fullpath="one"><AlwaysSuccess _uid="3"/></BehaviorTree>
      <BehaviorTree ID="A" _fullpath="two"><AlwaysFailure _uid="5"/></BehaviorTree>
    </root>)";
  const std::string error = errorOf([&] { (void)factory.createTreeFromText(edited); });
  EXPECT_NE(error.find("(xml text):5:"), std::string::npos) << error;
  EXPECT_NE(error.find("<BehaviorTree ID=\"A\" _fullpath=\"two\"> differs from the copy at line 4"),
            std::string::npos)
      << error;
  // Copies that differ only in _uid and _fullpath still load, as one tree.
  std::string copies = edited;
  copies.replace(copies.find("AlwaysFailure _uid=\"5\""), 22, "AlwaysSuccess _uid=\"5\"");
  auto tree = factory.createTreeFromText(copies);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}
