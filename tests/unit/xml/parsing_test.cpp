// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Loading XML documents (spec 05 §1-§3, §6, §6.1) and choosing the main tree
// (06 §1.2, §1.4): several trees per document, compact and explicit forms,
// TreeNodesModel, files and includes, clearing and replacing definitions,
// node paths, UIDs and default port values.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/controls/sequence_node.h"
#include "behaviortree_cpp/decorators/inverter_node.h"
#include "behaviortree_cpp/decorators/subtree_node.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "test_nodes.h"
#include "xml_errors_fixture.h"

namespace {

namespace fs = std::filesystem;
using canopy_test::mainTree;

const BT::NodeConfig& cfg(const BT::TreeNode* node) { return node->config(); }

/// A fresh directory for one test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::path(::testing::TempDir()) /
            ("canopy_parsing_" + std::string(info->test_suite_name()) + "_" +
             info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path write(const std::string& relative, const std::string& text) const {
    fs::path file = path_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// A node with defaults on every kind of port; tick() records what it read.
class DefaultsNode : public BT::SyncActionNode {
 public:
  DefaultsNode(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("number", 42, "a number"),
            BT::InputPort<std::string>("text", "hello", "a text"),
            BT::OutputPort<int>("result", "{result}", "where to write"),
            BT::BidirectionalPort<int>("both", 5, "in/out"),
            BT::InputPort<int>("plain", "no default")};
  }
  BT::NodeStatus tick() override {
    number = getInput<int>("number").value_or(-1);
    text = getInput<std::string>("text").value_or("?");
    (void)setOutput("result", number + 1);
    return BT::NodeStatus::SUCCESS;
  }
  int number = 0;
  std::string text;
};

std::vector<std::string> subtreeIds(const BT::Tree& tree) {
  std::vector<std::string> ids;
  for (const auto& s : tree.subtrees) {
    ids.push_back(s->tree_ID);
  }
  return ids;
}

class XmlParsing : public ::testing::Test {
 protected:
  void SetUp() override { canopy_test::registerTestNodes(factory); }
  BT::BehaviorTreeFactory factory;
};

//---------------------------------------------------------------- documents and main tree

TEST_F(XmlParsing, RegistersEveryTreeSorted_WhenDocumentHasSeveralTrees) {
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4">
  <BehaviorTree ID="Zeta"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="Alpha"><AlwaysFailure/></BehaviorTree>
  <BehaviorTree ID="Mid"><SyncAction/></BehaviorTree>
</root>)");
  EXPECT_EQ(factory.registeredBehaviorTrees(),
            (std::vector<std::string>{"Alpha", "Mid", "Zeta"}));
  auto tree = factory.createTree("Alpha");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "Alpha");
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::FAILURE);
}

TEST_F(XmlParsing, UsesMainTreeToExecute_WhenAttributePresent) {
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4" main_tree_to_execute="Second">
  <BehaviorTree ID="First"><AlwaysFailure/></BehaviorTree>
  <BehaviorTree ID="Second"><AlwaysSuccess/></BehaviorTree>
</root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "Second");
  EXPECT_EQ(tree.rootNode()->registrationName(), "AlwaysSuccess");
}

TEST_F(XmlParsing, UsesOnlyTree_WhenSingleTreeWithIdAndNoMainAttribute) {
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="Earlier"><AlwaysFailure/></BehaviorTree></root>)");
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4">
  <BehaviorTree ID="Only"><AlwaysSuccess/></BehaviorTree>
  <TreeNodesModel><Action ID="SyncAction"/></TreeNodesModel>
</root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "Only");
}

TEST_F(XmlParsing, UsesOnlyTree_EvenWhenItsIdLooksLikeAnAnonymousOne) {
  // "BehaviorTree_A" is written in the XML: rule 2 applies (it was taken for
  // an anonymous tree, and the first document's main tree was built).
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4" main_tree_to_execute="Other">
  <BehaviorTree ID="BehaviorTree_A"><AlwaysFailure/></BehaviorTree>
  <BehaviorTree ID="Other"><AlwaysFailure/></BehaviorTree>
</root>)");
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="BehaviorTree_A"><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "BehaviorTree_A");
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

TEST_F(XmlParsing, RegistersAnonymousTree_WhenSingleTreeWithoutId) {
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "BehaviorTree_0");
  auto ids = factory.registeredBehaviorTrees();
  EXPECT_NE(std::find(ids.begin(), ids.end(), "BehaviorTree_0"), ids.end());
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

TEST_F(XmlParsing, NumbersAnonymousTreesWithCounter_WhenLoadedRepeatedly) {
  const std::string anonymous =
      R"(<root BTCPP_format="4"><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>)";
  factory.registerBehaviorTreeFromText(anonymous);
  auto tree = factory.createTreeFromText(anonymous);
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "BehaviorTree_1");
}

TEST_F(XmlParsing, UsesTheOneNewTree_WhenDocumentReplacesOneAndAddsOne) {
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="Old"><AlwaysFailure/></BehaviorTree></root>)");
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4">
  <BehaviorTree ID="Old"><AlwaysFailure/></BehaviorTree>
  <BehaviorTree ID="New"><AlwaysSuccess/></BehaviorTree>
</root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "New");
}

TEST_F(XmlParsing, UsesFirstDocumentMainTree_WhenNewDocumentIsAmbiguous) {
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4" main_tree_to_execute="X">
  <BehaviorTree ID="X"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="Y"><AlwaysFailure/></BehaviorTree>
</root>)");
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4">
  <BehaviorTree ID="P"><AlwaysFailure/></BehaviorTree>
  <BehaviorTree ID="Q"><AlwaysFailure/></BehaviorTree>
</root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "X");
}

TEST_F(XmlParsing, UsesOnlyRegisteredTree_WhenNewDocumentHasNoTree) {
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="Lonely"><AlwaysSuccess/></BehaviorTree></root>)");
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4"><TreeNodesModel><Action ID="Foo"/></TreeNodesModel></root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "Lonely");
}

TEST_F(XmlParsing, ThrowsRuntimeError_WhenMainTreeCannotBeChosen) {
  try {
    (void)factory.createTreeFromText(R"(
<root BTCPP_format="4">
  <BehaviorTree ID="P"><AlwaysFailure/></BehaviorTree>
  <BehaviorTree ID="Q"><AlwaysFailure/></BehaviorTree>
</root>)");
    FAIL() << "expected RuntimeError";
  } catch (const BT::RuntimeError& e) {
    EXPECT_NE(
        std::string(e.what()).find("[main_tree_to_execute] was not specified correctly"),
        std::string::npos)
        << e.what();
    // located at the document's <root>, and told why
    EXPECT_EQ(std::string(e.what()).rfind("(xml text):2: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 trees are registered"), std::string::npos) << e.what();
  }
}

// Spec 05 §1: a warning on stdout, and the document is read anyway.
TEST_F(XmlParsing, AcceptsMissingFormatAttribute_WithAWarningOnStdout) {
  ::testing::internal::CaptureStdout();
  auto tree = factory.createTreeFromText(
      "\n<root><BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree></root>");
  const std::string printed = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_NE(printed.find("Warning: (xml text):2: <root> has no BTCPP_format attribute"),
            std::string::npos)
      << printed;

  ::testing::internal::CaptureStdout();
  auto with_format = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="U"><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
}

TEST_F(XmlParsing, IgnoresUnknownRootChildrenAndTreeAttributes) {
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4">
  <Whatever foo="bar"/>
  <BehaviorTree ID="T" _description="ignored"><AlwaysSuccess/></BehaviorTree>
</root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "T");
}

//---------------------------------------------------------------- node forms

TEST_F(XmlParsing, BuildsSameNodes_WhenCompactOrExplicitForm) {
  auto tree = factory.createTreeFromText(mainTree(R"(
<Control ID="Sequence" name="seq">
  <Action ID="SyncAction" name="act"/>
  <Condition ID="TestCondition" name="cond"/>
  <Decorator ID="Inverter" name="inv"><AlwaysFailure/></Decorator>
  <SyncAction name="compact"/>
</Control>)"));
  auto* seq = canopy_test::findNode<BT::SequenceNode>(tree, "seq");
  ASSERT_NE(seq, nullptr);
  EXPECT_EQ(seq->childrenCount(), 4u);
  EXPECT_NE(canopy_test::findNode<canopy_test::SyncAction>(tree, "act"), nullptr);
  EXPECT_NE(canopy_test::findNode<canopy_test::TestCondition>(tree, "cond"), nullptr);
  EXPECT_NE(canopy_test::findNode<BT::InverterNode>(tree, "inv"), nullptr);
  EXPECT_NE(canopy_test::findNode<canopy_test::SyncAction>(tree, "compact"), nullptr);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

TEST_F(XmlParsing, IgnoresCategoryWord_WhenExplicitForm) {
  auto tree = factory.createTreeFromText(mainTree(R"(
<Action ID="Sequence" name="seq"><AlwaysSuccess/><AlwaysSuccess/></Action>)"));
  auto* seq = canopy_test::findNode<BT::SequenceNode>(tree, "seq");
  ASSERT_NE(seq, nullptr);
  EXPECT_EQ(seq->registrationName(), "Sequence");
  EXPECT_EQ(seq->childrenCount(), 2u);
}

TEST_F(XmlParsing, NamesNodeAfterId_WhenNameAttributeMissing) {
  auto tree = factory.createTreeFromText(mainTree("<Action ID=\"SyncAction\"/>"));
  ASSERT_NE(tree.rootNode(), nullptr);
  EXPECT_EQ(tree.rootNode()->name(), "SyncAction");
  EXPECT_EQ(tree.rootNode()->registrationName(), "SyncAction");
}

TEST_F(XmlParsing, KeepsNonPortAttributes_InOtherAttributes) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<SyncAction name="a" _description="does things" _uid="99"/>)"));
  const auto& other = cfg(tree.rootNode()).other_attributes;
  ASSERT_EQ(other.count("_description"), 1u);
  EXPECT_EQ(other.at("_description"), "does things");
  EXPECT_EQ(other.count("_uid"), 1u);
  EXPECT_EQ(tree.rootNode()->UID(), 1);  // _uid is not honoured
}

TEST_F(XmlParsing, AcceptsTreeNodesModel_WithEveryCategory) {
  auto tree = factory.createTreeFromText(mainTree(R"(<SubTree ID="Sub"/>)", R"(
<BehaviorTree ID="Sub"><SyncAction/></BehaviorTree>
<TreeNodesModel>
  <Action ID="SyncAction"><input_port name="unused" type="int">text</input_port></Action>
  <Condition ID="TestCondition"/>
  <Control ID="Unknown_control"/>
  <Decorator ID="Deco"><output_port name="o"/></Decorator>
  <SubTree ID="Sub"><inout_port name="io" default="{x}"/></SubTree>
</TreeNodesModel>)"));
  EXPECT_EQ(subtreeIds(tree), (std::vector<std::string>{"Main", "Sub"}));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

//---------------------------------------------------------------- files and includes

TEST_F(XmlParsing, CreatesTreeById_WhenRegisteredFromFile) {
  TempDir dir;
  auto file = dir.write("trees.xml", R"(
<root BTCPP_format="4">
  <BehaviorTree ID="FromFile"><AlwaysFailure/></BehaviorTree>
  <BehaviorTree ID="Other"><AlwaysSuccess/></BehaviorTree>
</root>)");
  factory.registerBehaviorTreeFromFile(file);
  EXPECT_EQ(factory.registeredBehaviorTrees(),
            (std::vector<std::string>{"FromFile", "Other"}));
  auto tree = factory.createTree("FromFile");
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::FAILURE);
}

TEST_F(XmlParsing, CreatesMainTree_WhenCreatedFromFile) {
  TempDir dir;
  auto file = dir.write("main.xml", mainTree("<AlwaysSuccess/>"));
  auto tree = factory.createTreeFromFile(file);
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "Main");
}

TEST_F(XmlParsing, ResolvesIncludesRelativeToIncludingFile) {
  TempDir dir;
  dir.write("sub/leaf.xml", R"(
<root BTCPP_format="4"><BehaviorTree ID="Leaf"><AlwaysFailure/></BehaviorTree></root>)");
  dir.write("sub/middle.xml", R"(
<root BTCPP_format="4">
  <include path="leaf.xml"/>
  <BehaviorTree ID="Middle"><Inverter><SubTree ID="Leaf"/></Inverter></BehaviorTree>
</root>)");
  auto main_file = dir.write("main.xml", R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="sub/middle.xml"/>
  <BehaviorTree ID="Main"><SubTree ID="Middle"/></BehaviorTree>
</root>)");
  // The working directory is not the file's directory.
  ASSERT_NE(fs::current_path(), dir.path());
  auto tree = factory.createTreeFromFile(main_file);
  EXPECT_EQ(subtreeIds(tree), (std::vector<std::string>{"Main", "Middle", "Leaf"}));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(factory.registeredBehaviorTrees(),
            (std::vector<std::string>{"Leaf", "Main", "Middle"}));
}

// A load is all-or-nothing (compat.md): a document whose own tree is wrong
// registers neither its trees nor its includes' (4.10 left the included
// file's trees registered), so the factory is the one before the load.
TEST_F(XmlParsing, RegistersNothing_WhenTheIncludingDocumentFails) {
  TempDir dir;
  dir.write("good.xml", R"(
<root BTCPP_format="4"><BehaviorTree ID="Good"><AlwaysSuccess/></BehaviorTree></root>)");
  auto top = dir.write("top.xml", R"(
<root BTCPP_format="4">
  <include path="good.xml"/>
  <BehaviorTree ID="Fine"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="Top"><NoSuchNode/></BehaviorTree>
</root>)");
  factory.registerBehaviorTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Before"><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_THROW(factory.registerBehaviorTreeFromFile(top), BT::RuntimeError);
  EXPECT_EQ(factory.registeredBehaviorTrees(), (std::vector<std::string>{"Before"}));
}

TEST_F(XmlParsing, LoadsIncludeWithAbsolutePath_WhenDocumentIsText) {
  TempDir dir;
  auto inc = dir.write("inc.xml", R"(
<root BTCPP_format="4"><BehaviorTree ID="Inc"><AlwaysSuccess/></BehaviorTree></root>)");
  auto tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">"
      "<include path=\"" +
      inc.string() +
      "\"/><BehaviorTree ID=\"Main\"><SubTree ID=\"Inc\"/>"
      "</BehaviorTree></root>");
  EXPECT_EQ(subtreeIds(tree), (std::vector<std::string>{"Main", "Inc"}));
}

// 4.10 resolved text includes against the directory of the last file loaded
// (05 §2 note b); Canopy uses the working directory at the time of the call.
TEST_F(XmlParsing, ResolvesTextIncludesAgainstWorkingDirectory_WhenFilesLoadedBefore) {
  TempDir dir;
  dir.write("cwd/inc.xml", R"(
<root BTCPP_format="4"><BehaviorTree ID="Inc"><AlwaysSuccess/></BehaviorTree></root>)");
  dir.write("elsewhere/inc.xml", R"(
<root BTCPP_format="4"><BehaviorTree ID="Inc"><AlwaysFailure/></BehaviorTree></root>)");
  factory.registerBehaviorTreeFromFile(dir.write("elsewhere/other.xml", R"(
<root BTCPP_format="4"><BehaviorTree ID="Other"><AlwaysSuccess/></BehaviorTree></root>)"));
  const fs::path old_cwd = fs::current_path();
  fs::current_path(dir.path() / "cwd");
  BT::NodeStatus status = BT::NodeStatus::IDLE;
  try {
    auto tree = factory.createTreeFromText(
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><include "
        "path=\"inc.xml\"/>"
        "<BehaviorTree ID=\"Main\"><SubTree ID=\"Inc\"/></BehaviorTree></root>");
    status = tree.tickWhileRunning();
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  fs::current_path(old_cwd);
  EXPECT_EQ(status, BT::NodeStatus::SUCCESS);
}

TEST_F(XmlParsing, AcceptsExplicitFormChildren_WhenReactiveSequence) {
  auto tree = factory.createTreeFromText(mainTree(
      R"(<ReactiveSequence><Condition ID="TestCondition"/><Action ID="SyncAction"/></ReactiveSequence>)"));
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

TEST_F(XmlParsing, SkipsIncludes_WhenParserAskedNotToAddThem) {
  BT::XMLParser parser(factory);
  parser.loadFromText(R"(
<root BTCPP_format="4">
  <include path="/this/file/does/not/exist.xml"/>
  <BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree>
</root>)",
                      false);
  EXPECT_EQ(parser.registeredBehaviorTrees(), (std::vector<std::string>{"T"}));
}

//---------------------------------------------------------------- clearing and replacing

TEST_F(XmlParsing, ForgetsTrees_WhenClearRegisteredBehaviorTrees) {
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree></root>)");
  factory.registerBehaviorTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>)");
  ASSERT_EQ(factory.registeredBehaviorTrees().size(), 2u);
  factory.clearRegisteredBehaviorTrees();
  EXPECT_TRUE(factory.registeredBehaviorTrees().empty());
  EXPECT_THROW((void)factory.createTree("A"), std::runtime_error);
  // The anonymous-tree counter starts again at 0.
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_EQ(tree.subtrees[0]->tree_ID, "BehaviorTree_0");
}

TEST_F(XmlParsing, ReplacesDefinition_WhenIdRegisteredAgainLater) {
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree></root>)");
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="A"><AlwaysFailure/></BehaviorTree></root>)");
  EXPECT_EQ(factory.registeredBehaviorTrees(), (std::vector<std::string>{"A"}));
  auto tree = factory.createTree("A");
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::FAILURE);
}

TEST_F(XmlParsing, UsesReplacedSubtree_WhenMainTreeReferencesIt) {
  factory.registerBehaviorTreeFromText(mainTree(R"(<SubTree ID="Sub"/>)", R"(
<BehaviorTree ID="Sub"><AlwaysSuccess/></BehaviorTree>)"));
  factory.registerBehaviorTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="Sub"><AlwaysFailure/></BehaviorTree></root>)");
  auto tree = factory.createTree("Main");
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::FAILURE);
}

TEST_F(XmlParsing, ThrowsStdRuntimeError_WhenTreeIdUnknown) {
  try {
    (void)factory.createTree("Nope");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Can't find a tree with name: Nope"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(XmlParsing, MainTreeThatDoesNotExist_IsReportedAtItsAttribute) {
  const std::string what = canopy_test::messageOf<std::runtime_error>([&] {
    (void)factory.createTreeFromText(
        "\n<root BTCPP_format=\"4\" main_tree_to_execute=\"Mian\">\n"
        "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>");
  });
  EXPECT_EQ(what.rfind("(xml text):2: Can't find a tree with name: Mian", 0), 0u) << what;
  EXPECT_NE(what.find("did you mean 'Main'?"), std::string::npos) << what;
}

// createTree("") takes the first document's main tree: when it is missing,
// the error named only the tree, nowhere (the caller asked for none by name).
TEST_F(XmlParsing, FirstDocumentsMissingMainTree_IsReportedAtItsAttributeByCreateTree) {
  factory.registerBehaviorTreeFromText(
      "\n\n<root BTCPP_format=\"4\" main_tree_to_execute=\"Mian\">\n"
      "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>");
  const std::string what =
      canopy_test::messageOf<std::runtime_error>([&] { (void)factory.createTree(""); });
  EXPECT_EQ(what.rfind("(xml text):3: Can't find a tree with name: Mian (main_tree_to_execute)",
                       0),
            0u)
      << what;
  EXPECT_NE(what.find("did you mean 'Main'?"), std::string::npos) << what;
}

TEST_F(XmlParsing, ThrowsRuntimeError_WhenBlackboardIsNull) {
  factory.registerBehaviorTreeFromText(mainTree("<AlwaysSuccess/>"));
  EXPECT_THROW((void)factory.createTree("Main", nullptr), BT::RuntimeError);
}

TEST_F(XmlParsing, UsesGivenBlackboard_ForMainTree) {
  auto bb = BT::Blackboard::create();
  auto tree = factory.createTreeFromText(mainTree("<AlwaysSuccess/>"), bb);
  EXPECT_EQ(tree.subtrees[0]->blackboard, bb);
  EXPECT_EQ(tree.rootBlackboard(), bb);
}

//---------------------------------------------------------------- paths and UIDs

TEST_F(XmlParsing, AssignsPathsAndUids_InPreOrderThroughSubtrees) {
  auto tree = factory.createTreeFromText(mainTree(R"(
<Sequence>
  <SyncAction name="a"/>
  <SubTree ID="S"/>
</Sequence>)",
                                                  R"(
<BehaviorTree ID="S"><SyncAction/></BehaviorTree>)"));
  std::vector<std::pair<uint16_t, std::string>> seen;
  tree.applyVisitor([&](const BT::TreeNode* node) {
    seen.emplace_back(node->UID(), node->fullPath());
  });
  const std::vector<std::pair<uint16_t, std::string>> expected = {
      {1, "Sequence::1"}, {2, "a"}, {3, "S::3"}, {4, "S::3/SyncAction::4"}};
  EXPECT_EQ(seen, expected);
  ASSERT_EQ(tree.subtrees.size(), 2u);
  EXPECT_EQ(tree.subtrees[1]->instance_name, "S::3");
  EXPECT_EQ(tree.getNodesByPath("S::3/*").size(), 1u);
}

TEST_F(XmlParsing, UsesNameInPath_WhenSubtreeIsNamed) {
  auto tree = factory.createTreeFromText(mainTree(R"(
<Sequence name="root">
  <SubTree ID="S" name="left"/>
  <SubTree ID="S" name="right"/>
</Sequence>)",
                                                  R"(
<BehaviorTree ID="S"><SyncAction name="act"/></BehaviorTree>)"));
  auto left = tree.getNodesByPath("left/act");
  auto right = tree.getNodesByPath("right/act");
  ASSERT_EQ(left.size(), 1u);
  ASSERT_EQ(right.size(), 1u);
  EXPECT_NE(left[0], right[0]);
  EXPECT_EQ(tree.rootNode()->fullPath(), "root");
}

TEST_F(XmlParsing, GivesDistinctUids_ToEveryNode) {
  auto tree = factory.createTreeFromText(mainTree(R"(
<Sequence>
  <SubTree ID="S"/>
  <SubTree ID="S"/>
  <SubTree ID="S"/>
</Sequence>)",
                                                  R"(
<BehaviorTree ID="S"><Inverter><AlwaysFailure/></Inverter></BehaviorTree>)"));
  std::vector<uint16_t> uids;
  tree.applyVisitor([&](const BT::TreeNode* node) { uids.push_back(node->UID()); });
  ASSERT_EQ(uids.size(), 10u);
  for (size_t i = 0; i < uids.size(); ++i) {
    EXPECT_EQ(uids[i], i + 1);
  }
}

//---------------------------------------------------------------- default ports

TEST_F(XmlParsing, InjectsDefaultPortValues_WhenPortsAbsentFromXml) {
  factory.registerNodeType<DefaultsNode>("DefaultsNode");
  auto tree = factory.createTreeFromText(mainTree(R"(<DefaultsNode name="d"/>)"));
  auto* node = canopy_test::findNode<DefaultsNode>(tree, "d");
  ASSERT_NE(node, nullptr);
  const auto& in = cfg(node).input_ports;
  const auto& out = cfg(node).output_ports;
  ASSERT_EQ(in.count("number"), 1u);
  EXPECT_EQ(in.at("number"), "42");
  EXPECT_EQ(in.at("text"), "hello");
  ASSERT_EQ(in.count("both"), 1u);
  EXPECT_EQ(in.at("both"), "5");
  EXPECT_EQ(out.count("both"), 0u);  // not a pointer: input side only
  ASSERT_EQ(out.count("result"), 1u);
  EXPECT_EQ(out.at("result"), "{result}");
  EXPECT_EQ(in.count("result"), 0u);
  EXPECT_EQ(in.count("plain"), 0u);
  // Entries for default pointers are not pre-created.
  EXPECT_EQ(tree.rootBlackboard()->getEntry("result"), nullptr);

  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(node->number, 42);
  EXPECT_EQ(node->text, "hello");
  EXPECT_EQ(tree.rootBlackboard()->get<int>("result"), 43);
}

TEST_F(XmlParsing, PrefersXmlValue_OverDefaultPortValue) {
  factory.registerNodeType<DefaultsNode>("DefaultsNode");
  auto tree = factory.createTreeFromText(
      mainTree(R"(<DefaultsNode name="d" number="7" text="{t}" result="{other}"/>)"));
  tree.rootBlackboard()->set("t", std::string("from bb"));
  auto* node = canopy_test::findNode<DefaultsNode>(tree, "d");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(cfg(node).input_ports.at("number"), "7");
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(node->number, 7);
  EXPECT_EQ(node->text, "from bb");
  EXPECT_EQ(tree.rootBlackboard()->get<int>("other"), 8);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("result"), nullptr);
}

TEST_F(XmlParsing, CreatesTypedEntry_WhenPortPointsToNewKey) {
  factory.registerNodeType<DefaultsNode>("DefaultsNode");
  auto tree = factory.createTreeFromText(mainTree(R"(<DefaultsNode number="{n}"/>)"));
  const BT::TypeInfo* info = tree.rootBlackboard()->entryInfo("n");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->type(), std::type_index(typeid(int)));
  EXPECT_TRUE(tree.rootBlackboard()->getEntry("n")->value.empty());
}

}  // namespace

// tinyxml2, 4.x's reader, took a raw '<' and a bare '&' inside attribute
// values, and attributes with no space between them; trees written for 4.x
// use them in scripts. Expat refused them ("not well-formed").
TEST_F(XmlParsing, ReadsAttributeValuesAsTinyxml2Did) {
  auto tree = factory.createTreeFromText(R"(<root BTCPP_format="4">
  <!-- a comment with < and & is left alone -->
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="a := 1; b := 2; t := 'x&y &amp; &#65;&#x42; &unknown;'"/>
      <ScriptCondition code="a < b && b > a"/>
      <Script code="n := 0" _while="a < 10"/>
      <Script code="s := 'tight'"_skipIf="a > 5"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<std::string>("t"), "x&y & AB &unknown;");  // references decoded, others kept
  EXPECT_EQ(bb->get<std::string>("s"), "tight");
  EXPECT_EQ(bb->get<int>("n"), 0);
}

TEST_F(XmlParsing, StillRefusesMalformedDocuments_NamingTheirRealError) {
  const std::string what = canopy_test::messageOf<BT::RuntimeError>([&] {
    (void)factory.createTreeFromText(
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Script code=\"a < b\"/>\n"
        "<Sequence>\n</BehaviorTree>\n</root>");
  });
  EXPECT_NE(what.find("Error parsing the XML"), std::string::npos) << what;
  // The unclosed <Sequence>, not the raw '<' that is accepted now.
  EXPECT_NE(what.find(":5:"), std::string::npos) << what;
  EXPECT_NE(what.find("mismatched tag"), std::string::npos) << what;
}

TEST_F(XmlParsing, IgnoresRosPkgWithAWarning_WhenTheIncludePathIsAbsolute) {
  // 05 §2: the absolute path is used and a warning printed (it was silent).
  const auto file = std::filesystem::temp_directory_path() /
                    ("canopy_ros_pkg_" + std::to_string(::getpid()) + ".xml");
  {
    std::ofstream out(file);
    out << R"(<root BTCPP_format="4"><BehaviorTree ID="Inner"><AlwaysSuccess/></BehaviorTree></root>)";
  }
  ::testing::internal::CaptureStdout();
  factory.registerBehaviorTreeFromText("<root BTCPP_format=\"4\">\n<include ros_pkg=\"pkg\" path=\"" +
                                       file.string() + "\"/>\n</root>");
  const std::string printed = ::testing::internal::GetCapturedStdout();
  std::filesystem::remove(file);
  EXPECT_NE(printed.find("Warning: (xml text):2: <include> has an absolute path: its ros_pkg "
                         "attribute is ignored"),
            std::string::npos)
      << printed;
  EXPECT_EQ(factory.createTree("Inner").tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

// More of what tinyxml2 took and hand-written 4.x files use: "--" inside a
// comment (separator lines) and a comment closed by "--->", whitespace
// before the XML declaration, a bare '&' in element text, and bytes that are
// not UTF-8 (a Latin-1 file, declared or not).
TEST_F(XmlParsing, ReadsCommentsDeclarationsAndTextAsTinyxml2Did) {
  auto tree = factory.createTreeFromText(
      "\n  <?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<root BTCPP_format=\"4\">\n"
      "<!-- ---------- main tree ---------- -->\n"
      "<BehaviorTree ID=\"Main\">\n"
      "  <Sequence>\n"
      "    <!-- disabled: <Script code=\"x := 1\"/> --->\n"
      "    <Script code=\"y := 2\"/>\n"
      "  </Sequence>\n"
      "</BehaviorTree>\n"
      "<TreeNodesModel><Action ID=\"Say\">"
      "<input_port name=\"text\">text & speech</input_port></Action></TreeNodesModel>\n"
      "</root>");
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("y"), 2);
  EXPECT_EQ(tree.rootBlackboard()->getEntry("x"), nullptr);  // it was in a comment
}

TEST_F(XmlParsing, ReadsLatin1Bytes_DeclaredOrNot) {
  for (const std::string& declaration :
       {std::string("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"), std::string()}) {
    SCOPED_TRACE(declaration);
    auto tree = factory.createTreeFromText(
        declaration +
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">"
        "<Script name=\"K\xfc" "che\" code=\"t := 'caf\xe9'\"/></BehaviorTree></root>");
    EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
    EXPECT_EQ(tree.rootNode()->name(), "K\xc3\xbc" "che");  // read as Latin-1, kept as UTF-8
    EXPECT_EQ(tree.rootBlackboard()->get<std::string>("t"), "caf\xc3\xa9");
  }
  // UTF-8 text is untouched around a stray byte.
  auto tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">"
      "<Script code=\"t := '\xc3\xa9\xff'\"/></BehaviorTree></root>");
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("t"), "\xc3\xa9\xc3\xbf");
}

// Two more things tinyxml2 (4.10's reader) took: "]]>" in element text, and
// a Latin-1 byte inside a CDATA section (outside one it was already read as
// Latin-1). Both documents were refused.
TEST_F(XmlParsing, ReadsCdataEndInTextAndLatin1InCdataAsTinyxml2Did) {
  for (const char* description : {"a ]]> b",
                                  "<![CDATA[ K\xfc"
                                  "che ]]>",
                                  "<![CDATA[ x ]]> and ]]> y"}) {
    SCOPED_TRACE(description);
    auto tree = factory.createTreeFromText(
        std::string("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">"
                    "<Script code=\"t := 'caf\xe9'\"/></BehaviorTree>\n"
                    "<TreeNodesModel><Action ID=\"Say\"><input_port name=\"text\">") +
        description + "</input_port></Action></TreeNodesModel></root>");
    EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
    EXPECT_EQ(tree.rootBlackboard()->get<std::string>("t"), "caf\xc3\xa9");
  }
  // Lines are kept: an error after them is reported on its own line.
  const std::string what = canopy_test::messageOf<BT::RuntimeError>([&] {
    (void)factory.createTreeFromText(
        "<root BTCPP_format=\"4\">\n<!-- ]]> -->\n<TreeNodesModel><Action ID=\"Say\">"
        "<input_port name=\"t\">x ]]> <![CDATA[\xe9\n]]></input_port></Action>"
        "</TreeNodesModel>\n<BehaviorTree ID=\"Main\">\n<Nope/></BehaviorTree></root>");
  });
  EXPECT_NE(what.find("(xml text):6:"), std::string::npos) << what;
}

// A document declaring ISO-8859-1 that needs the tinyxml2 rewrite (a bare
// "&&") is read in its encoding there too: "\xc3\xa9" is two characters,
// as Expat reads it without the rewrite, not the UTF-8 "é".
TEST_F(XmlParsing, TheRewriteOfADeclaredLatin1DocumentReadsEveryByteAsLatin1) {
  for (const char* script : {"t := '\xc3\xa9'", "t := '\xc3\xa9'; u := true && true"}) {
    SCOPED_TRACE(script);
    auto tree = factory.createTreeFromText(
        std::string(
            "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
            "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Script code=\"") +
        script + "\"/></BehaviorTree></root>");
    EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
    EXPECT_EQ(tree.rootBlackboard()->get<std::string>("t"), "\xc3\x83\xc2\xa9");  // "Ã©"
  }
}

// Encodings Expat does not know: 4.10 ignored the declaration.
TEST_F(XmlParsing, AnEncodingExpatDoesNotKnow_ReadsAnAsciiText_AndRefusesAnyOther) {
  const std::string body =
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">"
      "<Script code=\"t := 'TEXT'\" _skipIf=\"false && false\"/></BehaviorTree></root>";
  const auto with = [&](const std::string& encoding, const std::string& text) {
    std::string xml = "<?xml version=\"1.0\" encoding=\"" + encoding + "\"?>\n" + body;
    xml.replace(xml.find("TEXT"), 4, text);
    return xml;
  };
  // All ASCII (the bare && too): the same text in any of them. It was
  // refused ("unknown encoding").
  for (const char* encoding : {"windows-1252", "KOI8-R", "latin1"}) {
    auto tree = factory.createTreeFromText(with(encoding, "plain"));
    EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS) << encoding;
    EXPECT_EQ(tree.rootBlackboard()->get<std::string>("t"), "plain");
  }
  // "utf8" is UTF-8 misspelt: read as UTF-8.
  auto utf8 = factory.createTreeFromText(with("utf8", "\xc3\xbc"));
  EXPECT_EQ(utf8.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(utf8.rootBlackboard()->get<std::string>("t"), "\xc3\xbc");
  // A byte those encodings give another meaning: refused, not read as
  // Latin-1 (the euro sign of windows-1252 became a control character).
  const std::string what = canopy_test::messageOf<BT::RuntimeError>(
      [&] { (void)factory.createTreeFromText(with("windows-1252", "\x80")); });
  EXPECT_NE(what.find("(xml text):1:"), std::string::npos) << what;
  EXPECT_NE(what.find("the document declares the encoding 'windows-1252'"), std::string::npos)
      << what;
}

TEST_F(XmlParsing, DocumentsDeclaringEntitiesOrInUtf16AreNotRewritten) {
  // The 4.x-compatible rewrite knows no DTD: with a bare && elsewhere, a
  // declared entity's reference was made literal text, and an entity's
  // nodes were dropped. Expat's error stands instead.
  const std::string entities =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE root [<!ENTITY who \"world\">]>\n"
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Sequence>\n"
      "<Script code=\"t := 'hello &who;'\"/>\n<Script code=\"u := true && true\"/>\n"
      "</Sequence></BehaviorTree></root>";
  const std::string what =
      canopy_test::messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromText(entities); });
  EXPECT_NE(what.find("(xml text):5:"), std::string::npos) << what;
  // Without the bare &&, the entity is expanded.
  std::string valid = entities;
  valid.replace(valid.find("true && true"), 12, "true");
  auto tree = factory.createTreeFromText(valid);
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("t"), "hello world");
  // UTF-16: the rewrite read its bytes as 8-bit text and reported line 1.
  const std::string ascii =
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n\n\n"
      "<Script code=\"u := true && true\"/>\n</Sequence></BehaviorTree></root>";
  std::string utf16 = "\xFF\xFE";
  for (char c : ascii) {
    utf16 += c;
    utf16 += '\0';
  }
  const std::string wide =
      canopy_test::messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromText(utf16); });
  EXPECT_NE(wide.find("(xml text):6:"), std::string::npos) << wide;
}

// In UTF-16 a 0x0A byte is often half of a character (上 is U+4E0A): the
// element lines were counted from those bytes, one line too far for each.
TEST_F(XmlParsing, Utf16LinesAreNotCountedFromTheBytesOfCharacters) {
  const std::u16string text =
      u"<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n<root BTCPP_format=\"4\">\n"
      u"<!-- \u4E0A\u4E0A\u4E0A\u4E0A \u010A -->\n<BehaviorTree "
      u"ID=\"Main\">\n<Sequence>\n"
      u"<Nope/>\n</Sequence></BehaviorTree></root>\n";
  for (const bool little_endian : {true, false}) {
    std::string bytes = little_endian ? "\xFF\xFE" : "\xFE\xFF";
    for (const char16_t c : text) {
      const char low = static_cast<char>(c & 0xFF);
      const char high = static_cast<char>(c >> 8);
      bytes += little_endian ? low : high;
      bytes += little_endian ? high : low;
    }
    const std::string what = canopy_test::messageOf<BT::RuntimeError>(
        [&] { (void)factory.createTreeFromText(bytes); });
    EXPECT_NE(what.find("(xml text):6: Node not recognized: Nope"), std::string::npos)
        << (little_endian ? "LE: " : "BE: ") << what;
  }
}

// A named pipe nobody writes to blocked the load for ever; an include names
// a file of trees, and anything else is refused at the include's line.
TEST_F(XmlParsing, IncludeOfANamedPipeIsRefusedWithoutBlocking) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("canopy_fifo_include_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto fifo = dir / "pipe.xml";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto main_file = dir / "main.xml";
  std::ofstream(main_file)
      << "<root BTCPP_format=\"4\">\n\n  <include path=\"pipe.xml\"/>\n"
         "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n"
         "</root>\n";
  const std::string what = canopy_test::messageOf<BT::RuntimeError>(
      [&] { (void)factory.createTreeFromFile(main_file); });
  EXPECT_NE(what.find(main_file.string() + ":3:"), std::string::npos) << what;
  EXPECT_NE(what.find("it is not a regular file"), std::string::npos) << what;
  std::filesystem::remove_all(dir);
}

TEST_F(XmlParsing, LenientReadingKeepsLineNumbers) {
  // The comment and the blank line before the declaration are rewritten:
  // the error is still reported on its own line (7).
  const std::string what = canopy_test::messageOf<BT::RuntimeError>([&] {
    (void)factory.createTreeFromText(
        "\n<?xml version=\"1.0\"?>\n<root BTCPP_format=\"4\">\n<!-- a -- b\n c -->\n"
        "<BehaviorTree ID=\"M\">\n<Nope/>\n</BehaviorTree>\n</root>");
  });
  EXPECT_NE(what.find(":7:"), std::string::npos) << what;
  EXPECT_NE(what.find("Nope"), std::string::npos) << what;
}
