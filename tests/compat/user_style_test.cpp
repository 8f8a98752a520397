// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Written the way BehaviorTree.CPP 4.x users write their code: old aliases,
// the idioms of the 4.x tutorials and of common user projects. It must
// compile unchanged and behave as 4.x does.
#include <gtest/gtest.h>

#include <behaviortree_cpp/bt_factory.h>
#include <behaviortree_cpp/contrib/any.hpp>
#include <behaviortree_cpp/loggers/bt_cout_logger.h>
#include <behaviortree_cpp/utils/convert_impl.hpp>
#include <behaviortree_cpp/utils/simple_string.hpp>

#include <chrono>
#include <mutex>
#include <sstream>
#include <type_traits>

namespace {

struct Pose2D {
  double x, y, theta;
};

}  // namespace

namespace BT {
template <>
inline Pose2D convertFromString(StringView str) {
  auto parts = splitString(str, ';');
  if (parts.size() != 3) {
    throw RuntimeError("invalid input)");
  }
  Pose2D output;
  output.x = convertFromString<double>(parts[0]);
  output.y = convertFromString<double>(parts[1]);
  output.theta = convertFromString<double>(parts[2]);
  return output;
}
}  // namespace BT

namespace {

class MoveBaseAction : public BT::StatefulActionNode {
 public:
  MoveBaseAction(const std::string& name, const BT::NodeConfiguration& config)
      : StatefulActionNode(name, config) {}

  static BT::PortsList providedPorts() {
    return {BT::InputPort<Pose2D>("goal"), BT::OutputPort<int>("steps_done")};
  }

  BT::NodeStatus onStart() override {
    if (!getInput<Pose2D>("goal", goal_)) {
      throw BT::RuntimeError("missing required input [goal]");
    }
    steps_ = 0;
    return BT::NodeStatus::RUNNING;
  }

  BT::NodeStatus onRunning() override {
    steps_++;
    setOutput("steps_done", steps_);
    return steps_ < 3 ? BT::NodeStatus::RUNNING : BT::NodeStatus::SUCCESS;
  }

  void onHalted() override { halted_ = true; }

  Pose2D goal_{};
  int steps_ = 0;
  bool halted_ = false;
};

class CounterNode : public BT::SyncActionNode {
 public:
  CounterNode(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::BidirectionalPort<int>("value", 0, "counter")};
  }
  BT::NodeStatus tick() override {
    BT::Optional<int> value = getInput<int>("value");
    if (!value) {
      return BT::NodeStatus::FAILURE;
    }
    // Direct blackboard access with the entry lock, as user code does it.
    if (auto entry = config().blackboard->getEntry("direct")) {
      std::unique_lock lock(entry->entry_mutex);
      entry->value = BT::Any(*value);
    }
    auto result = setOutput("value", *value + 1);
    return result ? BT::NodeStatus::SUCCESS : BT::NodeStatus::FAILURE;
  }
};

BT::Expected<int> parsePositive(const std::string& text) {
  const int value = BT::convertFromString<int>(text);
  if (value <= 0) {
    return nonstd::make_unexpected(std::string("not positive"));
  }
  return value;
}

}  // namespace

TEST(UserStyle, Tutorial4xProgram_RunsUnchanged) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<MoveBaseAction>("MoveBase");
  factory.registerNodeType<CounterNode>("Counter");
  factory.registerSimpleCondition("BatteryOK", [](BT::TreeNode&) {
    return BT::NodeStatus::SUCCESS;
  });

  static const char* xml_text = R"(
 <root BTCPP_format="4" >
     <BehaviorTree ID="MainTree">
        <Sequence name="root">
            <BatteryOK/>
            <Script code="direct := 0"/>
            <Counter value="{count}"/>
            <MoveBase goal="1;2;3" steps_done="{steps}"/>
            <Counter value="{count}"/>
        </Sequence>
     </BehaviorTree>
 </root>
 )";

  auto blackboard = BT::Blackboard::create();
  blackboard->set("count", 10);
  auto tree = factory.createTreeFromText(xml_text, blackboard);

  std::stringstream printed;
  BT::printTreeRecursively(tree.rootNode(), printed);
  EXPECT_NE(printed.str().find("MoveBase"), std::string::npos);

  BT::NodeStatus status = BT::NodeStatus::IDLE;
  int ticks = 0;
  while (status != BT::NodeStatus::SUCCESS && ticks < 10) {
    status = tree.tickOnce();
    ticks++;
    tree.sleep(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(status, BT::NodeStatus::SUCCESS);
  EXPECT_EQ(ticks, 4);  // onStart, then three onRunning
  EXPECT_EQ(blackboard->get<int>("count"), 12);
  EXPECT_EQ(blackboard->get<int>("steps"), 3);
  EXPECT_EQ(blackboard->get<int>("direct"), 11);

  EXPECT_EQ(*parsePositive("5"), 5);
  EXPECT_EQ(parsePositive("-5").error(), "not positive");
}

TEST(UserStyle, OldNamesAndHelpers_StillExist) {
  BT::NodeConfiguration config;  // the 4.x alias
  config.blackboard = BT::Blackboard::create();
  BT::assignDefaultRemapping<CounterNode>(config);
  CounterNode node("by_hand", config);
  config.blackboard->set("value", 1);
  EXPECT_EQ(node.executeTick(), BT::NodeStatus::SUCCESS);
  EXPECT_EQ(config.blackboard->get<int>("value"), 2);

  EXPECT_EQ(BT::toStr(BT::NodeStatus::RUNNING), "RUNNING");
  EXPECT_EQ(BT::convertFromString<BT::NodeStatus>("FAILURE"), BT::NodeStatus::FAILURE);
  EXPECT_EQ(BT::splitString("a;b", ';').size(), 2u);
  EXPECT_EQ(BT::StrCat("a", std::string("b"), BT::StringView("c")), "abc");
  BT::RuntimeError error("multi ", "part ", std::string("message"));
  EXPECT_STREQ(error.what(), "multi part message");
}

// TimeoutNode is a class, as in 4.x (3.x's was a template): user code names
// it as a type, derives from it, registers and casts to it. It was a
// template with defaulted clock parameters, and all of these failed.
class LoggingTimeout : public BT::TimeoutNode {
 public:
  using BT::TimeoutNode::TimeoutNode;
};
TEST(UserStyle, TimeoutNodeIsAClassAsIn4x) {
  struct Fixture {
    BT::TimeoutNode root{"deadline", 300u};
  } fixture;
  EXPECT_EQ(fixture.root.name(), "deadline");
  EXPECT_EQ(fixture.root.registrationName(), "Timeout");
  BT::NodeConfig config;
  BT::TimeoutNode from_config("limit", config);
  EXPECT_EQ(from_config.name(), "limit");
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<LoggingTimeout>("MyTimeout");
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
           <MyTimeout msec="100"><Timeout msec="50"><AlwaysSuccess/></Timeout></MyTimeout>
         </BehaviorTree></root>)");
  EXPECT_NE(dynamic_cast<LoggingTimeout*>(tree.rootNode()), nullptr);
  EXPECT_EQ(tree.getNodesByPath<BT::TimeoutNode>("*").size(), 2u);
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);
}

// The umbrella header gives every node class, the deprecated ConsumeQueue
// too (it gave none); controls/manual_node.h exists, as 4.x installs it, and
// a ManualSelectorNode, which Canopy does not provide, says so when created.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
TEST(UserStyle, UmbrellaHeaderDeclaresConsumeQueueAndManualSelector) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<BT::ConsumeQueue<int>>("ConsumeQueue");
  factory.registerNodeType<BT::ManualSelectorNode>("ManualSelector");
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
           <ConsumeQueue queue="{q}" popped_item="{item}"><AlwaysSuccess/></ConsumeQueue>
         </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(), BT::NodeStatus::SUCCESS);  // no queue: SUCCESS
  EXPECT_STREQ(BT::ManualSelectorNode::REPEAT_LAST_SELECTION, "repeat_last_selection");
  try {
    (void)factory.createTreeFromText(
        R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
             <ManualSelector repeat_last_selection="true"><AlwaysSuccess/></ManualSelector>
           </BehaviorTree></root>)");
    ADD_FAILURE() << "created";
  } catch (const BT::RuntimeError& error) {
    EXPECT_NE(std::string(error.what()).find("ManualSelectorNode [ManualSelector]: not provided"),
              std::string::npos)
        << error.what();
  }
}
#pragma GCC diagnostic pop

// Helpers of 4.x headers that user code calls directly.
TEST(UserStyle, FourXUtilityHeadersAndSignatures) {
  std::string text = "a";
  BT::StrAppend(&text, "b", std::string("c"));  // the 4.x (abseil) pointer form
  EXPECT_EQ(text, "abc");

  uint8_t small = 0;
  BT::details::convertNumber(200, small);
  EXPECT_EQ(small, 200);
  EXPECT_THROW(BT::details::convertNumber(300, small), std::runtime_error);
  int whole = 0;
  EXPECT_THROW(BT::details::convertNumber(2.5, whole), std::runtime_error);
  BT::details::convertNumber(4.0, whole);
  EXPECT_EQ(whole, 4);
  unsigned positive = 0;
  EXPECT_THROW(BT::details::convertNumber(-1, positive), std::runtime_error);

  const BT::SimpleString word("hello");
  EXPECT_EQ(word.toStdString(), "hello");
  EXPECT_EQ(word.size(), 5u);
  EXPECT_TRUE(word.isSOO());
  EXPECT_FALSE(BT::SimpleString(std::string(40, 'x')).isSOO());
  EXPECT_TRUE(word < BT::SimpleString("world"));

  linb::any value = 5;
  EXPECT_EQ(linb::any_cast<int>(value), 5);

  // 4.x's spellings: SafeAny::SimpleString, SafeAny::details (01 §1).
  const SafeAny::SimpleString same("hello");
  EXPECT_TRUE(same == word);
  int64_t wide = 0;
  SafeAny::details::convertNumber<int, int64_t>(42, wide);
  EXPECT_EQ(wide, 42);

  // expected-lite's member swap, both ways and for the void form.
  BT::Expected<int> good = 1;
  BT::Expected<int> bad = nonstd::make_unexpected(std::string("e"));
  good.swap(bad);
  ASSERT_FALSE(good);
  EXPECT_EQ(good.error(), "e");
  ASSERT_TRUE(bad);
  EXPECT_EQ(*bad, 1);
  good.swap(good);
  EXPECT_EQ(good.error(), "e");
  BT::Result ok;
  BT::Result failed = nonstd::make_unexpected(std::string("f"));
  ok.swap(failed);
  EXPECT_FALSE(ok);
  EXPECT_TRUE(failed);
}

// The blackboard-backup tutorial (4.x t17) includes only the umbrella header
// and prints the JSON it exports: nlohmann::json must be a complete type there.
TEST(UserStyle, ExportedJsonIsUsableWithOnlyTheUmbrellaHeader) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(R"(
    <root BTCPP_format="4"><BehaviorTree ID="Main">
      <Script code="counter := 41; name := 'canopy'"/>
    </BehaviorTree></root>)");
  tree.tickWhileRunning();
  const nlohmann::json exported = BT::ExportTreeToJSON(tree);
  const std::string text = exported.dump(2);
  EXPECT_NE(text.find("\"counter\": 41"), std::string::npos) << text;
  const nlohmann::json board = BT::ExportBlackboardToJSON(*tree.rootBlackboard());
  EXPECT_EQ(board["name"], "canopy");
}

// A user's own `Clock` beside `using namespace BT;` (4.x tutorials start
// with it): Canopy's clock base class was `BT::Clock`, and `Clock::now()`
// was ambiguous. A compile test: this file does not build if it comes back.
using Clock = std::chrono::steady_clock;

namespace {
double secondsSince(Clock::time_point start) {
  using namespace BT;
  return std::chrono::duration<double>(Clock::now() - start).count();
}
}  // namespace

TEST(UserStyle, AUserClockAliasBesideUsingNamespaceBT_Compiles) {
  EXPECT_GE(secondsSince(Clock::now()), 0.0);
}

// Helpers of 4.x's headers that user code and plugins call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
TEST(UserStyle, FourXTraitsConvertersJsonAndEntryMutexExist) {
  static_assert(BT::hasNodeFullCtor<MoveBaseAction>());
  static_assert(!BT::hasNodeNameCtor<MoveBaseAction>());
  static_assert(BT::hasNodeNameCtor<BT::AlwaysSuccessNode>());
  static_assert(BT::IsConvertibleToString<const char*>());
  static_assert(BT::IsConvertibleToString<std::string>());
  static_assert(!BT::IsConvertibleToString<int>());

  BT::StringConvertersMap converters;
  converters[&typeid(int)] = BT::GetAnyFromStringFunctor<int>();
  EXPECT_EQ(converters.at(&typeid(int))("42").cast<int>(), 42);

  // castedType() is the stored representation's type_info, as in 4.x.
  const std::type_info& stored = BT::Any(42).castedType();
  EXPECT_EQ(stored, typeid(int64_t));
  EXPECT_EQ(BT::Any(std::string("x")).castedType(), typeid(std::string));
  EXPECT_EQ(BT::Any().castedType(), typeid(void));
  const std::type_index as_index = BT::Any(1.5f).castedType();
  EXPECT_EQ(as_index, std::type_index(typeid(double)));

  const BT::Expected<std::string> json =
      BT::toJsonString(BT::Any(std::vector<int>{1, 2}));
  ASSERT_TRUE(json.has_value()) << json.error();
  EXPECT_EQ(json.value(), "json:[1,2]");
  const auto none = BT::toJsonString(BT::Any(Pose2D{1, 2, 3}));
  ASSERT_FALSE(none.has_value());
  EXPECT_NE(none.error().find("Pose2D"), std::string::npos) << none.error();

  auto blackboard = BT::Blackboard::create();
  {
    std::unique_lock<std::recursive_mutex> lock(blackboard->entryMutex());
    std::unique_lock<std::recursive_mutex> again(blackboard->entryMutex());  // recursive
    blackboard->set("speed", 3);  // the entries keep their own locks
  }
  EXPECT_EQ(blackboard->get<int>("speed"), 3);
}
#pragma GCC diagnostic pop
