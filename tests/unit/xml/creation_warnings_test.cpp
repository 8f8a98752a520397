// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Creation warnings of XML documents (problems 4.x reports only at tick time)
// and strict validation (spec 05).
#include <gtest/gtest.h>

#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"
#include "xml_errors_fixture.h"

namespace {

using canopy_test::has;
using canopy_test::mainTree;
using canopy_test::messageOf;
using canopy_test::NeedsInput;
using canopy_test::startsWith;
using canopy_test::XmlErrors;

// In mainTree(body) the body starts on line 3.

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
            "SetBlackboardWithAnEmptyOutputKey",
            "<Sequence>\n<SetBlackboard value=\"1\" output_key=\"\"/>\n</Sequence>", 4},
        WarningCase{"SetBlackboardWritingToTheRootsEmptyKey",
                    "<SetBlackboard value=\"1\" output_key=\"@\"/>", 3},
        WarningCase{"MisspeltSkipIf", "<AlwaysSuccess _skipif=\"true\"/>", 3},
        WarningCase{"PreconditionElseThatIsNoStatus",
                    "<Sequence>\n<Precondition if=\"false\" else=\"BOGUS\">\n"
                    "<AlwaysSuccess/>\n</Precondition>\n</Sequence>",
                    4},
        WarningCase{"PreconditionElseIdle",
                    "<Precondition if=\"false\" else=\"IDLE\">\n<AlwaysSuccess/>\n"
                    "</Precondition>",
                    3},
        WarningCase{"LoopIfEmptyThatIsNoStatus",
                    "<LoopInt queue=\"1;2\" if_empty=\"DONE\">\n<AlwaysSuccess/>\n"
                    "</LoopInt>",
                    3},
        WarningCase{
            "Switch2WithTwoChildren",
            "<Switch2 variable=\"1\" case_1=\"1\" case_2=\"2\">\n<AlwaysSuccess/>\n"
            "<AlwaysSuccess/>\n</Switch2>",
            3}),
    [](const ::testing::TestParamInfo<WarningCase>& info) { return info.param.label; });

// A near miss names the condition meant; the writers' metadata and a
// program's own underscore attributes are no typo.
TEST_F(XmlErrors, MisspeltConditionWarning_NamesTheConditionAndSparesOtherAttributes) {
  (void)factory.createTreeFromText(mainTree("<AlwaysSuccess _onsuccess=\"x := 1\"/>"));
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings()[0].message,
                  "the attribute [_onsuccess] is no pre- or post-condition and is ignored; "
                  "did you mean '_onSuccess'?"))
      << factory.creationWarnings()[0].message;
  (void)factory.createTreeFromText(
      mainTree("<AlwaysSuccess _uid=\"1\" _fullpath=\"x\" _my_tool_tag=\"7\" _pose=\"1\" "
               "_port=\"2\" _file=\"3\" _successful=\"4\" _description=\"5\"/>"));
  EXPECT_TRUE(factory.creationWarnings().empty()) << factory.creationWarnings()[0].message;
  (void)factory.createTreeFromText(mainTree("<AlwaysSuccess _sucessIf=\"true\"/>"));
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings()[0].message, "did you mean '_successIf'?"))
      << factory.creationWarnings()[0].message;
  (void)factory.createTreeFromText(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "<BehaviorTree ID=\"Main\"><SubTree ID=\"Sub\" _autoRemap=\"true\"/></BehaviorTree>\n"
      "<BehaviorTree ID=\"Sub\"><AlwaysSuccess/></BehaviorTree>\n</root>");
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings()[0].message, "did you mean '_autoremap'?"))
      << factory.creationWarnings()[0].message;
}

TEST_F(XmlErrors, RecordsRepeatWarningText_AndThrowsWhenTicked) {
  auto tree =
      factory.createTreeFromText(mainTree("<Repeat>\n<AlwaysSuccess/>\n</Repeat>"));
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings()[0].message, "num_cycles"));
  EXPECT_THROW(tree.tickWhileRunning(), BT::RuntimeError);
}

// The warning quotes the error the node throws when ticked (it quoted
// "Missing parameter [...]" for every node, which SetBlackboard and
// UnsetBlackboard never throw).
TEST_F(XmlErrors, MissingPortWarnings_QuoteTheErrorTheNodeThrows) {
  struct Case {
    const char* body;
    const char* quoted;
  };
  for (const Case& c : {Case{"<Repeat>\n<AlwaysSuccess/>\n</Repeat>", "Missing parameter [num_cycles]"},
                        Case{"<SetBlackboard value=\"1\"/>", "missing port [output_key]"},
                        Case{"<SetBlackboard output_key=\"k\"/>", "missing port [value]"},
                        Case{"<UnsetBlackboard/>", "missing input port [key]"}}) {
    auto tree = factory.createTreeFromText(mainTree(c.body));
    ASSERT_EQ(factory.creationWarnings().size(), 1u) << c.body;
    const std::string& warning = factory.creationWarnings()[0].message;
    EXPECT_TRUE(has(warning, std::string("it throws \"") + c.quoted + "\" when it is ticked"))
        << warning;
    const std::string msg = messageOf<BT::RuntimeError>([&] { tree.tickWhileRunning(); });
    EXPECT_TRUE(has(msg, c.quoted)) << msg;
  }
}

TEST_F(XmlErrors, WarnsOfSetBlackboardsEmptyKey_AndTheBlackboardRefusesItWhenTicked) {
  auto tree = factory.createTreeFromText(
      mainTree("<SetBlackboard name=\"w\" value=\"1\" output_key=\"\"/>"));
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings()[0].message,
                  "<SetBlackboard> has output_key=\"\": a blackboard entry needs a name"))
      << factory.creationWarnings()[0].message;
  const std::string msg = messageOf<BT::RuntimeError>([&] { tree.tickWhileRunning(); });
  EXPECT_TRUE(has(msg, "node 'w'")) << msg;
  EXPECT_TRUE(has(msg, "Blackboard: the key [] is empty")) << msg;
  EXPECT_TRUE(tree.rootBlackboard()->getKeys().empty());
}

// "{@}" points at the root blackboard's entry "": an output port given it
// would create that entry when the tree is built, so the build stops there.
TEST_F(XmlErrors, RefusesAnOutputPortPointingAtTheRootsEmptyKey_WithItsLine) {
  const std::string msg = messageOf<BT::LogicError>(create(
      mainTree("<Sequence>\n<SetBlackboard value=\"1\" output_key=\"{@}\"/>\n</Sequence>")));
  EXPECT_TRUE(startsWith(msg, "(xml text):4:")) << msg;
  EXPECT_TRUE(has(msg, "Blackboard: the key [@] is empty")) << msg;
  EXPECT_TRUE(has(msg, "node 'SetBlackboard::2'")) << msg;
}

// The text of the warning, then what it warns of: the tick throws, the
// message naming the value. Every status a node may return, and a pointer
// ({x}, or `=` for the entry of the port's name), are no problem.
TEST_F(XmlErrors, StatusLiteralWarnings_SayWhatTheTickThrows) {
  BT::Tree tree = factory.createTreeFromText(mainTree(
      "<Precondition if=\"true\" else=\"Failure\"><AlwaysSuccess/></Precondition>"));
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings().front().message,
                  "<Precondition> has else=\"Failure\", which is not SUCCESS, FAILURE, "
                  "RUNNING or SKIPPED: it throws when it is ticked"))
      << factory.creationWarnings().front().message;
  EXPECT_TRUE(has(messageOf<BT::RuntimeError>([&] { tree.tickOnce(); }),
                  "Cannot convert this to NodeStatus: Failure"));

  (void)factory.createTreeFromText(mainTree(
      "<Precondition if=\"false\" else=\"IDLE\"><AlwaysSuccess/></Precondition>"));
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings().front().message,
                  "else=\"IDLE\", which is not SUCCESS, FAILURE, RUNNING or SKIPPED: it "
                  "throws when its condition is false"));

  tree = factory.createTreeFromText(mainTree(
      "<LoopString queue=\"a\" if_empty=\"DONE\"><AlwaysSuccess/></LoopString>"));
  ASSERT_EQ(factory.creationWarnings().size(), 1u);
  EXPECT_TRUE(has(factory.creationWarnings().front().message,
                  "<LoopString> has if_empty=\"DONE\", which is not SUCCESS, FAILURE, "
                  "RUNNING or SKIPPED: it throws when nothing is left to pop"));
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::RUNNING);  // "a" popped
  EXPECT_TRUE(has(messageOf<BT::RuntimeError>([&] { tree.tickOnce(); }),
                  "Cannot convert this to NodeStatus: DONE"));

  for (const std::string value :
       {"SUCCESS", "FAILURE", "RUNNING", "SKIPPED", "{status}", "="}) {
    (void)factory.createTreeFromText(mainTree("<Precondition if=\"false\" else=\"" +
                                              value +
                                              "\"><AlwaysSuccess/></Precondition>"));
    EXPECT_TRUE(factory.creationWarnings().empty()) << value;
    (void)factory.createTreeFromText(mainTree("<LoopDouble queue=\"1\" if_empty=\"" +
                                              value +
                                              "\"><AlwaysSuccess/></LoopDouble>"));
    EXPECT_TRUE(factory.creationWarnings().empty()) << value;
  }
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

}  // namespace
