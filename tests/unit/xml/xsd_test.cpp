// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// writeTreeXSD: the schema accepts every XML file of examples/ and tests/,
// and Canopy's own output, and rejects what the loader rejects at the
// structure level. Validated with xmllint (Debian libxml2-utils).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "test_nodes.h"

namespace fs = std::filesystem;
using BT::NodeStatus;

namespace {

// A node with every kind of port, as in spec 14's example.
class MyAction : public BT::SyncActionNode {
 public:
  MyAction(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("value", 42, "the value"), BT::OutputPort<std::string>("out"),
            BT::BidirectionalPort<double>("io"), BT::InputPort("any")};
  }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

// A double default printed with an exponent ("1e-04").
class Tolerance : public BT::SyncActionNode {
 public:
  Tolerance(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<double>("tol", 0.0001, "a small number")};
  }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

// Defaults that the schema spelled wrong (an output port's, infinity, NaN),
// and a bool port for its spellings.
class Limits : public BT::SyncActionNode {
 public:
  Limits(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::OutputPort<int>("result", "{result}", "where to write"),
            BT::InputPort<double>("max", std::numeric_limits<double>::infinity(), "no limit"),
            BT::InputPort<double>("min", -std::numeric_limits<double>::infinity(), ""),
            BT::InputPort<double>("unset", std::numeric_limits<double>::quiet_NaN(), ""),
            BT::InputPort<bool>("flag", true, "")};
  }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

// An integer port of every width and signedness.
class Widths : public BT::SyncActionNode {
 public:
  Widths(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int8_t>("i8"),   BT::InputPort<uint8_t>("u8"),
            BT::InputPort<int16_t>("i16"), BT::InputPort<uint16_t>("u16"),
            BT::InputPort<int>("i32"),     BT::InputPort<unsigned>("u32"),
            BT::InputPort<int64_t>("i64"), BT::InputPort<uint64_t>("u64")};
  }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

class Xsd : public ::testing::Test {
 protected:
  Xsd() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<MyAction>("MyAction");
    factory.registerNodeType<Tolerance>("Tolerance");
    // the nodes of examples/crossdoor.xml
    for (const char* id : {"PassThroughDoor", "OpenDoor", "PickLock", "SmashDoor"}) {
      factory.registerSimpleAction(id, [](BT::TreeNode&) { return NodeStatus::SUCCESS; });
    }
    factory.registerSimpleCondition("IsDoorClosed",
                                    [](BT::TreeNode&) { return NodeStatus::SUCCESS; });
    factory.addMetadataToManifest("MyAction", {{"description", "does <things>"}});
    dir = fs::temp_directory_path() / ("canopy_xsd_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    schema = dir / "trees.xsd";
    std::ofstream(schema) << BT::writeTreeXSD(factory);
  }
  ~Xsd() override { fs::remove_all(dir); }

  // xmllint's verdict on `file`; its messages go to the test log.
  bool validates(const fs::path& file) {
    const std::string command = "xmllint --noout --schema '" + schema.string() + "' '" +
                                file.string() + "' 2>&1";
    return std::system(command.c_str()) == 0;
  }
  bool validatesText(const std::string& xml, const std::string& name) {
    const fs::path file = dir / name;
    std::ofstream(file) << xml;
    return validates(file);
  }

  BT::BehaviorTreeFactory factory;
  fs::path dir;
  fs::path schema;
};

// Fixtures that are wrong on purpose (tests/**/invalid/) or that use nodes
// of a plugin (tests/**/needs_plugins/) are not loadable on their own.
bool isStandaloneTree(const fs::path& file) {
  for (const auto& part : file) {
    if (part == "invalid" || part == "needs_plugins") {
      return false;
    }
  }
  return true;
}

std::vector<fs::path> xmlFilesUnder(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file() && entry.path().extension() == ".xml" &&
        isStandaloneTree(entry.path())) {
      files.push_back(entry.path());
    }
  }
  return files;
}

const fs::path kSourceDir = fs::path(CANOPY_TEST_DATA_DIR).parent_path().parent_path();

}  // namespace

TEST_F(Xsd, SchemaIsItselfAValidXmlSchemaDocument) {
  const std::string text = BT::writeTreeXSD(factory);
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0), 0u);
  EXPECT_NE(text.find("<xs:element name=\"MyAction\" type=\"MyActionType\"/>"),
            std::string::npos);
  EXPECT_NE(text.find("<xs:attribute name=\"value\" type=\"integerOrBlackboardType\" "
                      "default=\"42\"/>"),
            std::string::npos);
  // an empty tree file is rejected by a valid schema (not a schema error)
  EXPECT_FALSE(validatesText("<root BTCPP_format=\"4\"><Nope/></root>", "nope.xml"));
}

TEST_F(Xsd, EveryXmlFileOfExamplesAndTestsValidates) {
  std::vector<fs::path> files = xmlFilesUnder(kSourceDir / "examples");
  const auto test_files = xmlFilesUnder(kSourceDir / "tests");
  files.insert(files.end(), test_files.begin(), test_files.end());
  ASSERT_GE(files.size(), 2u);
  for (const auto& file : files) {
    EXPECT_TRUE(validates(file)) << file;
    // and the loader agrees with the schema
    EXPECT_NO_THROW(factory.registerBehaviorTreeFromFile(file)) << file;
  }
}

TEST_F(Xsd, OurOwnOutputValidates_TreesWithMetadataAndAllModels) {
  auto tree = factory.createTreeFromFile(fs::path(CANOPY_TEST_DATA_DIR) / "mission.xml");
  EXPECT_TRUE(validatesText(BT::WriteTreeToXML(tree, true, true), "tree_full.xml"));
  EXPECT_TRUE(validatesText(BT::WriteTreeToXML(tree, false, false), "tree_plain.xml"));
  auto with_ports = factory.createTreeFromText(canopy_test::mainTree(
      R"(<MyAction value="7" out="{o}" io="{d}" any="x" _skipIf="false"/>)"));
  EXPECT_TRUE(validatesText(BT::WriteTreeToXML(with_ports, true, true), "ports.xml"));
  EXPECT_TRUE(validatesText(BT::writeTreeNodesModelXML(factory, true), "models.xml"));
}

TEST_F(Xsd, RejectsUnknownNodesWrongChildrenCountsAndBadLiterals) {
  using canopy_test::mainTree;
  EXPECT_TRUE(validatesText(mainTree(R"(<MyAction value="3"/>)"), "ok.xml"));
  EXPECT_FALSE(validatesText(mainTree(R"(<NoSuchNode/>)"), "unknown.xml"));
  EXPECT_FALSE(validatesText(
      mainTree(R"(<Inverter><AlwaysSuccess/><AlwaysSuccess/></Inverter>)"), "two.xml"));
  EXPECT_FALSE(validatesText(mainTree(R"(<Inverter/>)"), "none.xml"));
  EXPECT_FALSE(validatesText(mainTree(R"(<MyAction value="abc"/>)"), "literal.xml"));
  EXPECT_TRUE(validatesText(mainTree(R"(<MyAction value="{v}"/>)"), "pointer.xml"));
  EXPECT_FALSE(validatesText(mainTree(R"(<MyAction out="literal"/>)"), "output.xml"));
  EXPECT_FALSE(validatesText(mainTree(R"(<MyAction nope="1"/>)"), "port.xml"));
}

TEST_F(Xsd, AcceptsNumbersWithAnExponentAndTheEqualsPointer) {
  // The schema itself was invalid: the default "1e-04" is no xs:decimal.
  EXPECT_NE(BT::writeTreeXSD(factory).find("default=\"1e-04\""), std::string::npos);
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence><Tolerance/><Tolerance tol="2.5E3"/><MyAction out="=" io="="/></Sequence>)"));
  const std::string written = BT::WriteTreeToXML(tree, false, true);
  EXPECT_NE(written.find("tol=\"1e-04\""), std::string::npos) << written;
  EXPECT_TRUE(validatesText(written, "exponent.xml")) << written;
  EXPECT_FALSE(validatesText(canopy_test::mainTree(R"(<Tolerance tol="x1"/>)"), "bad_number.xml"));
  EXPECT_FALSE(validatesText(canopy_test::mainTree(R"(<MyAction out="=="/>)"), "equals2.xml"));
}

TEST_F(Xsd, SchemaStaysValid_ForOutputDefaultsInfinityNanAndNodeIdsLikeItsOwnTypes) {
  // An output port's default was refused by the port model type, "inf" and
  // "nan" are no xs:double, and a node registered as "explicitAction" or
  // "inputPort" declared a second global type of that name: each made the
  // schema (or the model it should accept) invalid.
  factory.registerNodeType<Limits>("Limits");
  for (const char* id : {"explicitAction", "inputPort", "metadataFields"}) {
    factory.registerSimpleAction(id, [](BT::TreeNode&) { return NodeStatus::SUCCESS; });
  }
  std::ofstream(schema) << BT::writeTreeXSD(factory);
  const std::string xsd = BT::writeTreeXSD(factory);
  EXPECT_NE(xsd.find(R"(default="inf")"), std::string::npos);
  EXPECT_NE(xsd.find(R"(default="-inf")"), std::string::npos);
  EXPECT_NE(xsd.find(R"(name="explicitActionType_")"), std::string::npos);
  // (xmllint fails to compile an invalid schema, and then validates nothing.)
  EXPECT_TRUE(validatesText(BT::writeTreeNodesModelXML(factory, true), "models.xml"));
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence><Limits flag="True"/><Limits max="2.5" flag="FALSE"/><explicitAction/>)"
      R"(<inputPort/></Sequence>)"));
  EXPECT_TRUE(validatesText(BT::WriteTreeToXML(tree, true, true), "limits.xml"));
  EXPECT_FALSE(validatesText(canopy_test::mainTree(R"(<Limits flag="yes"/>)"), "flag.xml"));
  EXPECT_TRUE(validatesText(canopy_test::mainTree(R"(<Limits max="Infinity" min="-INF"/>)"),
                            "spellings.xml"));
  EXPECT_FALSE(validatesText(canopy_test::mainTree(R"(<Limits max="infinite"/>)"), "inf.xml"));
}

TEST_F(Xsd, SchemaStaysValid_ForIdsThatAreNoElementNames) {
  // "My Action" or "3D" as an element name made the schema fail to compile
  // (not an xs:NCName), and an ID "Action" declared a second element of that
  // name: one such registration and the schema validated nothing. They are
  // written in the explicit form, which the schema accepts.
  for (const char* id : {"My Action", "3D", "Action"}) {
    factory.registerSimpleAction(id, [](BT::TreeNode&) { return NodeStatus::SUCCESS; });
  }
  std::ofstream(schema) << BT::writeTreeXSD(factory);
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence><Action ID="My Action"/><Action ID="3D"/><Action ID="Action"/>)"
      R"(<MyAction value="1"/></Sequence>)"));
  EXPECT_TRUE(validatesText(BT::WriteTreeToXML(tree, true, true), "ids.xml"));
  EXPECT_FALSE(validatesText(canopy_test::mainTree(R"(<MyAction value="x"/>)"), "bad.xml"));
}

TEST_F(Xsd, AcceptsWhatTheLoaderReads_DescriptionsModelOrderAndSpacedPointers) {
  // Each of these loads, and the schema refused it: a tree's _description, a
  // port model's description attribute (05 §7), a model's description before
  // its ports, a pointer with spaces around it (04 §2 ignores them), the
  // `editable` attribute Groot2 writes on a SubTree's model.
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main" _description="the main tree">
    <Sequence><MyAction value=" {v} " out=" {o}"/></Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Other">
      <description>before the ports</description>
      <input_port name="p" type="int" description="an attribute"/>
      <MetadataFields><Metadata k="v"/></MetadataFields>
      <output_port name="q"/>
    </Action>
    <SubTree ID="Saved" editable="true"><input_port name="x" default="9"/></SubTree>
  </TreeNodesModel>
</root>
)";
  BT::BehaviorTreeFactory loader;
  loader.registerNodeType<MyAction>("MyAction");
  EXPECT_NO_THROW((void)loader.createTreeFromText(xml));
  EXPECT_TRUE(validatesText(xml, "accepted.xml"));
  EXPECT_FALSE(validatesText(canopy_test::mainTree(R"(<MyAction out="x {o}"/>)"), "bad.xml"));
}

// Each of these validated, and the loader refused it: std::from_chars takes
// no '+' and no spaces (xs:integer, xs:decimal and xs:boolean collapse
// spaces and take '+'), "{}" names no entry, int8_t and uint8_t ports had no
// type, a control needs a child (TryCatch two).
TEST_F(Xsd, RejectsWhatTheLoaderRefuses_SignsSpacesEmptyPointersAndTooFewChildren) {
  using canopy_test::mainTree;
  factory.registerNodeType<Limits>("Limits");
  factory.registerSimpleAction("Bytes", [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
                               {BT::InputPort<uint8_t>("u8"), BT::InputPort<int8_t>("i8")});
  std::ofstream(schema) << BT::writeTreeXSD(factory);
  const std::vector<std::string> refused = {
      R"(<MyAction value="+5"/>)",  R"(<MyAction value=" 5"/>)",  R"(<Tolerance tol="+1.5"/>)",
      R"(<Tolerance tol=" 1.5"/>)", R"(<Limits flag=" true"/>)",  R"(<Limits flag="true "/>)",
      R"(<MyAction value="{}"/>)",  R"(<Bytes u8="abc"/>)",       R"(<Bytes i8="x"/>)",
      R"(<Sleep msec="+5"/>)",
      R"(<Sequence/>)",             R"(<TryCatch><AlwaysSuccess/></TryCatch>)",
      R"(<Control ID="Sequence"/>)"};
  int n = 0;
  for (const std::string& body : refused) {
    const std::string xml = mainTree(body);
    EXPECT_FALSE(validatesText(xml, "refused" + std::to_string(n++) + ".xml")) << body;
    BT::BehaviorTreeFactory loader;
    canopy_test::registerTestNodes(loader);
    loader.registerNodeType<MyAction>("MyAction");
    loader.registerNodeType<Tolerance>("Tolerance");
    loader.registerNodeType<Limits>("Limits");
    loader.registerSimpleAction("Bytes", [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
                                {BT::InputPort<uint8_t>("u8"), BT::InputPort<int8_t>("i8")});
    EXPECT_ANY_THROW((void)loader.createTreeFromText(xml)) << body;
  }
  const std::vector<std::string> accepted = {
      R"(<MyAction value="-5"/>)", R"(<Tolerance tol="-1.5e3"/>)", R"(<Tolerance tol=".5"/>)",
      R"(<Tolerance tol="5."/>)",  R"(<Limits flag="0"/>)",        R"(<Bytes u8="200" i8="-3"/>)",
      R"(<TryCatch><AlwaysSuccess/><AlwaysFailure/></TryCatch>)",
      R"(<Control ID="Sequence"><AlwaysSuccess/></Control>)"};
  for (const std::string& body : accepted) {
    EXPECT_TRUE(validatesText(mainTree(body), "accepted" + std::to_string(n++) + ".xml")) << body;
  }
}

// IsAllowedPortName takes names no schema can declare as attributes ("a+b",
// "xmlns", a byte that is not UTF-8; the schema writer threw for it): one
// such port made the whole schema invalid (xmllint: not an xs:NCName), so
// nothing validated. They are left out of their node's type.
TEST_F(Xsd, PortNamesNoSchemaCanDeclareAreLeftOut_TheSchemaStaysValid) {
  factory.registerSimpleAction(
      "OddPorts", [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
      {BT::InputPort<int>("a+b"), BT::InputPort<int>("a@b"), BT::InputPort<int>("xmlns"),
       BT::InputPort<int>("K\xfc" "che"), BT::InputPort<int>("fine")});
  const std::string xsd = BT::writeTreeXSD(factory);
  std::ofstream(schema) << xsd;
  EXPECT_EQ(xsd.find(R"(name="a+b")"), std::string::npos);
  EXPECT_EQ(xsd.find(R"(name="xmlns")"), std::string::npos);
  EXPECT_TRUE(validatesText(canopy_test::mainTree(R"(<OddPorts fine="1"/>)"), "odd.xml"));
  EXPECT_FALSE(validatesText(canopy_test::mainTree(R"(<OddPorts fine="x"/>)"), "odd_bad.xml"));
}

// The loader refuses "root", "a.b" and "Nav::MoveTo" as element names
// (05 §8) but takes them in the explicit form: the writer wrote them as
// elements, and the output did not load back (the schema declared them too,
// so it validated a tree that did not load).
TEST_F(Xsd, IdsTheLoaderRefusesAsElementsAreWrittenAndValidatedInTheExplicitForm) {
  for (const char* id : {"root", "a.b", "Nav::MoveTo"}) {
    factory.registerSimpleAction(id, [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
                                 {BT::InputPort<int>("v")});
  }
  const std::string xsd = BT::writeTreeXSD(factory);
  std::ofstream(schema) << xsd;
  EXPECT_EQ(xsd.find(R"(<xs:element name="a.b")"), std::string::npos);
  EXPECT_EQ(xsd.find(R"(name="rootType")"), std::string::npos);
  auto tree = factory.createTreeFromText(canopy_test::mainTree(
      R"(<Sequence><Action ID="root" v="1"/><Action ID="a.b" v="2"/>)"
      R"(<Action ID="Nav::MoveTo" v="3"/></Sequence>)"));
  const std::string xml = BT::WriteTreeToXML(tree, false, false);
  EXPECT_NE(xml.find(R"(<Action ID="root")"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<Action ID="a.b")"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<Action ID="Nav::MoveTo")"), std::string::npos) << xml;
  auto copy = factory.createTreeFromText(xml);
  EXPECT_EQ(BT::WriteTreeToXML(copy, false, false), xml);
  EXPECT_TRUE(validatesText(xml, "explicit_ids.xml")) << xml;
  EXPECT_FALSE(validatesText(canopy_test::mainTree(R"(<Sequence><a.b v="1"/></Sequence>)"),
                             "compact_dot.xml"));
}

// The schema and the loader agree on these integer literals of every width:
// one pattern for all of them accepted "-1" for an unsigned port and "256"
// for a uint8_t, which the loader refuses. (Not compared: a number followed
// by other text, "1e3" or "0x10", which the loader reads by its prefix, 04 §4.2, and
// the schema refuses.)
TEST_F(Xsd, IntegerPortsAcceptExactlyTheLiteralsTheLoaderReads) {
  factory.registerNodeType<Widths>("Widths");
  std::ofstream(schema) << BT::writeTreeXSD(factory);
  const char* literals[] = {
      "0", "-0", "007", "127", "128", "-128", "-129", "255", "256", "-1", "32767",
      "32768", "-32769", "65535", "65536", "2147483647", "2147483648", "-2147483648",
      "-2147483649", "4294967295", "4294967296", "9223372036854775807",
      "9223372036854775808", "-9223372036854775808", "-9223372036854775809",
      "18446744073709551615", "18446744073709551616", "+5", "-000",
      // beyond a range with leading zeros or by digit count,
      // which a {1,N} quantifier let xmllint accept
      "2101", "-02101", "00123456", "-000327679", "00655359", "922337203685477580",
      "0000000000000000000000255"};
  int accepted = 0;
  for (const char* port : {"i8", "u8", "i16", "u16", "i32", "u32", "i64", "u64"}) {
    for (const char* literal : literals) {
      const std::string xml = canopy_test::mainTree(std::string("<Widths ") + port +
                                                    "=\"" + literal + "\"/>");
      bool loads = true;
      try {
        (void)factory.createTreeFromText(xml);
      } catch (const std::exception&) {
        loads = false;
      }
      accepted += loads ? 1 : 0;
      EXPECT_EQ(validatesText(xml, "width.xml"), loads)
          << port << "=\"" << literal << "\"";
    }
  }
  EXPECT_GT(accepted, 40);  // both verdicts occur
}
