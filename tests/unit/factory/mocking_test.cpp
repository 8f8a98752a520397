// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Testing a tree end to end: its hardware nodes are replaced by TestNodes
// configured from JSON (loadSubstitutionRuleFromJSON), on a ManualClock,
// and every tick is checked.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_observer.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::mainTree;
using std::chrono::milliseconds;

// "Hardware" nodes: they must never run in these tests.
class Hardware : public BT::SyncActionNode {
 public:
  Hardware(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<std::string>("target")}; }
  NodeStatus tick() override { throw std::runtime_error("hardware touched: " + name()); }
};

const char* kMission = R"(
  <Sequence name="mission">
    <Hardware name="move_to_shelf" target="shelf"/>
    <Fallback name="grab">
      <Hardware name="detect_object"/>
      <Hardware name="ask_human"/>
    </Fallback>
    <Timeout msec="600000">
      <Hardware name="move_to_dock" target="dock"/>
    </Timeout>
  </Sequence>)";

const char* kRules = R"({
  "TestNodeConfigs": {
    "Drive2s":   { "return_status": "SUCCESS", "async_delay": 2000,
                   "post_script": "trips := trips + 1" },
    "NotSeen":   { "return_status": "FAILURE" },
    "Answer":    { "return_status_script": "trips >= 1 ? SUCCESS : FAILURE",
                   "success_script": "asked := true" },
    "DriveLong": { "return_status": "SUCCESS", "async_delay": 900000 }
  },
  "SubstitutionRules": {
    "move_to_shelf": "Drive2s",
    "detect_object": "NotSeen",
    "ask_human":     "Answer",
    "move_to_*":     "DriveLong"
  }
})";

class MockedMission : public ::testing::Test {
 protected:
  MockedMission() {
    factory.registerNodeType<Hardware>("Hardware");
    factory.setClock(clock);
    factory.loadSubstitutionRuleFromJSON(kRules);
  }
  std::shared_ptr<BT::ManualClock> clock = std::make_shared<BT::ManualClock>();
  BT::BehaviorTreeFactory factory;
};

}  // namespace

TEST_F(MockedMission, EveryTickFollowsTheMocksOnVirtualTime) {
  auto blackboard = BT::Blackboard::create();
  blackboard->set("trips", 0);
  auto tree = factory.createTreeFromText(mainTree(kMission), blackboard);
  BT::TreeObserver observer(tree);

  // tick 1: the drive to the shelf starts (2 s of virtual time)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(observer.getStatistics("move_to_shelf").current_status, NodeStatus::RUNNING);
  clock->advance(milliseconds(1999));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);

  // tick 3: arrived; detection fails, the human answers (trips is 1 now),
  // and the long drive to the dock starts under the 10-minute timeout
  clock->advance(milliseconds(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(blackboard->get<int>("trips"), 1);
  EXPECT_TRUE(blackboard->get<bool>("asked"));
  EXPECT_EQ(observer.getStatistics("detect_object").failure_count, 1u);
  EXPECT_EQ(observer.getStatistics("ask_human").success_count, 1u);
  EXPECT_EQ(observer.getStatistics("move_to_dock").current_status, NodeStatus::RUNNING);

  // the drive takes 15 minutes: the timeout wins at 10
  clock->advance(std::chrono::minutes(10) - milliseconds(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock->advance(milliseconds(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(observer.getStatistics("move_to_dock").failure_count,
            0u);  // halted, not failed
  EXPECT_EQ(observer.getStatistics("mission").failure_count, 1u);
}

TEST_F(MockedMission, SubstitutesAreVisibleToObserversWithTheOriginalNamesAndIds) {
  auto blackboard = BT::Blackboard::create();
  blackboard->set("trips", 0);
  auto tree = factory.createTreeFromText(mainTree(kMission), blackboard);
  int test_nodes = 0;
  tree.applyVisitor([&](BT::TreeNode* node) {
    if (dynamic_cast<BT::TestNode*>(node) != nullptr) {
      test_nodes++;
      EXPECT_EQ(node->registrationName(), "Hardware") << node->name();
    }
  });
  EXPECT_EQ(test_nodes, 4);
  BT::TreeObserver observer(tree);
  EXPECT_NO_THROW(observer.getStatistics("move_to_dock"));
}

TEST_F(MockedMission, RulesKeepTheOrderOfTheDocument) {
  // "move_to_shelf" comes before the wildcard "move_to_*": the specific rule wins
  auto blackboard = BT::Blackboard::create();
  blackboard->set("trips", 0);
  auto tree = factory.createTreeFromText(mainTree(kMission), blackboard);
  tree.tickOnce();
  clock->advance(milliseconds(2000));  // Drive2s, not DriveLong
  tree.tickOnce();
  EXPECT_EQ(blackboard->get<int>("trips"), 1);
  EXPECT_EQ(factory.substitutionRules().size(), 4u);
}

TEST(SubstitutionJson, RuleNamingANodeIdReplacesByThatType) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Hardware>("Hardware");
  canopy_test::registerTestNodes(factory);
  factory.loadSubstitutionRuleFromJSON(R"({"SubstitutionRules": {"arm": "SyncAction"}})");
  auto tree = factory.createTreeFromText(mainTree(R"(<Hardware name="arm"/>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_NE(canopy_test::findNode<canopy_test::SyncAction>(tree, "arm"), nullptr);
}

TEST(SubstitutionJson, BadDocumentsAreRejectedAndAddNoRule) {
  BT::BehaviorTreeFactory factory;
  EXPECT_THROW(factory.loadSubstitutionRuleFromJSON("{ not json"),
               nlohmann::json::parse_error);
  EXPECT_THROW(factory.loadSubstitutionRuleFromJSON(R"({"TestNodeConfigs": {}})"),
               nlohmann::json::out_of_range);
  try {
    factory.loadSubstitutionRuleFromJSON(
        R"({"TestNodeConfigs": {"Bad": {"async_delay": 5}}, "SubstitutionRules": {"a": "Bad"}})");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(
        err.what(),
        "TestNodeConfig [Bad] must contain return_status or return_status_script");
  }
  EXPECT_TRUE(factory.substitutionRules().empty());
}

// A value nested 100,000 levels overflowed the stack inside nlohmann's
// ordered_json parse (it copies a member's value recursively when an
// object's members grow); the depth is checked before the parse.
TEST(SubstitutionJson, ADeeplyNestedValueIsRefusedBeforeTheParse) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string document = R"({"TestNodeConfigs": {"T": {"return_status": )" + deep +
                               R"(}}, "SubstitutionRules": {"a": "T"}})";
  BT::BehaviorTreeFactory factory;
  try {
    factory.loadSubstitutionRuleFromJSON(document);
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    // Byte 1042 (from 1) is the 998th '[': the document's own three levels
    // come first.
    EXPECT_STREQ(err.what(),
                 "loadSubstitutionRuleFromJSON: the document nests arrays or objects "
                 "more than 1000 levels deep (at byte 1042)");
  }
  EXPECT_TRUE(factory.substitutionRules().empty());

  // 1000 levels load (here in a member the loader ignores), and brackets
  // inside strings are text: a script full of them loads.
  const std::string levels = std::string(999, '[') + std::string(999, ']');
  factory.loadSubstitutionRuleFromJSON(R"({"Other": )" + levels +
                                       R"(, "SubstitutionRules": {}, "More": 1})");
  const std::string brackets(200, '[');
  factory.loadSubstitutionRuleFromJSON(
      R"({"TestNodeConfigs": {"T": {"return_status": "SUCCESS", "post_script": "s := ')" +
      brackets + R"(\"{'"}}, "SubstitutionRules": {"a": "T"}})");
  EXPECT_EQ(factory.substitutionRules().size(), 1u);
}

TEST(SubstitutionJson, AHugeAsyncDelayIsTenYears_NotAnOverflow) {
  // 9.3e15 ms overflowed the timer's nanoseconds (UBSan: signed overflow).
  BT::BehaviorTreeFactory factory;
  factory.loadSubstitutionRuleFromJSON(
      R"({"TestNodeConfigs": {"T": {"return_status": "SUCCESS", "async_delay": 9300000000000000}},
          "SubstitutionRules": {"X": "T"}})");
  auto tree = factory.createTreeFromText(canopy_test::mainTree(R"(<AlwaysSuccess name="X"/>)"));
  // tick 1: X -> RUNNING (its delay has not passed); halting cancels the timer
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(tree.rootNode()->status(), BT::NodeStatus::IDLE);
}

TEST(SubstitutionJson, AnAsyncDelayBeyondInt64Saturates_NotWrapsToNegative) {
  // 2^63, 2^64-1 (json unsigned) and 1e30 (a float; its conversion to int64
  // was undefined behaviour) wrapped to a negative delay: the mock completed
  // on its first tick. A fractional delay is truncated to whole milliseconds.
  struct Case {
    const char* delay;
    std::chrono::milliseconds expected;
  };
  const Case cases[] = {{"9223372036854775808", std::chrono::milliseconds::max()},
                        {"18446744073709551615", std::chrono::milliseconds::max()},
                        {"1e30", std::chrono::milliseconds::max()},
                        {"-1e30", std::chrono::milliseconds::min()},
                        {"2500.9", std::chrono::milliseconds(2500)}};
  for (const Case& c : cases) {
    BT::BehaviorTreeFactory factory;
    factory.loadSubstitutionRuleFromJSON(
        std::string(R"({"TestNodeConfigs": {"T": {"return_status": "SUCCESS", "async_delay": )") +
        c.delay + R"(}}, "SubstitutionRules": {"X": "T"}})");
    const auto& rule = factory.substitutionRules().at("X");
    const auto& config = std::get<std::shared_ptr<BT::TestNodeConfig>>(rule);
    EXPECT_EQ(config->async_delay, c.expected) << c.delay;
    auto tree =
        factory.createTreeFromText(canopy_test::mainTree(R"(<AlwaysSuccess name="X"/>)"));
    // tick 1: X -> RUNNING for a positive delay, SUCCESS at once for a negative one
    EXPECT_EQ(tree.tickOnce(), c.expected.count() > 0 ? BT::NodeStatus::RUNNING
                                                      : BT::NodeStatus::SUCCESS)
        << c.delay;
    tree.haltTree();
  }
}

// Every error names the config and the field, or the rule (nlohmann's "type
// must be string, but is number" named neither), a document of the wrong
// shape is refused (an array of rules was read as filters "0" and "1"), and
// so is a misspelled field (an ignored "asynk_delay" completed the mock at
// once). Nothing is added.
TEST(SubstitutionJson, WrongFieldsAndShapesAreErrorsNamingTheConfigOrRule) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"TestNodeConfigs": {"T": {"return_status": "SUCCESS", "async_delay": "5"}},
           "SubstitutionRules": {"X": "T"}})",
       "TestNodeConfig [T]: [async_delay] must be a number of milliseconds, not \"5\""},
      {R"({"TestNodeConfigs": {"T": {"return_status": 2}}, "SubstitutionRules": {}})",
       "TestNodeConfig [T]: [return_status] must be a string, not 2"},
      {R"({"TestNodeConfigs": {"T": {"return_status": "BOGUS"}}, "SubstitutionRules": {}})",
       "TestNodeConfig [T]: [return_status] "},
      {R"({"TestNodeConfigs": {"T": {"return_status": "IDLE"}}, "SubstitutionRules": {}})",
       "TestNodeConfig [T]: [return_status] must be SUCCESS, FAILURE, RUNNING or "
       "SKIPPED"},
      {R"({"TestNodeConfigs": {"T": {"return_status": "SUCCESS", "post_script": 5}},
           "SubstitutionRules": {}})",
       "TestNodeConfig [T]: [post_script] must be a string, not 5"},
      {R"({"TestNodeConfigs": {"T": {"return_status": "SUCCESS", "asynk_delay": 100}},
           "SubstitutionRules": {}})",
       "TestNodeConfig [T]: unknown field [asynk_delay]; the fields are return_status, "},
      {R"({"TestNodeConfigs": [{"return_status": "SUCCESS"}], "SubstitutionRules": {}})",
       "[TestNodeConfigs] must be a JSON object of named configs, not [{"},
      {R"({"SubstitutionRules": ["m", "AlwaysSuccess"]})",
       "[SubstitutionRules] must be a JSON object of \"filter\": \"substitute\", not "},
      {R"({"SubstitutionRules": "AlwaysSuccess"})",
       "[SubstitutionRules] must be a JSON object"},
      {"[]",
       "the substitution rules document must be a JSON object with [SubstitutionRules], "
       "not []"},
      {"42",
       "the substitution rules document must be a JSON object with [SubstitutionRules], "
       "not 42"},
      {R"({"SubstitutionRules": {"arm": 5}})",
       "substitution rule [arm] must name a TestNodeConfig or a registered node ID, not "
       "5"},
  };
  for (const auto& [document, message] : cases) {
    SCOPED_TRACE(document);
    BT::BehaviorTreeFactory factory;
    try {
      factory.loadSubstitutionRuleFromJSON(document);
      ADD_FAILURE() << "no exception";
    } catch (const BT::RuntimeError& err) {
      EXPECT_EQ(std::string(err.what()).rfind(message, 0), 0u) << err.what();
    }
    EXPECT_TRUE(factory.substitutionRules().empty());
  }
}

// A return_status that is no status (a cast in C++) is refused when the mock
// is made: the tree returned 7, or a Sequence took it for SUCCESS.
TEST(SubstitutionJson, AReturnStatusThatIsNoStatusIsRefusedWhenTheTreeIsCreated) {
  BT::BehaviorTreeFactory factory;
  auto config = std::make_shared<BT::TestNodeConfig>();
  config->return_status = static_cast<NodeStatus>(7);
  factory.addSubstitutionRule("arm", config);
  factory.registerNodeType<Hardware>("Hardware");
  try {
    auto tree = factory.createTreeFromText(mainTree(R"(<Hardware name="arm"/>)"));
    ADD_FAILURE() << "no exception";
  } catch (const std::exception& err) {
    EXPECT_NE(
        std::string(err.what()).find("return_status is not a status (integer value: 7)"),
        std::string::npos)
        << err.what();
  }
}

TEST(SubstitutionJson, UnknownNodeIdIsReportedWhenTheTreeIsCreated) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Hardware>("Hardware");
  factory.loadSubstitutionRuleFromJSON(R"({"SubstitutionRules": {"arm": "NoSuchNode"}})");
  try {
    auto tree = factory.createTreeFromText(mainTree(R"(<Hardware name="arm"/>)"));
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_NE(std::string(err.what()).find("Substituted Node ID [NoSuchNode] not found"),
              std::string::npos)
        << err.what();
  }
}

namespace {
// The example of the README, as written there.
TEST(ReadmeExample, MockOnManualClock) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Hardware>("Hardware");
  auto clock = std::make_shared<BT::ManualClock>();
  factory.setClock(clock);
  factory.loadSubstitutionRuleFromJSON(R"({"TestNodeConfigs": {"Fly": {"return_status": "SUCCESS",
    "async_delay": 2000}}, "SubstitutionRules": {"fly_*": "Fly"}})");
  auto tree = factory.createTreeFromText(mainTree(R"(<Hardware name="fly_home"/>)"));
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::RUNNING);
  clock->advance(std::chrono::seconds(2));  // due timers run before advance() returns
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
}
}  // namespace
