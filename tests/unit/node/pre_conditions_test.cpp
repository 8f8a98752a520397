// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Spec 11 §1, §3 and §5 (the attributes, the pre-conditions and the strict
// conversion of their result to bool) and spec 02 §4, §5.1 (SKIPPED,
// pre-conditions). Canopy decision tested here:
//   8  a node whose tick returns SKIPPED is left IDLE.
// Post-conditions: post_conditions_test.cpp; script nodes: script_nodes_test.cpp.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "pre_post_fixture.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::kNotBool;
using canopy_test::PrePost;
using canopy_test::SyncAction;

// ---------------------------------------------------------------------------
// §1: names and storage of the attributes.

TEST(PrePostNames, MatchSpec_WhenConvertedToText) {
  EXPECT_EQ(static_cast<int>(BT::PreCond::FAILURE_IF), 0);
  EXPECT_EQ(static_cast<int>(BT::PreCond::WHILE_TRUE), 3);
  EXPECT_EQ(static_cast<int>(BT::PostCond::ON_HALTED), 0);
  EXPECT_EQ(static_cast<int>(BT::PostCond::ALWAYS), 3);
  EXPECT_EQ(BT::toStr(BT::PreCond::FAILURE_IF), "_failureIf");
  EXPECT_EQ(BT::toStr(BT::PreCond::SUCCESS_IF), "_successIf");
  EXPECT_EQ(BT::toStr(BT::PreCond::SKIP_IF), "_skipIf");
  EXPECT_EQ(BT::toStr(BT::PreCond::WHILE_TRUE), "_while");
  EXPECT_EQ(BT::toStr(BT::PostCond::ON_HALTED), "_onHalted");
  EXPECT_EQ(BT::toStr(BT::PostCond::ON_FAILURE), "_onFailure");
  EXPECT_EQ(BT::toStr(BT::PostCond::ON_SUCCESS), "_onSuccess");
  EXPECT_EQ(BT::toStr(BT::PostCond::ALWAYS), "_post");
  EXPECT_EQ(BT::PreCondNames[2], "_skipIf");
  EXPECT_EQ(BT::PostCondNames[3], "_post");
}

TEST_F(PrePost, StoresRawScripts_WhenAttributesArePresent) {
  auto tree = build("<SyncAction name=\"a\" _skipIf=\"s == 1\" _post=\"p := 1\" _foo=\"bar\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  ASSERT_NE(a, nullptr);
  const BT::NodeConfig& config = static_cast<const BT::TreeNode&>(*a).config();
  EXPECT_EQ(config.pre_conditions.at(BT::PreCond::SKIP_IF), "s == 1");
  EXPECT_EQ(config.post_conditions.at(BT::PostCond::ALWAYS), "p := 1");
  EXPECT_EQ(config.pre_conditions.count(BT::PreCond::FAILURE_IF), 0u);
  EXPECT_EQ(config.other_attributes.count("_skipIf"), 0u);
  EXPECT_EQ(config.other_attributes.count("_post"), 0u);
  EXPECT_TRUE(static_cast<bool>(a->preConditionsScripts()[size_t(BT::PreCond::SKIP_IF)]));
  EXPECT_FALSE(static_cast<bool>(a->preConditionsScripts()[size_t(BT::PreCond::WHILE_TRUE)]));
  EXPECT_TRUE(static_cast<bool>(a->postConditionsScripts()[size_t(BT::PostCond::ALWAYS)]));
}

// ---------------------------------------------------------------------------
// §3: order of the pre-conditions; the first decisive one wins.

TEST_F(PrePost, FailureIfWins_WhenFailureSuccessAndSkipAreAllTrue) {
  auto tree = build("<SyncAction name=\"a\" _failureIf=\"true\" _successIf=\"true\" "
                    "_skipIf=\"true\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: a -> FAILURE (decided by _failureIf, tick() not called)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->ticks, 0);
}

// Each pre-condition alone (the tick tests a lone compiled one without the
// loop over the installed ones), as the root and under a Sequence, with its
// condition true and then false: the result of the rule, or the node's own.
TEST_F(PrePost, EachPreConditionAloneDecidesByItsRule_AsRootAndUnderASequence) {
  struct Rule {
    const char* attribute;
    NodeStatus when_true;   // IDLE: the node is ticked
    NodeStatus when_false;  // IDLE: the node is ticked
  };
  const Rule rules[] = {{"_failureIf", NodeStatus::FAILURE, NodeStatus::IDLE},
                        {"_successIf", NodeStatus::SUCCESS, NodeStatus::IDLE},
                        {"_skipIf", NodeStatus::SKIPPED, NodeStatus::IDLE},
                        {"_while", NodeStatus::IDLE, NodeStatus::SKIPPED}};
  for (const Rule& rule : rules) {
    for (const bool under_sequence : {false, true}) {
      SCOPED_TRACE(std::string(rule.attribute) + (under_sequence ? " under a Sequence" : " as root"));
      const std::string leaf =
          std::string("<SyncAction name=\"a\" ") + rule.attribute + "=\"c\"/>";
      auto tree = build(under_sequence ? "<Sequence>" + leaf + "</Sequence>" : leaf);
      auto* a = findNode<SyncAction>(tree, "a");
      a->result = NodeStatus::FAILURE;  // neither rule's answer when the node is ticked
      int ticks = 0;
      for (const bool condition : {true, false, true}) {
        bb_->set("c", condition);
        const NodeStatus rule_result = condition ? rule.when_true : rule.when_false;
        ticks += rule_result == NodeStatus::IDLE ? 1 : 0;
        // (a Sequence whose only child is skipped is SKIPPED too)
        const NodeStatus expected =
            rule_result == NodeStatus::IDLE ? NodeStatus::FAILURE : rule_result;
        EXPECT_EQ(tree.tickOnce(), expected) << "c = " << condition;
        EXPECT_EQ(a->ticks, ticks) << "c = " << condition;
        EXPECT_EQ(a->status(), NodeStatus::IDLE);
      }
    }
  }
}

TEST_F(PrePost, UsesEnumOrder_WhenAttributesAreWrittenInAnotherOrder) {
  auto tree = build("<Sequence>\n"
                    "  <SyncAction name=\"a\" _while=\"false\" _skipIf=\"true\" "
                    "_successIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\" _skipIf=\"true\" _failureIf=\"true\"/>\n"
                    "</Sequence>");
  // tick 1: Sequence -> FAILURE; a -> SUCCESS (_successIf before _skipIf/_while);
  //         b -> FAILURE (_failureIf before _skipIf)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 0);
}

TEST_F(PrePost, DoesNotEvaluateLaterScripts_WhenSuccessIfDecides) {
  auto tree = build("<SyncAction name=\"a\" _failureIf=\"(f := 1) == 0\" "
                    "_successIf=\"(s := 1) == 1\" _skipIf=\"(k := 1) == 1\" "
                    "_while=\"(w := 1) == 1\"/>");
  // tick 1: a -> SUCCESS (_failureIf false, _successIf true; _skipIf and _while not run)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_TRUE(has("f"));
  EXPECT_TRUE(has("s"));
  EXPECT_FALSE(has("k"));
  EXPECT_FALSE(has("w"));
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
}

TEST_F(PrePost, DoesNotEvaluateWhile_WhenSkipIfDecides) {
  auto tree = build("<SyncAction name=\"a\" _failureIf=\"(f := 1) == 0\" "
                    "_successIf=\"(s := 1) == 0\" _skipIf=\"(k := 1) == 1\" "
                    "_while=\"(w := 1) == 1\"/>");
  // tick 1: a -> SKIPPED (by _skipIf; _while not run)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_TRUE(has("f"));
  EXPECT_TRUE(has("s"));
  EXPECT_TRUE(has("k"));
  EXPECT_FALSE(has("w"));
}

TEST_F(PrePost, TicksNode_WhenNoPreConditionDecides) {
  auto tree = build("<SyncAction name=\"a\" _failureIf=\"false\" _successIf=\"false\" "
                    "_skipIf=\"false\" _while=\"true\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  a->result = NodeStatus::FAILURE;
  // tick 1: a -> FAILURE (from tick())
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->ticks, 1);
}

TEST_F(PrePost, ReturnsSkipped_WhenWhileIsFalseAtStart) {
  auto tree = build("<SyncAction name=\"a\" _while=\"false\" _onHalted=\"h := 1\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: a -> SKIPPED (never started, so not halted)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(a->ticks, 0);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_FALSE(has("h"));
}

// ---------------------------------------------------------------------------
// §3: _failureIf/_successIf/_skipIf only from IDLE, _while also while RUNNING.

TEST_F(PrePost, IgnoresFailureSuccessSkip_WhileNodeIsRunning) {
  bb_->set<bool>("stop", false);
  bb_->set<bool>("win", false);
  bb_->set<bool>("skip", false);
  auto tree = build("<AsyncAction name=\"a\" _failureIf=\"stop\" _successIf=\"win\" "
                    "_skipIf=\"skip\"/>");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: a -> RUNNING (onStart)
  // tick 2: a -> RUNNING (conditions now true but ignored; onRunning)
  // tick 3: a -> SUCCESS (onRunning)
  // tick 4: a -> FAILURE (root was reset to IDLE, so _failureIf is evaluated)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->starts, 1);
  bb_->set<bool>("stop", true);
  bb_->set<bool>("win", true);
  bb_->set<bool>("skip", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->runnings, 1);
  a->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->runnings, 2);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(a->starts, 1);
  EXPECT_EQ(a->halts, 0);
}

TEST_F(PrePost, IgnoresSkipIf_WhileKeepRunningUntilFailureIsRunning) {
  bb_->set<bool>("skip", false);
  auto tree = build("<KeepRunningUntilFailure name=\"k\" _skipIf=\"skip\">\n"
                    "  <SyncAction name=\"a\"/>\n"
                    "</KeepRunningUntilFailure>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: k -> RUNNING; a -> SUCCESS
  // tick 2: k -> RUNNING (skip now true but k is RUNNING); a -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb_->set<bool>("skip", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->ticks, 2);
}

TEST_F(PrePost, HaltsRunningNode_WhenWhileTurnsFalse) {
  bb_->set<bool>("go", true);
  auto tree = build("<Sequence name=\"seq\">\n"
                    "  <AsyncAction name=\"a\" _while=\"go\" _onHalted=\"halted := true\" "
                    "_post=\"post := true\" _onSuccess=\"ok := true\"/>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  auto* a = findNode<AsyncAction>(tree, "a");
  auto* b = findNode<SyncAction>(tree, "b");
  // tick 1: seq -> RUNNING; a -> RUNNING (onStart); b not ticked
  // tick 2: seq -> RUNNING; a -> RUNNING (_while still true, onRunning)
  // tick 3: seq -> SUCCESS; a -> SKIPPED (_while false: halted, _onHalted); b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->status(), NodeStatus::RUNNING);
  EXPECT_EQ(b->ticks, 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->runnings, 1);
  EXPECT_FALSE(has("halted"));
  bb_->set<bool>("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->runnings, 1);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(b->ticks, 1);
  EXPECT_TRUE(has("halted"));
  EXPECT_FALSE(has("post")) << "_post ran for a halted node";
  EXPECT_FALSE(has("ok"));
}

TEST_F(PrePost, ReturnsSkippedFromRoot_WhenWhileTurnsFalseWhileRunning) {
  bb_->set<bool>("go", true);
  auto tree = build("<AsyncAction name=\"a\" _while=\"go\" _onHalted=\"halted := 1\"/>");
  auto* a = findNode<AsyncAction>(tree, "a");
  // tick 1: a -> RUNNING
  // tick 2: a -> SKIPPED (halted, _onHalted ran, left IDLE)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb_->set<bool>("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(bb_->get<int64_t>("halted"), 1);
}

TEST_F(PrePost, ErrorOfTheHaltAWhileStarts_NamesTheNode) {
  // docs/compat.md: the halt that `_while` starts is the node's own
  // pre-condition at work, so its errors name the node, as script errors do.
  bb_->set<bool>("go", true);
  auto tree = build("<Sequence name=\"seq\">\n"
                    "  <AsyncAction name=\"a\" _while=\"go\" _onHalted=\"nowhere = 1\"/>\n"
                    "</Sequence>");
  // tick 1: seq -> RUNNING; a -> RUNNING
  // tick 2: a's _while is false: halted, its _onHalted script fails
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb_->set<bool>("go", false);
  const std::string error = tickError(tree);
  EXPECT_EQ(error.rfind("Exception in node 'a' [AsyncAction]: ", 0), 0u) << error;
  EXPECT_NE(error.find("nowhere"), std::string::npos) << error;
}

TEST_F(PrePost, HaltsRunningChild_WhenParentWhileTurnsFalse) {
  bb_->set<bool>("go", true);
  auto tree = build("<Sequence name=\"outer\">\n"
                    "  <Sequence name=\"guarded\" _while=\"go\" _onHalted=\"hg := 1\">\n"
                    "    <AsyncAction name=\"a\" _onHalted=\"ha := 1\"/>\n"
                    "  </Sequence>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  auto* a = findNode<AsyncAction>(tree, "a");
  auto* guarded = findNode<BT::TreeNode>(tree, "guarded");
  // tick 1: outer -> RUNNING; guarded -> RUNNING; a -> RUNNING; b not ticked
  // tick 2: outer -> SUCCESS; guarded -> SKIPPED (halted: a halted, both _onHalted run);
  //         b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(guarded->status(), NodeStatus::RUNNING);
  bb_->set<bool>("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->runnings, 0);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(guarded->status(), NodeStatus::IDLE);
  EXPECT_TRUE(has("ha"));
  EXPECT_TRUE(has("hg"));
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 1);
}

TEST_F(PrePost, DoesNotEvaluatePreConditions_WhenNodeIsCompletedButNotReset) {
  auto tree = build("<TickTwice>\n"
                    "  <SyncAction name=\"a\" _failureIf=\"n > 0\" _while=\"n == 0\" "
                    "_onSuccess=\"n = n + 1\"/>\n"
                    "</TickTwice>",
                    "");
  bb_->set<double>("n", 0.0);
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: TickTwice -> SUCCESS;
  //         a (1st, IDLE) -> SUCCESS via tick(); _onSuccess makes n = 1
  //         a (2nd, still SUCCESS) -> SUCCESS via tick(): _failureIf and _while not run
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 2);
  EXPECT_DOUBLE_EQ(bb_->get<double>("n"), 2.0);  // post-conditions ran after both ticks
}

TEST_F(PrePost, UsesContainingBlackboard_WhenAttributeIsOnSubTree) {
  bb_->set<bool>("skip_sub", true);
  auto tree = build("<Sequence>\n"
                    "  <SubTree ID=\"Sub\" _skipIf=\"skip_sub\" _onSuccess=\"done := 1\"/>\n"
                    "  <SyncAction name=\"after\"/>\n"
                    "</Sequence>",
                    "<BehaviorTree ID=\"Sub\">\n  <SyncAction name=\"inner\"/>\n"
                    "</BehaviorTree>\n");
  auto* inner = findNode<SyncAction>(tree, "inner");
  // tick 1: Sequence -> SUCCESS; Sub -> SKIPPED (inner not ticked); after -> SUCCESS
  // tick 2: Sequence -> SUCCESS; Sub -> SUCCESS (inner -> SUCCESS); after -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(inner->ticks, 0);
  EXPECT_FALSE(has("done"));
  bb_->set<bool>("skip_sub", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(inner->ticks, 1);
  EXPECT_TRUE(has("done")) << "_onSuccess of the SubTree must write the outer blackboard";
}

TEST_F(PrePost, SkipsWholeBranch_WhenSkipIfIsOnControlNode) {
  auto tree = build("<Sequence>\n"
                    "  <Sequence name=\"inner\" _skipIf=\"true\">\n"
                    "    <SyncAction name=\"a\"/>\n"
                    "  </Sequence>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  // tick 1: Sequence -> SUCCESS; inner -> SKIPPED (a not ticked); b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 1);
}

// ---------------------------------------------------------------------------
// §5: strict conversion of a pre-condition result to bool.

struct BoolCase {
  const char* name;
  std::string script;           // used as _skipIf of node "a"
  NodeStatus expected;          // SKIPPED (true) or SUCCESS (false: node ticked)
  std::string error;            // non-empty: the reason of the NodeExecutionError
};

void PrintTo(const BoolCase& c, std::ostream* os) { *os << c.name; }

class PreConditionBool : public PrePost, public ::testing::WithParamInterface<BoolCase> {};

TEST_P(PreConditionBool, ConvertsStrictly_WhenSkipIfResultIsCast) {
  const BoolCase& c = GetParam();
  bb_->set<bool>("flag_true", true);
  bb_->set<bool>("flag_false", false);
  bb_->set<int>("count", 2);
  bb_->set<int>("one", 1);
  bb_->createEntry("never_written", BT::TypeInfo::Create<int>());
  factory_.registerScriptingEnum("TWO", 2);
  std::string attr = c.script;
  auto tree = build("<SyncAction name=\"a\" _skipIf=\"" + attr + "\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  if (!c.error.empty()) {
    // tick 1: a -> throws (the script result is not a bool)
    EXPECT_EQ(tickError(tree), "Exception in node 'a' [SyncAction]: " + c.error);
    EXPECT_EQ(a->ticks, 0);
    return;
  }
  // tick 1: a -> SKIPPED when the script is true, else SUCCESS from tick()
  EXPECT_EQ(tree.tickOnce(), c.expected);
  EXPECT_EQ(a->ticks, c.expected == NodeStatus::SKIPPED ? 0 : 1);
}

INSTANTIATE_TEST_SUITE_P(
    Spec11Section5, PreConditionBool,
    ::testing::Values(
        BoolCase{"TrueLiteral", "true", NodeStatus::SKIPPED, ""},
        BoolCase{"FalseLiteral", "false", NodeStatus::SUCCESS, ""},
        BoolCase{"NonZeroDouble", "0.5", NodeStatus::SKIPPED, ""},
        BoolCase{"DoubleTwo", "2.0", NodeStatus::SKIPPED, ""},
        BoolCase{"ZeroDouble", "0.0", NodeStatus::SUCCESS, ""},
        BoolCase{"Comparison", "3 &gt; 2", NodeStatus::SKIPPED, ""},
        BoolCase{"EnumNameIsDouble", "TWO", NodeStatus::SKIPPED, ""},
        BoolCase{"IntegerOne", "1", NodeStatus::SKIPPED, ""},
        BoolCase{"IntegerZero", "0", NodeStatus::SUCCESS, ""},
        BoolCase{"IntegerTwo", "2", NodeStatus::IDLE, kNotBool},
        BoolCase{"BoolEntryTrue", "flag_true", NodeStatus::SKIPPED, ""},
        BoolCase{"BoolEntryFalse", "flag_false", NodeStatus::SUCCESS, ""},
        BoolCase{"IntEntryOne", "one", NodeStatus::SKIPPED, ""},
        BoolCase{"IntEntryTwo", "count", NodeStatus::IDLE, kNotBool},
        BoolCase{"IntEntryCompared", "count &gt; 0", NodeStatus::SKIPPED, ""},
        BoolCase{"IntegerAssignment", "x := 5", NodeStatus::IDLE, kNotBool},
        BoolCase{"String", "'yes'", NodeStatus::IDLE,
                 "[Any::convert]: no known safe conversion between [std::string] and [bool]"},
        BoolCase{"EmptyEntry", "never_written", NodeStatus::IDLE,
                 "Any::cast failed because it is empty"}),
    [](const ::testing::TestParamInfo<BoolCase>& info) { return std::string(info.param.name); });

TEST_F(PrePost, ConvertsStrictly_WhenWhileResultIsInteger) {
  auto tree = build("<SyncAction name=\"a\" _while=\"2\"/>");
  // tick 1: a -> throws
  EXPECT_EQ(tickError(tree), std::string("Exception in node 'a' [SyncAction]: ") + kNotBool);
}

// ---------------------------------------------------------------------------
// SKIPPED: ignored by parents, all-skipped parent is SKIPPED, skipped node stays IDLE.

TEST_F(PrePost, IgnoresSkippedChild_WhenParentIsSequence) {
  auto tree = build("<Sequence>\n"
                    "  <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  canopy_test::TransitionRecorder recorder(tree);
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: Sequence -> SUCCESS; a -> SKIPPED (stays IDLE); b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 0);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->ticks, 1);
  for (const auto& t : recorder.transitions) {
    EXPECT_NE(t.rfind("a:", 0), 0u) << "skipped node published " << t;
  }
}

TEST_F(PrePost, IgnoresSkippedChild_WhenParentIsFallback) {
  auto tree = build("<Fallback>\n"
                    "  <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Fallback>");
  auto* b = findNode<SyncAction>(tree, "b");
  b->result = NodeStatus::FAILURE;
  // tick 1: Fallback -> FAILURE; a -> SKIPPED; b -> FAILURE
  // tick 2: Fallback -> SUCCESS; a -> SKIPPED; b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  b->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(b->ticks, 2);
}

TEST_F(PrePost, ReturnsSkippedAndStaysIdle_WhenAllChildrenOfSequenceAreSkipped) {
  auto tree = build("<Sequence name=\"seq\">\n"
                    "  <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\" _while=\"false\"/>\n"
                    "</Sequence>");
  // tick 1: seq -> SKIPPED (left IDLE, decision 8); a -> SKIPPED; b -> SKIPPED
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->status(), NodeStatus::IDLE);
  EXPECT_EQ(findNode<SyncAction>(tree, "b")->status(), NodeStatus::IDLE);
}

TEST_F(PrePost, ReturnsSkipped_WhenAllChildrenOfFallbackAreSkipped) {
  auto tree = build("<Fallback name=\"fb\">\n"
                    "  <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  <SyncAction name=\"b\" _skipIf=\"true\"/>\n"
                    "</Fallback>");
  // tick 1: fb -> SKIPPED (left IDLE); a -> SKIPPED; b -> SKIPPED
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
}

TEST_F(PrePost, DoesNotHaltSkippedInnerSequence_WhenOuterSequenceContinues) {
  auto tree = build("<Sequence>\n"
                    "  <Sequence name=\"inner\" _onHalted=\"hi := 1\">\n"
                    "    <SyncAction name=\"a\" _skipIf=\"true\"/>\n"
                    "  </Sequence>\n"
                    "  <SyncAction name=\"c\"/>\n"
                    "</Sequence>");
  // tick 1: Sequence -> SUCCESS; inner -> SKIPPED (IDLE); a -> SKIPPED; c -> SUCCESS
  // tick 2: same
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<BT::TreeNode>(tree, "inner")->status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_FALSE(has("hi")) << "a skipped inner Sequence was halted as if RUNNING";
  EXPECT_EQ(findNode<SyncAction>(tree, "c")->ticks, 2);
}

TEST_F(PrePost, ReturnsSkippedFromTickOnce_WhenRootSkipIfIsTrue) {
  auto tree = build("<Sequence _skipIf=\"true\">\n  <SyncAction name=\"a\"/>\n</Sequence>");
  // tick 1: Sequence -> SKIPPED (a not ticked)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(findNode<SyncAction>(tree, "a")->ticks, 0);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
}

TEST_F(PrePost, EvaluatesAgain_WhenSkippedNodeIsTickedNextTime) {
  bb_->set<bool>("skip", true);
  auto tree = build("<Sequence>\n"
                    "  <SyncAction name=\"a\" _skipIf=\"skip\"/>\n"
                    "  <SyncAction name=\"b\"/>\n"
                    "</Sequence>");
  auto* a = findNode<SyncAction>(tree, "a");
  // tick 1: Sequence -> SUCCESS; a -> SKIPPED; b -> SUCCESS
  // tick 2: Sequence -> SUCCESS; a -> SUCCESS (skip now false); b -> SUCCESS
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 0);
  bb_->set<bool>("skip", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);
}

}  // namespace

// The factory's scripts are called without the std::function lookup; a
// script replaced through preConditionsScripts() / postConditionsScripts()
// after creation must be the one that runs.
TEST_F(PrePost, ScriptsReplacedAfterCreationAreTheOnesThatRun) {
  auto tree = build("<SyncAction name=\"a\" _skipIf=\"true\" _onSuccess=\"done := 1\"/>");
  auto* a = findNode<SyncAction>(tree, "a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(a->ticks, 0);
  auto& pre = a->preConditionsScripts();
  pre[size_t(BT::PreCond::SKIP_IF)] = BT::ParseScript("false").value();
  a->postConditionsScripts()[size_t(BT::PostCond::ON_SUCCESS)] =
      BT::ParseScript("done := 2").value();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(a->ticks, 1);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("done"), 2);
}

// A leaf with scripts under a control node is ticked by the parent's loop
// through one direct call (InlineTick::runWithScripts) instead of its
// executeTick(); that path must keep what executeTick() does with every
// result and every exception.
namespace {

// Subscribes to its own status changes during its first tick.
class SubscribesWhileTicking : public BT::SyncActionNode {
 public:
  SubscribesWhileTicking(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override {
    if (!subscriber) {
      subscriber = subscribeToStatusChange(
          [this](BT::TimePoint, const BT::TreeNode&, NodeStatus prev, NodeStatus status) {
            seen += BT::toStr(prev) + "->" + BT::toStr(status) + " ";
          });
    }
    return NodeStatus::SUCCESS;
  }
  BT::TreeNode::StatusChangeSubscriber subscriber;
  std::string seen;
};

}  // namespace

TEST_F(PrePost, RejectsRunningFromSyncAction_WhenItHasPreConditionsUnderSequence) {
  auto tree = build("<Sequence><SyncAction name=\"r\" _skipIf=\"false\"/></Sequence>");
  findNode<SyncAction>(tree, "r")->result = NodeStatus::RUNNING;
  // The LogicError, wrapped by the Sequence as for a leaf without scripts,
  // after the RUNNING status was stored.
  const std::string error = tickError(tree);
  EXPECT_EQ(error.find("not a NodeExecutionError"), std::string::npos) << error;
  EXPECT_NE(error.find("Exception in node 'Sequence"), std::string::npos) << error;
  EXPECT_NE(error.find("MUST never return RUNNING (node 'r')"), std::string::npos) << error;
  EXPECT_EQ(findNode<SyncAction>(tree, "r")->status(), NodeStatus::RUNNING);
}

TEST_F(PrePost, NamesLeaf_WhenLeafWithPreConditionsThrowsUnderSequence) {
  factory_.registerSimpleAction("SyncThrows", [](BT::TreeNode&) -> NodeStatus {
    throw std::runtime_error("leaf broke");
  });
  auto tree = build("<Sequence><SyncThrows name=\"boom\" _skipIf=\"false\"/></Sequence>");
  const std::string error = tickError(tree);
  EXPECT_NE(error.find("boom"), std::string::npos) << error;
  EXPECT_NE(error.find("leaf broke"), std::string::npos) << error;
}

TEST_F(PrePost, StoresResultAndRunsPostConditions_WhenLeafWithScriptsIsTickedByParent) {
  auto tree = build(
      "<Sequence><SyncAction name=\"a\" _skipIf=\"false\" _onSuccess=\"done := 7\"/>"
      "<AsyncAction name=\"b\" _skipIf=\"false\"/></Sequence>");
  auto* a = findNode<SyncAction>(tree, "a");
  auto* b = findNode<AsyncAction>(tree, "b");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->status(), NodeStatus::SUCCESS);  // completed, reset only when the Sequence ends
  EXPECT_EQ(b->status(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("done"), 7);
}

TEST_F(PrePost, NotifiesChange_WhenLeafWithScriptsSubscribesDuringItsTick) {
  factory_.registerNodeType<SubscribesWhileTicking>("SubscribesWhileTicking");
  auto tree = build("<Sequence><SubscribesWhileTicking name=\"s\" _skipIf=\"false\"/></Sequence>");
  auto* node = findNode<SubscribesWhileTicking>(tree, "s");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  // The store after the tick sees the new subscriber, as executeTick() does.
  EXPECT_EQ(node->seen, "IDLE->SUCCESS SUCCESS->IDLE ");
}

// Control nodes and decorators with scripts take the same path as leaves.
TEST_F(PrePost, RunsDecoratorWithScripts_WhenItsParentTicksIt) {
  auto tree = build(
      "<Sequence><Inverter _skipIf=\"false\" _onFailure=\"inverted := 1\">"
      "<AlwaysSuccess/></Inverter></Sequence>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("inverted"), 1);
}

TEST_F(PrePost, HaltsRunningChild_WhenDecoratorWhileTurnsFalseUnderSequence) {
  bb_->set("go", true);
  auto tree = build(
      "<Sequence><Inverter name=\"inv\" _while=\"go\"><AsyncAction name=\"a\"/></Inverter>"
      "</Sequence>");
  auto* a = findNode<AsyncAction>(tree, "a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(a->status(), NodeStatus::RUNNING);
  bb_->set("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(a->halts, 1);
  EXPECT_EQ(a->status(), NodeStatus::IDLE);
  EXPECT_EQ(findNode<BT::TreeNode>(tree, "inv")->status(), NodeStatus::IDLE);
}
