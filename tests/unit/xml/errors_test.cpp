// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Creation-time errors of XML documents (spec 05 §1, §4, §5, §6, §7, §8): the
// exception class, the 4.x message and Canopy's location
// "<file>:<line>: <message> (in tree 'T', node 'N')[; did you mean 'X'?]".
// Also the creation warnings (problems 4.x reports only at tick time) and
// strict validation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <typeinfo>
#include <unordered_map>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "test_nodes.h"

namespace {

namespace fs = std::filesystem;
using canopy_test::mainTree;

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::path(::testing::TempDir()) /
            ("canopy_errors_" + std::string(info->test_suite_name()) + "_" +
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

 private:
  fs::path path_;
};

/// The what() of the exception of class E thrown by `f`; records a failure
/// when nothing or something else is thrown.
template <typename E>
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected " << typeid(E).name() << ", got " << typeid(e).name()
                  << ": " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected " << typeid(E).name() << ", nothing was thrown";
  return {};
}

::testing::AssertionResult has(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "[" << part << "] not found in [" << text << "]";
}

::testing::AssertionResult startsWith(const std::string& text,
                                      const std::string& prefix) {
  if (text.rfind(prefix, 0) == 0) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "[" << text << "] does not start with [" << prefix << "]";
}

class TypedPorts : public BT::SyncActionNode {
 public:
  TypedPorts(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("target"), BT::InputPort<double>("speed"),
            BT::InputPort<std::string>("label")};
  }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class IntOut : public BT::SyncActionNode {
 public:
  IntOut(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::OutputPort<int>("out")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class DoubleIn : public BT::SyncActionNode {
 public:
  DoubleIn(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<double>("in")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class StringOut : public BT::SyncActionNode {
 public:
  StringOut(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::OutputPort<std::string>("out")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class IntIn : public BT::SyncActionNode {
 public:
  IntIn(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("in")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

/// Declares a required input without default and records getInput's result.
class NeedsInput : public BT::SyncActionNode {
 public:
  NeedsInput(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("needed")}; }
  BT::NodeStatus tick() override {
    auto res = getInput<int>("needed");
    error = res ? std::string() : res.error();
    return res ? BT::NodeStatus::SUCCESS : BT::NodeStatus::FAILURE;
  }
  std::string error;
};

class XmlErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<TypedPorts>("TypedPorts");
    factory.registerNodeType<IntOut>("IntOut");
    factory.registerNodeType<DoubleIn>("DoubleIn");
    factory.registerNodeType<StringOut>("StringOut");
    factory.registerNodeType<IntIn>("IntIn");
    factory.registerNodeType<NeedsInput>("NeedsInput");
  }
  std::function<void()> create(const std::string& xml) {
    return [this, xml] { (void)factory.createTreeFromText(xml); };
  }
  BT::BehaviorTreeFactory factory;
};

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

//---------------------------------------------------------------- subtrees

TEST_F(XmlErrors, ThrowsStdRuntimeError_WhenSubTreeIdUnknown) {
  const std::string msg = messageOf<std::runtime_error>(
      create(mainTree("<Sequence>\n<SubTree ID=\"Missing\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "Can't find a tree with name: Missing"));
  EXPECT_TRUE(has(msg, "node 'Missing::2'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreeIncludesItselfDirectly) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<SubTree ID=\"Main\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg,
                  "Recursive behavior tree cycle detected: tree 'Main' references itself "
                  "(directly or indirectly)"));
  EXPECT_TRUE(has(msg, "node 'Main::2'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreesFormCycle) {
  const std::string msg = messageOf<BT::RuntimeError>(create(
      mainTree("<SubTree ID=\"A\"/>",
               "<BehaviorTree ID=\"A\">\n<SubTree ID=\"B\"/>\n</BehaviorTree>\n"
               "<BehaviorTree ID=\"B\">\n<SubTree ID=\"A\"/>\n</BehaviorTree>\n")));
  EXPECT_TRUE(
      has(msg, "Recursive behavior tree cycle detected: tree 'A' references itself"));
  EXPECT_TRUE(startsWith(msg, "(xml text):9:"));
  EXPECT_TRUE(has(msg, "in tree 'B'"));
}

TEST_F(XmlErrors, AcceptsTreesSharingIdPrefix) {
  auto tree = factory.createTreeFromText(
      mainTree("<SubTree ID=\"Main2\"/>",
               "<BehaviorTree ID=\"Main2\"><SubTree ID=\"Main22\"/></BehaviorTree>\n"
               "<BehaviorTree ID=\"Main22\"><AlwaysSuccess/></BehaviorTree>\n"));
  EXPECT_EQ(tree.subtrees.size(), 3u);
}

TEST_F(XmlErrors, AcceptsSameSubtreeTwiceInSequence) {
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><SubTree ID=\"S\"/><SubTree ID=\"S\"/></Sequence>",
               "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>\n"));
  EXPECT_EQ(tree.subtrees.size(), 3u);
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTwoSubTreesShareName) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create(mainTree("<Sequence>\n<SubTree ID=\"S\" name=\"same\"/>\n<SubTree ID=\"S\" "
                      "name=\"same\"/>\n</Sequence>",
                      "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>\n")));
  EXPECT_TRUE(has(msg, "Duplicate SubTree path detected: 'same'"));
  EXPECT_TRUE(has(msg, "node 'same'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):5:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenTwoTreesShareIdInOneDocument) {
  const std::string msg = messageOf<BT::RuntimeError>(
      create("<root BTCPP_format=\"4\" main_tree_to_execute=\"Dup\">\n"
             "<BehaviorTree ID=\"Dup\"><AlwaysSuccess/></BehaviorTree>\n"
             "<BehaviorTree ID=\"Dup\"><AlwaysFailure/></BehaviorTree>\n</root>\n"));
  EXPECT_TRUE(has(msg, "Dup"));
  EXPECT_TRUE(startsWith(msg, "(xml text):3:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenIncludeRedefinesTreeOfIncludingDocument) {
  TempDir dir;
  dir.write("inc.xml",
            "<root BTCPP_format=\"4\">\n<BehaviorTree "
            "ID=\"Dup\"><AlwaysFailure/></BehaviorTree>\n"
            "</root>\n");
  auto main_file =
      dir.write("main.xml",
                "<root BTCPP_format=\"4\" main_tree_to_execute=\"Dup\">\n<include "
                "path=\"inc.xml\"/>\n"
                "<BehaviorTree ID=\"Dup\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "Dup"));
  EXPECT_TRUE(has(msg, ".xml:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenIncludeCycle) {
  TempDir dir;
  dir.write("b.xml",
            "<root BTCPP_format=\"4\">\n<include path=\"a.xml\"/>\n"
            "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const fs::path a = dir.write("a.xml",
                               "<root BTCPP_format=\"4\">\n<include path=\"b.xml\"/>\n"
                               "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
                               "</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(a); });
  EXPECT_TRUE(has(msg, ".xml:2:"));
  EXPECT_TRUE(has(msg, "a.xml"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenFileIncludesItself) {
  TempDir dir;
  const fs::path self =
      dir.write("self.xml",
                "<root BTCPP_format=\"4\">\n<include path=\"self.xml\"/>\n"
                "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { factory.registerBehaviorTreeFromFile(self); });
  EXPECT_TRUE(has(msg, "self.xml:2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenIncludedFileMissing) {
  TempDir dir;
  const fs::path main_file =
      dir.write("main.xml",
                "<root BTCPP_format=\"4\">\n<include path=\"nowhere/missing.xml\"/>\n"
                "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
  const std::string msg = messageOf<BT::RuntimeError>(
      [&] { factory.registerBehaviorTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "missing.xml"));
  EXPECT_TRUE(startsWith(msg, main_file.string() + ":2:"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenFileMissing) {
  EXPECT_THROW(factory.registerBehaviorTreeFromFile("/definitely/not/here.xml"),
               BT::RuntimeError);
}

TEST_F(XmlErrors, NamesFileAndLine_WhenErrorInFile) {
  TempDir dir;
  const fs::path file =
      dir.write("tree.xml", mainTree("<Sequence>\n<Bogus/>\n</Sequence>"));
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(file); });
  EXPECT_TRUE(startsWith(msg, file.string() + ":4:"));
  EXPECT_TRUE(has(msg, "Node not recognized: Bogus"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, NamesIncludedFile_WhenErrorInsideInclude) {
  TempDir dir;
  const fs::path inc =
      dir.write("inc.xml",
                "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Inc\">\n<Inverter/>\n"
                "</BehaviorTree>\n</root>\n");
  const fs::path main_file = dir.write(
      "main.xml",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "<include path=\"inc.xml\"/>\n"
      "<BehaviorTree ID=\"Main\"><SubTree ID=\"Inc\"/></BehaviorTree>\n</root>\n");
  const std::string msg =
      messageOf<BT::RuntimeError>([&] { (void)factory.createTreeFromFile(main_file); });
  EXPECT_TRUE(has(msg, "inc.xml:3:"));
  EXPECT_TRUE(has(msg, "The node 'Inverter' must have exactly 1 child"));
  EXPECT_TRUE(has(msg, "in tree 'Inc'"));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenModelPortMandatoryAndNotRemapped) {
  const std::string msg = messageOf<BT::RuntimeError>(create(
      mainTree("<Sequence>\n<SubTree ID=\"Sub\"/>\n</Sequence>",
               "<BehaviorTree ID=\"Sub\"><AlwaysSuccess/></BehaviorTree>\n"
               "<TreeNodesModel><SubTree ID=\"Sub\"><input_port name=\"goal\"/></SubTree>"
               "</TreeNodesModel>\n")));
  EXPECT_TRUE(
      has(msg,
          "In the <TreeNodesModel> the <Subtree ID=\"Sub\"> is defining a mandatory port "
          "called [goal], but you are not remapping it"));
  EXPECT_TRUE(has(msg, "node 'Sub::2'"));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:"));
  EXPECT_TRUE(has(msg, "in tree 'Main'"));
}

TEST_F(XmlErrors, AcceptsUnremappedModelPort_WhenAutoremapOrRemapped) {
  const std::string extra =
      "<BehaviorTree ID=\"Sub\"><AlwaysSuccess/></BehaviorTree>\n"
      "<TreeNodesModel><SubTree ID=\"Sub\"><input_port name=\"goal\"/></SubTree>"
      "</TreeNodesModel>\n";
  EXPECT_NO_THROW((void)factory.createTreeFromText(
      mainTree("<SubTree ID=\"Sub\" _autoremap=\"true\"/>", extra)));
  EXPECT_NO_THROW((void)factory.createTreeFromText(
      mainTree("<SubTree ID=\"Sub\" goal=\"{g}\"/>", extra)));
}

TEST_F(XmlErrors, ThrowsRuntimeError_WhenSubTreeModelHasNoIdOrPortName) {
  const std::string no_id = messageOf<BT::RuntimeError>(create(
      mainTree("<AlwaysSuccess/>", "<TreeNodesModel>\n<SubTree/>\n</TreeNodesModel>\n")));
  EXPECT_TRUE(
      has(no_id, "Missing attribute 'ID' in SubTree element within TreeNodesModel"));
  const std::string no_name = messageOf<BT::RuntimeError>(
      create(mainTree("<AlwaysSuccess/>",
                      "<TreeNodesModel>\n<SubTree "
                      "ID=\"S\"><input_port/></SubTree>\n</TreeNodesModel>\n")));
  EXPECT_TRUE(has(no_name, "Missing attribute [name] in port (SubTree model)"));
}

//---------------------------------------------------------------- instance names

TEST_F(XmlErrors, ThrowsRuntimeError_WhenInstanceNameHasControlCharacter) {
  const std::string msg = messageOf<BT::RuntimeError>(create(
      mainTree("<Sequence>\n<AlwaysSuccess name=\"bad&#x7F;name\"/>\n</Sequence>")));
  EXPECT_TRUE(has(msg, "contains invalid control character"));
  EXPECT_TRUE(has(msg, ":4:"));
}

//---------------------------------------------------------------- warnings and strict
//mode

struct WarningCase {
  const char* label;
  std::string body;
  int line;
};

class XmlCreationWarnings : public XmlErrors,
                            public ::testing::WithParamInterface<WarningCase> {};

TEST_P(XmlCreationWarnings, RecordsLocatedWarning_WhenNotStrict) {
  const WarningCase& c = GetParam();
  BT::Tree tree;
  ASSERT_NO_THROW(tree = factory.createTreeFromText(mainTree(c.body)));
  const auto& warnings = factory.creationWarnings();
  ASSERT_FALSE(warnings.empty()) << c.label;
  EXPECT_TRUE(
      startsWith(warnings.front().message, "(xml text):" + std::to_string(c.line) + ":"))
      << c.label;
  EXPECT_TRUE(has(warnings.front().message, "in tree 'Main'")) << c.label;
  EXPECT_TRUE(has(warnings.front().message, "node '")) << c.label;
}

TEST_P(XmlCreationWarnings, ThrowsRuntimeError_WhenStrict) {
  const WarningCase& c = GetParam();
  factory.setStrictValidation(true);
  EXPECT_TRUE(factory.strictValidation());
  const std::string msg = messageOf<BT::RuntimeError>(create(mainTree(c.body)));
  EXPECT_TRUE(startsWith(msg, "(xml text):" + std::to_string(c.line) + ":")) << c.label;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, XmlCreationWarnings,
    ::testing::Values(
        WarningCase{"RepeatWithoutNumCycles",
                    "<Sequence>\n<Repeat>\n<AlwaysSuccess/>\n</Repeat>\n</Sequence>", 4},
        WarningCase{"ParallelSuccessCountAboveChildren",
                    "<Parallel success_count=\"5\">\n<AlwaysSuccess/>\n<AlwaysSuccess/>\n"
                    "<AlwaysSuccess/>\n</Parallel>",
                    3},
        WarningCase{"ParallelFailureCountAboveChildren",
                    "<Parallel failure_count=\"4\">\n<AlwaysSuccess/>\n<AlwaysSuccess/>\n"
                    "</Parallel>",
                    3},
        WarningCase{
            "IfThenElseWithOneChild",
            "<Sequence>\n<IfThenElse>\n<AlwaysSuccess/>\n</IfThenElse>\n</Sequence>", 4},
        WarningCase{"IfThenElseWithFourChildren",
                    "<IfThenElse>\n<AlwaysSuccess/>\n<AlwaysSuccess/>\n<AlwaysSuccess/>\n"
                    "<AlwaysSuccess/>\n</IfThenElse>",
                    3},
        WarningCase{
            "Switch2WithTwoChildren",
            "<Switch2 variable=\"1\" case_1=\"1\" case_2=\"2\">\n<AlwaysSuccess/>\n"
            "<AlwaysSuccess/>\n</Switch2>",
            3}),
    [](const ::testing::TestParamInfo<WarningCase>& info) { return info.param.label; });

TEST_F(XmlErrors, RecordsRepeatWarningText_AndThrowsWhenTicked) {
  auto tree =
      factory.createTreeFromText(mainTree("<Repeat>\n<AlwaysSuccess/>\n</Repeat>"));
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings()[0].message, "num_cycles"));
  EXPECT_THROW(tree.tickWhileRunning(), BT::RuntimeError);
}

TEST_F(XmlErrors, RecordsNoWarning_WhenTreeIsConsistent) {
  auto tree = factory.createTreeFromText(mainTree(
      "<Sequence>\n<Repeat num_cycles=\"2\"><AlwaysSuccess/></Repeat>\n"
      "<Parallel success_count=\"-1\"><AlwaysSuccess/><AlwaysSuccess/></Parallel>\n"
      "<IfThenElse><AlwaysSuccess/><AlwaysSuccess/></IfThenElse>\n"
      "<Switch2 variable=\"1\" case_1=\"1\" case_2=\"2\"><AlwaysSuccess/><AlwaysSuccess/>"
      "<AlwaysSuccess/></Switch2>\n</Sequence>"));
  EXPECT_TRUE(factory.creationWarnings().empty());
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

TEST_F(XmlErrors, ClearsWarnings_OnNextCreateTree) {
  (void)factory.createTreeFromText(mainTree("<Repeat>\n<AlwaysSuccess/>\n</Repeat>"));
  ASSERT_FALSE(factory.creationWarnings().empty());
  (void)factory.createTreeFromText(mainTree("<AlwaysSuccess/>"));
  EXPECT_TRUE(factory.creationWarnings().empty());
}

TEST_F(XmlErrors, NeitherErrorNorWarning_WhenUserInputLeftOut) {
  factory.setStrictValidation(true);
  BT::Tree tree;
  ASSERT_NO_THROW(tree =
                      factory.createTreeFromText(mainTree("<NeedsInput name=\"n\"/>")));
  EXPECT_TRUE(factory.creationWarnings().empty());
  auto* node = canopy_test::findNode<NeedsInput>(tree, "n");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::FAILURE);
  EXPECT_TRUE(has(node->error, "nor the manifest or the XML contain the key: [needed]"));
}

TEST_F(XmlErrors, NeitherErrorNorWarning_WhenInputPointsToUnwrittenEntry) {
  factory.setStrictValidation(true);
  BT::Tree tree;
  ASSERT_NO_THROW(tree = factory.createTreeFromText(
                      mainTree("<NeedsInput name=\"n\" needed=\"{nobody}\"/>")));
  EXPECT_TRUE(factory.creationWarnings().empty());
  auto* node = canopy_test::findNode<NeedsInput>(tree, "n");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::FAILURE);
  EXPECT_TRUE(has(node->error, "[nobody]"));
}

TEST_F(XmlErrors, CreatesTree_WhenWhileDoElseHasWrongChildCount) {
  EXPECT_NO_THROW((void)factory.createTreeFromText(
      mainTree("<WhileDoElse>\n<AlwaysSuccess/>\n</WhileDoElse>")));
  EXPECT_NO_THROW((void)factory.createTreeFromText(mainTree(
      "<WhileDoElse>\n<AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/>\n"
      "</WhileDoElse>")));
}

TEST_F(XmlErrors, NeitherErrorNorWarning_WhenScriptUsesUnknownName) {
  factory.setStrictValidation(true);
  EXPECT_NO_THROW((void)factory.createTreeFromText(
      mainTree("<Script code=\"x := unknown_name + 1\"/>")));
  EXPECT_TRUE(factory.creationWarnings().empty());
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

}  // namespace
