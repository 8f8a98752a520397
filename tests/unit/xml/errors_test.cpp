// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Creation-time errors of XML documents (spec 05 §1, §4, §5, §6, §7, §8): the
// exception class, the 4.x message and Canopy's location
// "<file>:<line>: <message> (in tree 'T', node 'N')[; did you mean 'X'?]".
// This file: document level, tree structure, ports, instance names and
// VerifyXML. Subtrees and includes: subtree_errors_test.cpp; creation warnings
// and strict validation: creation_warnings_test.cpp.
#include <gtest/gtest.h>

#include <string>
#include <unordered_map>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "test_nodes.h"
#include "xml_errors_fixture.h"

namespace {

using canopy_test::has;
using canopy_test::mainTree;
using canopy_test::messageOf;
using canopy_test::startsWith;
using canopy_test::XmlErrors;

// In mainTree(body) the body starts on line 3.

//---------------------------------------------------------------- document level

TEST_F(XmlErrors, ThrowsRuntimeError_WhenXmlMalformed) {
  const std::string msg = messageOf<BT::RuntimeError>(create(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n</root>\n"));
  EXPECT_TRUE(has(msg, "Error parsing the XML"));
  EXPECT_TRUE(startsWith(msg, "(xml text):"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTextEmpty) {
  const std::string msg = messageOf<BT::RuntimeError>(create(""));
  EXPECT_TRUE(has(msg, "(xml text)"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenRootElementNotRoot) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create("<BehaviorTree ID=\"Main\">\n<AlwaysSuccess/>\n</BehaviorTree>\n"));
  EXPECT_TRUE(has(msg, "The XML must have a root node called <root>"));
  EXPECT_TRUE(startsWith(msg, "(xml text):1:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTwoTreeNodesModels) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<AlwaysSuccess/>", "<TreeNodesModel/>\n<TreeNodesModel/>\n")));
  EXPECT_TRUE(has(msg, "Only a single node <TreeNodesModel> is supported"));
  EXPECT_TRUE(startsWith(msg, "(xml text):6:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenIncludeWithoutPath) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create("<root BTCPP_format=\"4\">\n<include/>\n"
             "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>\n"));
  EXPECT_TRUE(has(msg, "Invalid <include> tag: missing 'path' attribute"));
  EXPECT_TRUE(startsWith(msg, "(xml text):2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenIncludeUsesRosPkg) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create("<root BTCPP_format=\"4\">\n<include ros_pkg=\"pkg\" path=\"a.xml\"/>\n"
             "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>\n"));
  EXPECT_TRUE(has(msg, "Using attribute [ros_pkg] in <include>"));
}

TEST_F(XmlErrors, LineNumbersAreTheSameForLfCrLfAndCrLineEnds) {
  // Newlines in a comment, inside a start tag and in an attribute value all
  // count; the unknown node sits on line 9 whatever the line ends are.
  const std::string lf =
      "<root BTCPP_format=\"4\">\n"
      "<!-- a comment\nover two lines -->\n"
      "<BehaviorTree ID=\"Main\">\n"
      "<Sequence\n name=\"seq\">\n"
      "<AlwaysSuccess name=\"two\nlines\"/>\n"
      "<SyncActon/>\n"
      "</Sequence>\n</BehaviorTree>\n</root>\n";
  std::string crlf;
  std::string cr;
  for (const char c : lf) {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    cr += c == '\n' ? '\r' : c;
  }
  for (const std::string* text : {&lf, static_cast<const std::string*>(&crlf),
                                  static_cast<const std::string*>(&cr)}) {
    const std::string msg = messageOf<BT::RuntimeError>(create(*text));
    EXPECT_TRUE(has(msg, "Node not recognized: SyncActon")) << msg;
    EXPECT_TRUE(startsWith(msg, "(xml text):9:")) << msg;
  }
}

//---------------------------------------------------------------- tree structure

TEST_F(XmlErrors, ThrowsRuntimeError_WhenNodeIdUnknown) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<SyncActon/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "Node not recognized: SyncActon"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
  EXPECT_TRUE(has(msg, "; did you mean 'SyncAction'?"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenExplicitNodeIdUnknown) {
  const std::string msg =
      messageOf<BT::RuntimeError>(create(mainTree("<Action ID=\"TestConditon\"/>")));
  EXPECT_TRUE(has(msg, "Node not recognized: TestConditon"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
  EXPECT_TRUE(has(msg, "did you mean 'TestCondition'?"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenExplicitTagHasNoId) {
  const std::string msg =
      messageOf<BT::RuntimeError>(create(mainTree("<Sequence>\n<Action/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "The tag <Action> must have the attribute [ID]"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenCompactNodeHasIdAttribute) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<SyncAction ID=\"x\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "Attribute [ID] is not allowed in <SyncAction>"));
  EXPECT_TRUE(has(msg, "node 'SyncAction'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenDecoratorHasTwoChildren) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Inverter>\n<AlwaysSuccess/>\n<AlwaysFailure/>\n</Inverter>")));
  EXPECT_TRUE(has(msg, "The node 'Inverter' must have exactly 1 child"));
  EXPECT_TRUE(has(msg, "node 'Inverter'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenDecoratorHasNoChild) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<Inverter/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "The node 'Inverter' must have exactly 1 child"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenControlHasNoChildren) {
  const std::string msg = messageOf<BT::RuntimeError>(create(mainTree("<Sequence/>")));
  EXPECT_TRUE(has(msg, "The node 'Sequence' must have 1 or more children"));
  EXPECT_TRUE(has(msg, "node 'Sequence'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, NamesTheNodeByItsInstanceName_WhenItHasOne) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence name=\"patrol\">\n<Inverter name=\"not_docked\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "The node 'Inverter' must have exactly 1 child (in tree 'Main', node "
                       "'not_docked')"))
      << msg;
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTryCatchHasOneChild) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<TryCatch>\n<AlwaysSuccess/>\n</TryCatch>")));
  EXPECT_TRUE(has(msg, "The node 'TryCatch' must have at least 2 children"));
  EXPECT_TRUE(has(msg, "in tree 'Main', node 'TryCatch'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenLeafHasChildren) {
  const std::string msg = messageOf<BT::RuntimeError>(create(mainTree(
      "<Sequence>\n<SyncAction>\n<AlwaysSuccess/>\n</SyncAction>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "The node 'SyncAction' must not have any child"));
  EXPECT_TRUE(has(msg, "node 'SyncAction'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenBehaviorTreeHasTwoChildren) {
  const std::string msg =
      messageOf<BT::RuntimeError>(create(mainTree("<AlwaysSuccess/>\n<AlwaysFailure/>")));
  EXPECT_TRUE(
      has(msg, "The tag <BehaviorTree> with ID 'Main' must have exactly 1 child"));
  EXPECT_TRUE(startsWith(msg, "(xml text):2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenBehaviorTreeIsEmpty) {
  const std::string msg =
      messageOf<BT::RuntimeError>(create("<root BTCPP_format=\"4\">\n<BehaviorTree "
                                         "ID=\"Main\">\n</BehaviorTree>\n</root>\n"));
  EXPECT_TRUE(
      has(msg, "The tag <BehaviorTree> with ID 'Main' must have exactly 1 child"));
  EXPECT_TRUE(startsWith(msg, "(xml text):2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTreeIdMissingAmongSeveral) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create("<root BTCPP_format=\"4\">\n<BehaviorTree "
             "ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
             "<BehaviorTree><AlwaysSuccess/></BehaviorTree>\n</root>\n"));
  EXPECT_TRUE(has(msg, "The tag <BehaviorTree> must have the attribute [ID]"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTreeIdIsRegisteredNode) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create("<root BTCPP_format=\"4\">\n<BehaviorTree "
             "ID=\"Sequence\"><AlwaysSuccess/></BehaviorTree>\n"
             "</root>\n"));
  EXPECT_TRUE(has(msg,
                  "The attribute [ID] of tag <BehaviorTree> must not use the name of a "
                  "registered Node"));
  EXPECT_TRUE(startsWith(msg, "(xml text):2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreeIdIsRegisteredNode) {
  const std::string msg =
      messageOf<BT::RuntimeError>(create(mainTree("<SubTree ID=\"AlwaysSuccess\"/>")));
  EXPECT_TRUE(has(
      msg,
      "The attribute [ID] of tag <SubTree> must not use the name of a registered Node"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreeHasChild) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<SubTree ID=\"S\">\n<AlwaysSuccess/>\n</SubTree>",
                      "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>\n")));
  EXPECT_TRUE(has(msg, "<SubTree> with ID 'S' should not have any child"));
  EXPECT_TRUE(has(msg, "in tree 'Main', node '"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTreeIdIsReservedOrHasForbiddenChar) {
  const std::string reserved = messageOf<BT::RuntimeError>(
      create("<root BTCPP_format=\"4\">\n<BehaviorTree "
             "ID=\"Root\"><AlwaysSuccess/></BehaviorTree>\n</root>"));
  EXPECT_TRUE(
      has(reserved, "'Root' is a reserved name and cannot be used as a node type"));
  const std::string forbidden = messageOf<BT::RuntimeError>(
      create("<root BTCPP_format=\"4\">\n<BehaviorTree "
             "ID=\"a.b\"><AlwaysSuccess/></BehaviorTree>\n</root>"));
  EXPECT_TRUE(has(forbidden, "Model name 'a.b' contains forbidden character '.'"));
  EXPECT_TRUE(startsWith(forbidden, "(xml text):2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenNestingDeeperThan256) {
  std::string body;
  for (int i = 0; i < 300; ++i) {
    body += "<Inverter>";
  }
  body += "<AlwaysSuccess/>";
  for (int i = 0; i < 300; ++i) {
    body += "</Inverter>";
  }
  const std::string msg = messageOf<BT::RuntimeError>(create(mainTree(body)));
  EXPECT_TRUE(has(msg, "Maximum XML nesting depth exceeded"));
  EXPECT_TRUE(has(msg, "(limit: 256)"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
}

// The limit is a guard of the builder's stack, so the depth goes on through
// SubTrees: 300 trees, each only a SubTree of the next, are refused though
// no element of the file is nested more than two levels. The message says
// how it is counted, and names the SubTree element where the limit was met.
TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreesNestDeeperThan256) {
  std::string trees;
  for (int i = 0; i < 300; ++i) {
    trees += "<BehaviorTree ID=\"S" + std::to_string(i) + "\"><SubTree ID=\"S" +
             std::to_string(i + 1) + "\"/></BehaviorTree>\n";
  }
  trees += "<BehaviorTree ID=\"S300\"><AlwaysSuccess/></BehaviorTree>\n";
  const std::string msg =
      messageOf<BT::RuntimeError>(create(mainTree("<SubTree ID=\"S0\"/>", trees)));
  EXPECT_TRUE(
      has(msg,
          "Maximum XML nesting depth exceeded during tree instantiation (limit: "
          "256). The XML is too deeply nested. The depth counts through SubTrees: a "
          "SubTree's nodes are as deep as the SubTree element plus their depth in "
          "its tree."))
      << msg;
  // S0's tree is on line 5; S255's SubTree element is the 257th level.
  EXPECT_TRUE(startsWith(msg, "(xml text):" + std::to_string(5 + 255) + ":")) << msg;
  EXPECT_TRUE(has(msg, "(in tree 'S255'")) << msg;
}

TEST_F(XmlErrors, AcceptsNesting_WhenWellBelowLimit) {
  std::string body;
  for (int i = 0; i < 200; ++i) {
    body += "<Inverter>";
  }
  body += "<AlwaysSuccess/>";
  for (int i = 0; i < 200; ++i) {
    body += "</Inverter>";
  }
  auto tree = factory.createTreeFromText(mainTree(body));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

//---------------------------------------------------------------- ports

TEST_F(XmlErrors, ThrowsRuntimeError_WhenPortNotDeclared) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<TypedPorts name=\"tp\" targt=\"1\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "a port with name [targt] is found in the XML"));
  EXPECT_TRUE(has(msg, "but not in the providedPorts() of its registered node type."));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main', node 'tp'"));
  EXPECT_TRUE(has(msg, "; did you mean 'target'?"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenConnectedPortsHaveDifferentTypes) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<IntOut out=\"{k}\"/>\n<DoubleIn name=\"reader\" "
                      "in=\"{k}\"/>\n</Sequence>")));
  EXPECT_TRUE(
      has(msg,
          "The creation of the tree failed because the port [k] was initially created "
          "with type"));
  EXPECT_TRUE(has(msg, "int"));
  EXPECT_TRUE(has(msg, "double"));
  EXPECT_TRUE(startsWith(msg, "(xml text):5:"));
  EXPECT_TRUE(has(msg, "in tree 'Main', node 'reader'"));
}

TEST_F(XmlErrors, AcceptsIntInputAfterStringOutput_ButNotTheReverse) {
  EXPECT_NO_THROW((void)factory.createTreeFromText(mainTree(
      "<Sequence>\n<StringOut out=\"{k}\"/>\n<IntIn in=\"{k}\"/>\n</Sequence>")));
  const std::string msg = messageOf<BT::RuntimeError>(create(mainTree(
      "<Sequence>\n<IntIn in=\"{k}\"/>\n<StringOut out=\"{k}\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "The creation of the tree failed because the port [k]"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenPortTypeConflictsWithExistingEntry) {
  auto bb = BT::Blackboard::create();
  bb->set("k", std::vector<int>{1});
  EXPECT_THROW((void)factory.createTreeFromText(mainTree("<IntIn in=\"{k}\"/>"), bb),
               BT::RuntimeError);
}

TEST_F(XmlErrors, ThrowsLogicError_WhenLiteralNotConvertibleToPortType) {
  const std::string msg = messageOf<BT::LogicError>(create(
      mainTree("<Sequence>\n<TypedPorts name=\"tp\" target=\"abc\"/>\n</Sequence>")));
  EXPECT_TRUE(
      has(msg,
          "The port with name \"target\" and value \"abc\" can not be converted to int"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main', node 'tp'"));
}

TEST_F(XmlErrors, ThrowsLogicError_WhenLiteralEmptyOnTypedPort) {
  const std::string msg =
      messageOf<BT::LogicError>(create(mainTree("<TypedPorts speed=\"\"/>")));
  EXPECT_TRUE(has(
      msg, "The port with name \"speed\" and value \"\" can not be converted to double"));
}

TEST_F(XmlErrors, AcceptsAnyLiteral_WhenPortIsString) {
  EXPECT_NO_THROW((void)factory.createTreeFromText(
      mainTree("<TypedPorts label=\"\" target=\"5\" speed=\"0.5\"/>")));
}

//---------------------------------------------------------------- instance names

TEST_F(XmlErrors, ThrowsRuntimeError_WhenInstanceNameHasControlCharacter) {
  const std::string msg = messageOf<BT::RuntimeError>(create(
      mainTree("<Sequence>\n<AlwaysSuccess name=\"bad&#x7F;name\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "contains invalid control character"));
  EXPECT_TRUE(has(msg, ":4:"));
}

// Both are instantiation errors (05 §1, §6): a document whose unused tree
// has one loads, and its other trees can be created; creating that tree
// fails at its line. (They were load-time checks, so the whole file was
// refused.)
TEST_F(XmlErrors, IdAttributeAndBadInstanceNameFailOnlyTheTreeThatHasThem) {
  const std::string xml =
      "<root BTCPP_format=\"4\">\n"
      "<BehaviorTree ID=\"Good\"><AlwaysSuccess/></BehaviorTree>\n"
      "<BehaviorTree ID=\"WithId\"><Sequence>\n<SyncAction ID=\"x\"/>\n</Sequence>"
      "</BehaviorTree>\n"
      "<BehaviorTree ID=\"WithDel\"><Sequence>\n\n<AlwaysSuccess name=\"a&#x7F;b\"/>\n"
      "</Sequence></BehaviorTree>\n"
      "</root>";
  ASSERT_NO_THROW(factory.registerBehaviorTreeFromText(xml));
  EXPECT_EQ(factory.createTree("Good").tickOnce(), BT::NodeStatus::SUCCESS);
  const std::string id =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTree("WithId"); });
  EXPECT_TRUE(startsWith(id, "(xml text):4:")) << id;
  EXPECT_TRUE(has(id, "Attribute [ID] is not allowed in <SyncAction>")) << id;
  EXPECT_TRUE(has(id, "in tree 'WithId'")) << id;
  const std::string del =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTree("WithDel"); });
  EXPECT_TRUE(startsWith(del, "(xml text):8:")) << del;
  EXPECT_TRUE(has(del, "contains invalid control character (ASCII 127)")) << del;
}

//---------------------------------------------------------------- VerifyXML

TEST(VerifyXml, ChecksStructureAgainstGivenNodeTypes) {
  const std::unordered_map<std::string, BT::NodeType> nodes = {
      {"Foo", BT::NodeType::ACTION},
      {"Seq", BT::NodeType::CONTROL},
      {"Deco", BT::NodeType::DECORATOR}};
  EXPECT_NO_THROW(
      BT::VerifyXML("<root BTCPP_format=\"4\"><BehaviorTree "
                    "ID=\"T\"><Seq><Foo/><Deco><Foo/></Deco></Seq>"
                    "</BehaviorTree></root>",
                    nodes));
  const std::string unknown = messageOf<BT::RuntimeError>([&] {
    BT::VerifyXML(
        "<root BTCPP_format=\"4\">\n<BehaviorTree "
        "ID=\"T\">\n<Bar/>\n</BehaviorTree>\n</root>",
        nodes);
  });
  EXPECT_TRUE(has(unknown, "Node not recognized: Bar"));
  EXPECT_TRUE(has(unknown, ":3:"));
  EXPECT_THROW(
      BT::VerifyXML("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Foo><Foo/></Foo>"
                    "</BehaviorTree></root>",
                    nodes),
      BT::RuntimeError);
  EXPECT_THROW(BT::VerifyXML("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Deco/>"
                             "</BehaviorTree></root>",
                             nodes),
               BT::RuntimeError);
}

// A node UID is 16 bits: the node that would need the 65,536th names the
// file, its line and its tree.
TEST_F(XmlErrors, NamesTheElement_WhenTheTreeHasTooManyNodesForItsUids) {
  std::string body = "<Sequence>\n";
  for (int i = 0; i < 65535; i++) {
    body += "<AlwaysSuccess/>\n";
  }
  body += "</Sequence>";
  const std::string msg = messageOf<BT::RuntimeError>(create(mainTree(body)));
  EXPECT_TRUE(has(msg, "A tree cannot have more than 65535 nodes")) << msg.substr(0, 300);
  // mainTree's body starts on line 3: the Sequence (UID 1), then children 2..65535.
  EXPECT_TRUE(startsWith(msg, "(xml text):65538:")) << msg.substr(0, 300);
  EXPECT_TRUE(has(msg, "in tree 'Main'")) << msg.substr(0, 300);
}

}  // namespace

namespace {
// Throws, from its constructor, the exception its `kind` port names.
class ThrowsWhenBuilt : public BT::SyncActionNode {
 public:
  ThrowsWhenBuilt(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {
    const std::string kind(getRawPortValue("kind"));
    if (kind == "invalid_argument") {
      throw std::invalid_argument("bad argument");
    }
    if (kind == "out_of_range") {
      throw std::out_of_range("out of range");
    }
    if (kind == "overflow_error") {
      throw std::overflow_error("overflow");
    }
    if (kind == "node_execution") {  // e.g. a tree of its own that it ticked
      throw BT::NodeExecutionError({"inner", "Inner::7", "InnerAction"}, "inner failed",
                                   std::make_exception_ptr(std::out_of_range("inner")));
    }
    throw std::runtime_error("plain");
  }
  static BT::PortsList providedPorts() { return {BT::InputPort<std::string>("kind")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

template <typename E>
void expectLocated(BT::BehaviorTreeFactory& factory, const std::string& kind,
                   const std::string& text) {
  SCOPED_TRACE(kind);
  const std::string msg = canopy_test::messageOf<E>([&] {
    (void)factory.createTreeFromText(
        canopy_test::mainTree("<Sequence>\n<ThrowsWhenBuilt name=\"t\" kind=\"" + kind +
                              "\"/>\n</Sequence>"));
  });
  EXPECT_TRUE(canopy_test::startsWith(msg, "(xml text):4: ")) << msg;
  EXPECT_TRUE(canopy_test::has(msg, text));
}
}  // namespace

TEST_F(XmlErrors, AConstructorsStandardExceptionKeepsItsClass_WithTheLocationAdded) {
  // 06 §1.4: they "propagate unchanged"; an std::invalid_argument arrived as
  // a plain std::logic_error.
  factory.registerNodeType<ThrowsWhenBuilt>("ThrowsWhenBuilt");
  expectLocated<std::invalid_argument>(factory, "invalid_argument", "bad argument");
  expectLocated<std::out_of_range>(factory, "out_of_range", "out of range");
  expectLocated<std::overflow_error>(factory, "overflow_error", "overflow");
  expectLocated<std::runtime_error>(factory, "plain", "plain");
}

// A NodeExecutionError arrived without file:line: its class, the node it
// names and the exception it carries are kept, and the location is put
// before its original message.
TEST_F(XmlErrors, AConstructorsNodeExecutionErrorIsLocatedAndKeepsWhatItCarries) {
  factory.registerNodeType<ThrowsWhenBuilt>("ThrowsWhenBuilt");
  try {
    (void)factory.createTreeFromText(
        mainTree("<Sequence>\n<ThrowsWhenBuilt name=\"t\" "
                 "kind=\"node_execution\"/>\n</Sequence>"));
    FAIL() << "no exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_TRUE(startsWith(err.what(),
                           "Exception in node 'Inner::7' [InnerAction]: (xml text):4: "
                           "inner failed"))
        << err.what();
    EXPECT_TRUE(startsWith(err.originalMessage(), "(xml text):4: inner failed"))
        << err.originalMessage();
    EXPECT_TRUE(has(err.originalMessage(), "node 't'")) << err.originalMessage();
    EXPECT_EQ(err.failedNode().node_name, "inner");
    EXPECT_EQ(err.failedNode().node_path, "Inner::7");
    EXPECT_THROW(std::rethrow_exception(err.originalException()), std::out_of_range);
  }
}

TEST(VerifyXml, RefusesASecondTreeNodesModel_AsTheLoaderDoes) {
  const std::unordered_map<std::string, BT::NodeType> nodes = {{"Foo", BT::NodeType::ACTION}};
  const std::string msg = messageOf<BT::RuntimeError>([&] {
    BT::VerifyXML("<root BTCPP_format=\"4\">\n<TreeNodesModel/>\n<TreeNodesModel/>\n"
                  "<BehaviorTree ID=\"T\"><Foo/></BehaviorTree>\n</root>",
                  nodes);
  });
  EXPECT_TRUE(has(msg, "Only a single node <TreeNodesModel> is supported"));
  EXPECT_TRUE(has(msg, ":3:"));
}

//------------------------------------------------------ long values in messages

// A message quotes a value of the document whole up to 256 characters, else
// its first 200 and its length: a 50 MB attribute made a 100 MB message
// (quoted twice), and a 10,000-character ID took seconds to be refused (the
// "did you mean" table, length x length per candidate).
TEST_F(XmlErrors, QuotesLongValuesShortened_AndSuggestsNothingForAVeryLongName) {
  const std::string long_id = "Unknown" + std::string(10000, 'x');
  const std::string unknown = messageOf<BT::RuntimeError>(
      create(mainTree("<Action ID=\"" + long_id + "\"/>")));
  EXPECT_TRUE(has(unknown, "Node not recognized: Unknown" + std::string(193, 'x') +
                               "... (10007 bytes)"));
  EXPECT_FALSE(has(unknown, "did you mean"));
  EXPECT_LT(unknown.size(), 1000u) << unknown.size();

  const std::string subtree = messageOf<std::runtime_error>(
      create(mainTree("<SubTree ID=\"" + long_id + "\"/>")));
  EXPECT_TRUE(has(subtree, "(10007 bytes)"));
  EXPECT_LT(subtree.size(), 1000u) << subtree.size();

  const std::string value = messageOf<BT::LogicError>(create(mainTree(
      "<Repeat num_cycles=\"" + std::string(100000, '7') + "z\"><AlwaysSuccess/></Repeat>")));
  EXPECT_TRUE(has(value, "(100001 bytes)"));
  EXPECT_LT(value.size(), 1500u) << value.size();
  // A value up to 256 characters is quoted whole, as before.
  const std::string whole = messageOf<BT::LogicError>(create(mainTree(
      "<Repeat num_cycles=\"" + std::string(250, '7') + "z\"><AlwaysSuccess/></Repeat>")));
  EXPECT_TRUE(has(whole, "[" + std::string(250, '7') + "z]"));
}

TEST_F(XmlErrors, ShortensALongValueAtACharacterBoundary) {
  std::string id = "x";
  for (int i = 0; i < 200; i++) {
    id += "\xC3\xA9";  // é: byte 200 falls inside one
  }
  const std::string msg =
      messageOf<BT::RuntimeError>(create(mainTree("<Action ID=\"" + id + "\"/>")));
  std::string shown = "x";
  for (int i = 0; i < 99; i++) {
    shown += "\xC3\xA9";
  }
  EXPECT_TRUE(has(msg, "Node not recognized: " + shown + "... (401 bytes)")) << msg;
}
