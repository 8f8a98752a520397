// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Issue 6: a steady-state tick allocates nothing. Each case builds one of
// the benchmark trees (same shapes as bench/), ticks it until it is warm,
// then counts the heap allocations of many more ticks on the tick thread.
// Counting, not timing: this fails on the first allocation, on any machine.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"
#include "behaviortree_cpp/loggers/bt_minitrace_logger.h"
#include "behaviortree_cpp/loggers/bt_observer.h"
#if CANOPY_HAS_SQLITE
#include "behaviortree_cpp/loggers/bt_sqlite_logger.h"
#endif
#if CANOPY_HAS_GROOT2
#include "behaviortree_cpp/loggers/groot2_publisher.h"
#endif
#include "counting_allocator.h"

namespace canopy_perf {
struct Goal2 {
  double x = 0;
  double y = 0;
};
}  // namespace canopy_perf

namespace BT {
// Like most user converters: splitString builds a vector of parts.
template <>
canopy_perf::Goal2 convertFromString<canopy_perf::Goal2>(StringView str) {
  const auto parts = splitString(str, ';');
  if (parts.size() != 2) {
    throw RuntimeError("a Goal2 is 'x;y'");
  }
  return {convertFromString<double>(parts[0]), convertFromString<double>(parts[1])};
}
}  // namespace BT

namespace {

using BT::NodeStatus;

class Leaf : public BT::SyncActionNode {
 public:
  Leaf(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

class Failing : public BT::ConditionNode {
 public:
  Failing(const std::string& name, const BT::NodeConfig& config)
      : BT::ConditionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return NodeStatus::FAILURE; }
};

class IntPorts : public BT::SyncActionNode {
 public:
  IntPorts(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("in"), BT::OutputPort<int>("out")};
  }
  NodeStatus tick() override {
    const int value = getInput<int>("in").value();
    return setOutput("out", value + 1) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};

class StringPorts : public BT::SyncActionNode {
 public:
  StringPorts(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<std::string>("in"), BT::OutputPort<std::string>("out")};
  }
  NodeStatus tick() override {
    // Reading into a reused string and writing it back: the entry's string
    // keeps its capacity, so the steady state copies without allocating.
    if (!getInput("in", text_)) {
      return NodeStatus::FAILURE;
    }
    return setOutput("out", text_) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  std::string text_;
};

class DoubleLiteral : public BT::SyncActionNode {
 public:
  DoubleLiteral(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<double>("value")}; }
  NodeStatus tick() override {
    return getInput<double>("value").value() > 0 ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};

// Reads a user type from an entry that holds its text (a SubTree's literal
// port, a SetBlackboard value): parsed when the text changes, not per read.
class GoalReader : public BT::SyncActionNode {
 public:
  GoalReader(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<canopy_perf::Goal2>("goal"), BT::InputPort<int>("count")};
  }
  NodeStatus tick() override {
    const auto goal = getInput<canopy_perf::Goal2>("goal");
    const auto count = getInput<int>("count");
    return goal && count && goal->x < goal->y && *count > 0 ? NodeStatus::SUCCESS
                                                             : NodeStatus::FAILURE;
  }
};

class Busy : public BT::StatefulActionNode {
 public:
  Busy(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return NodeStatus::RUNNING; }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  void onHalted() override {}
};

std::string repeat(const std::string& element, int count) {
  std::string out;
  for (int i = 0; i < count; i++) {
    out += element;
  }
  return out;
}

std::string mainTree(const std::string& body, const std::string& more_trees = "") {
  return R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" +
         body + "</BehaviorTree>" + more_trees + "</root>";
}

struct Case {
  const char* name;
  std::function<std::string()> xml;
  std::function<void(BT::Blackboard&)> prepare = [](BT::Blackboard&) {};
  // Attaches a logger to the tree; it lives as long as the tree.
  std::function<std::shared_ptr<BT::StatusChangeLogger>(BT::Tree&)> observe = [](BT::Tree&) {
    return std::shared_ptr<BT::StatusChangeLogger>();
  };
};

std::string deepTree(int depth) {
  std::string open;
  std::string close;
  for (int i = 0; i < depth; i++) {
    const std::string tag = i % 2 == 0 ? "Inverter" : "ForceSuccess";
    open += "<" + tag + ">";
    close = "</" + tag + ">" + close;
  }
  return open + "<Leaf/>" + close;
}

std::string threeLevelSubtrees() {
  return mainTree(R"(<SubTree ID="L1" x="{a}" y="{b}"/>)",
                  R"(<BehaviorTree ID="L1"><SubTree ID="L2" x="{x}" y="{y}"/></BehaviorTree>
                     <BehaviorTree ID="L2"><SubTree ID="L3" x="{x}" y="{y}"/></BehaviorTree>
                     <BehaviorTree ID="L3"><IntPorts in="{x}" out="{y}"/></BehaviorTree>)");
}

std::filesystem::path tempFile(const std::string& extension) {
  return std::filesystem::temp_directory_path() /
         ("canopy_alloc_test_" + std::to_string(::getpid()) + extension);
}
std::filesystem::path tempLog() { return tempFile(".btlog"); }

std::string hundredLeaves() {
  return mainTree("<Sequence>" + repeat("<Leaf/>", 100) + "</Sequence>");
}

const Case kCases[] = {
    {"sequence", [] { return mainTree("<Sequence>" + repeat("<Leaf/>", 100) + "</Sequence>"); }},
    {"fallback",
     [] { return mainTree("<Fallback>" + repeat("<Failing/>", 100) + "<Leaf/></Fallback>"); }},
    {"reactive_sequence",
     [] {
       return mainTree("<ReactiveSequence>" + repeat("<Leaf/>", 100) + "<Busy/></ReactiveSequence>");
     }},
    {"reactive_fallback",
     [] {
       return mainTree("<ReactiveFallback>" + repeat("<Failing/>", 50) +
                       "<Busy/></ReactiveFallback>");
     }},
    {"sequence_with_memory",
     [] {
       return mainTree("<SequenceWithMemory>" + repeat("<Leaf/>", 20) +
                       "</SequenceWithMemory>");
     }},
    {"deep", [] { return mainTree(deepTree(100)); }},
    {"parallel",
     [] {
       return mainTree(R"(<Parallel success_count="-1" failure_count="1">)" +
                       repeat("<Leaf/>", 100) + "</Parallel>");
     }},
    {"parallel_all",
     [] { return mainTree("<ParallelAll>" + repeat("<Leaf/>", 50) + "</ParallelAll>"); }},
    {"repeat_retry",
     [] {
       return mainTree(R"(<Repeat num_cycles="3"><RetryUntilSuccessful num_attempts="2">
                            <Leaf/></RetryUntilSuccessful></Repeat>)");
     }},
    // A timer armed and cancelled on every tick: the timer service reuses
    // its container nodes.
    {"timeout_rearmed", [] { return mainTree(R"(<Timeout msec="1000"><Leaf/></Timeout>)"); }},
    {"port_int",
     [] { return mainTree("<Sequence>" + repeat(R"(<IntPorts in="{a}" out="{b}"/>)", 10) +
                          "</Sequence>"); },
     [](BT::Blackboard& bb) {
       bb.set("a", 1);
       bb.set("b", 0);
     }},
    {"port_string64",
     [] { return mainTree(R"(<Sequence><StringPorts in="{s}" out="{t}"/></Sequence>)"); },
     [](BT::Blackboard& bb) {
       bb.set("s", std::string(64, 'x'));
       bb.set("t", std::string());
     }},
    {"port_double_literal",
     [] { return mainTree(R"(<Sequence><DoubleLiteral value="3.25"/></Sequence>)"); }},
    {"port_subtree3", threeLevelSubtrees,
     [](BT::Blackboard& bb) {
       bb.set("a", 1);
       bb.set("b", 0);
     }},
    {"script_assign", [] { return mainTree(R"(<Script code="a := a + 1"/>)"); },
     [](BT::Blackboard& bb) { bb.set("a", 0); }},
    {"script_derive", [] { return mainTree(R"(<Script code="z := a * 2"/>)"); },
     [](BT::Blackboard& bb) {
       bb.set("a", 21);
       bb.set("z", 0.5);
     }},
    {"script_condition",
     [] { return mainTree(R"(<ScriptCondition code="a > 10 &amp;&amp; b != 'x'"/>)"); },
     [](BT::Blackboard& bb) {
       bb.set("a", 20);
       bb.set("b", std::string("y"));
     }},
    {"skipif_false",
     [] { return mainTree(R"(<Sequence><Leaf _skipIf="a > 100"/></Sequence>)"); },
     [](BT::Blackboard& bb) { bb.set("a", 1); }},
    {"skipif_true",
     [] { return mainTree(R"(<Sequence><Leaf/><Leaf _skipIf="a > 0"/></Sequence>)"); },
     [](BT::Blackboard& bb) { bb.set("a", 1); }},
    {"post_conditions",
     [] {
       return mainTree(R"(<Sequence><Leaf _onSuccess="n += 1" _post="m := n * 2"/></Sequence>)");
     },
     [](BT::Blackboard& bb) {
       bb.set("n", 0);
       bb.set("m", 0);
     }},
    // Texts longer than the short-string buffer, as real trees have them: a
    // copy per tick of any of them allocated (and so did the error text of
    // the case_3 the Switch leaves out).
    {"precondition_long_script",
     [] {
       return mainTree(R"(<Precondition if="battery_level &gt; 20" else="FAILURE">
                            <Leaf/></Precondition>)");
     },
     [](BT::Blackboard& bb) { bb.set("battery_level", 50); }},
    {"switch_long_texts",
     [] {
       return mainTree(R"(<Switch3 variable="{mission_state}" case_1="WAITING_FOR_GOAL"
                            case_2="NAVIGATING_TO_GOAL"><Leaf/><Leaf/><Leaf/><Leaf/></Switch3>)");
     },
     [](BT::Blackboard& bb) { bb.set("mission_state", std::string("NAVIGATING_TO_GOAL")); }},
    {"set_and_unset_long_keys",
     [] {
       return mainTree(R"(<Sequence>
           <SetBlackboard value="1" output_key="navigation_goal_index"/>
           <SetBlackboard value="{navigation_goal_index}" output_key="navigation_copy_index"/>
           <UnsetBlackboard key="navigation_entry_never_set"/></Sequence>)");
     }},
    // A long text written into a string entry, typed and untyped: the
    // literal was copied into an Any and that Any again into the entry.
    {"set_long_literal_text",
     [] {
       return mainTree(R"(<Sequence>
           <SetBlackboard value="waiting for the docking station" output_key="status_text"/>
           <SetBlackboard value="waiting for the charging station" output_key="@plain"/>
           </Sequence>)");
     },
     [](BT::Blackboard& bb) {
       bb.set("status_text", std::string("idle"));
       bb.createEntry("plain", BT::TypeInfo());
     }},
    {"script_long_string_copy", [] { return mainTree(R"(<Script code="copy := text"/>)"); },
     [](BT::Blackboard& bb) {
       bb.set("text", std::string(64, 'x'));
       bb.set("copy", std::string(64, 'y'));
     }},
    // Scripts that build a text longer than the short-string buffer from a
    // text, a number, several parts: each `..` built its result in a new
    // string. (A number on the left, `n .. ' long text'`, still allocates
    // once: its stack slot held a number, so there is no buffer to reuse.)
    {"script_long_concatenation",
     [] {
       return mainTree(R"(<Sequence>
           <Script code="message := 'moving to the charging station ' .. target"/>
           <Script code="report := 'obstacles seen around the robot: ' .. count"/>
           <Script code="both := 'from ' .. target .. ' to ' .. other .. ' and back again'"/>
           </Sequence>)");
     },
     [](BT::Blackboard& bb) {
       bb.set("target", std::string("number 7 in the east wing"));
       bb.set("other", std::string("the west wing"));
       bb.set("count", 12);
       bb.set("message", std::string());
       bb.set("report", std::string());
       bb.set("both", std::string());
     }},
    // A loop over a literal queue, and over a vector entry: each loop start
    // copied the queue into a new shared deque (3 allocations); an empty
    // vector entry did that on every tick.
    {"loop_int_literal",
     [] {
       return mainTree(R"(<Sequence><LoopInt queue="1;2;3" value="{item}"><Leaf/></LoopInt>
                            <Leaf/></Sequence>)");
     }},
    {"loop_double_vector_entry",
     [] {
       return mainTree(R"(<Sequence><LoopDouble queue="{values}" value="{item}"><Leaf/>
                            </LoopDouble><LoopDouble queue="{none}" value="{item}"><Leaf/>
                            </LoopDouble></Sequence>)");
     },
     [](BT::Blackboard& bb) {
       bb.set("values", std::vector<double>{0.5, 1.5, 2.5, 3.5});
       bb.set("none", std::vector<double>{});
       bb.set("item", 0.0);
     }},
    // A loop over an entry holding the queue's text: each loop start parsed
    // it into a temporary deque and a vector of its parts (4 allocations).
    {"loop_over_string_entries",
     [] {
       return mainTree(R"(<Sequence><LoopInt queue="{numbers}" value="{n}"><Leaf/></LoopInt>
                            <LoopString queue="{words}" value="{word}"><Leaf/></LoopString>
                            </Sequence>)");
     },
     [](BT::Blackboard& bb) {
       bb.set("numbers", std::string("1;2;3"));
       bb.set("words", std::string("left;right;;up"));
       bb.set("n", 0);
       bb.set("word", std::string());
     }},
    // Items longer than the short-string buffer: each item was copied out of
    // the loop's queue before it was written, and the copy of a vector entry
    // or the text's items were made afresh at each loop start.
    {"loop_over_long_strings",
     [] {
       return mainTree(R"(<Sequence>
           <LoopString queue="go to the kitchen door;go to the living room" value="{step}">
             <Leaf/></LoopString>
           <LoopString queue="{plan}" value="{step}"><Leaf/></LoopString>
           <LoopString queue="{plan_text}" value="{step}"><Leaf/></LoopString></Sequence>)");
     },
     [](BT::Blackboard& bb) {
       bb.set("plan", std::vector<std::string>{"open the gripper of the left arm",
                                               "close the gripper of the left arm"});
       bb.set("plan_text", std::string("wait for the operator's signal;wait again, longer"));
       bb.set("step", std::string());
     }},
    {"user_type_from_string_entry",
     [] {
       return mainTree(R"(<SubTree ID="Go" target="1.5;2.5" count="3"/>)",
                       R"(<BehaviorTree ID="Go"><GoalReader goal="{target}" count="{count}"/>
                          </BehaviorTree>)");
     }},
    {"tree_observer",
     [] { return mainTree("<Sequence>" + repeat("<Leaf/>", 100) + "</Sequence>"); },
     [](BT::Blackboard&) {},
     [](BT::Tree& tree) {
       return std::shared_ptr<BT::StatusChangeLogger>(std::make_shared<BT::TreeObserver>(tree));
     }},
    {"file_logger2",
     [] { return mainTree("<Sequence>" + repeat("<Leaf/>", 100) + "</Sequence>"); },
     [](BT::Blackboard&) {},
     [](BT::Tree& tree) {
       return std::shared_ptr<BT::StatusChangeLogger>(
           std::make_shared<BT::FileLogger2>(tree, tempLog()));
     }},
    {"minitrace_logger", hundredLeaves, [](BT::Blackboard&) {},
     [](BT::Tree& tree) {
       return std::shared_ptr<BT::StatusChangeLogger>(
           std::make_shared<BT::MinitraceLogger>(tree, tempFile(".json").c_str()));
     }},
#if CANOPY_HAS_SQLITE
    {"sqlite_logger", hundredLeaves, [](BT::Blackboard&) {},
     [](BT::Tree& tree) {
       return std::shared_ptr<BT::StatusChangeLogger>(
           std::make_shared<BT::SqliteLogger>(tree, tempFile(".db3")));
     }},
#endif
#if CANOPY_HAS_GROOT2
    {"groot2_publisher", hundredLeaves, [](BT::Blackboard&) {},
     [](BT::Tree& tree) {
       // A port of its own: other test binaries may run at the same time.
       const unsigned port = 21000 + static_cast<unsigned>(::getpid() % 5000) * 2;
       return std::shared_ptr<BT::StatusChangeLogger>(
           std::make_shared<BT::Groot2Publisher>(tree, port));
     }},
#endif
};

// gtest prints a failing parameter with this instead of its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class SteadyStateTick : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    factory.registerNodeType<Leaf>("Leaf");
    factory.registerNodeType<Failing>("Failing");
    factory.registerNodeType<IntPorts>("IntPorts");
    factory.registerNodeType<StringPorts>("StringPorts");
    factory.registerNodeType<DoubleLiteral>("DoubleLiteral");
    factory.registerNodeType<Busy>("Busy");
    factory.registerNodeType<GoalReader>("GoalReader");
  }
  void TearDown() override {
    for (const char* extension : {".btlog", ".json", ".db3"}) {
      std::filesystem::remove(tempFile(extension));
    }
  }

  BT::BehaviorTreeFactory factory;
};

TEST_P(SteadyStateTick, AllocatesNothing) {
  const Case& c = GetParam();
  auto blackboard = BT::Blackboard::create();
  c.prepare(*blackboard);
  BT::Tree tree = factory.createTreeFromText(c.xml(), blackboard);
  const auto logger = c.observe(tree);

  // Rounds of five ticks; after each round a logger's records are written
  // out (not counted: the writer thread's work, done here so that a batch
  // never holds more than one round). The warm-up rounds fill first-use
  // caches and let the buffers reach the size of a round: the log queues
  // then never grow again (loggers/record_queue.h).
  NodeStatus last = NodeStatus::IDLE;
  const auto round = [&] {
    for (int i = 0; i < 5; i++) {
      last = tree.tickExactlyOnce();
    }
  };
  for (int i = 0; i < 40; i++) {
    round();
    if (logger) {
      logger->flush();
    }
  }
  ASSERT_NE(last, NodeStatus::IDLE);
  canopy_test::AllocationCount counted;
  for (int i = 0; i < 100; i++) {
    const auto in_round = canopy_test::countAllocations(round);
    counted.allocations += in_round.allocations;
    counted.bytes += in_round.bytes;
    if (logger) {
      logger->flush();
    }
  }
  EXPECT_EQ(counted.allocations, 0u) << c.name << ": " << counted.bytes << " bytes in "
                                     << counted.allocations << " allocations over 500 ticks";
  EXPECT_TRUE(last == NodeStatus::SUCCESS || last == NodeStatus::FAILURE ||
              last == NodeStatus::RUNNING);
}

namespace {
struct Pose7 {  // larger than Any's inline buffer: stored on the heap
  double values[7] = {};
};
class WritesPose : public BT::SyncActionNode {
 public:
  WritesPose(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::OutputPort<Pose7>("pose")}; }
  NodeStatus tick() override {
    pose_.values[0] += 1;
    return setOutput("pose", pose_) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
  Pose7 pose_;
};
}  // namespace

// setOutput(key, const T&) of a heap-stored T must copy the value once (the
// API hands it over by reference); the copy is then moved into the entry.
// The entry's assignment copied it a second time (4.10 makes one).
TEST(SteadyStateTickOfAHeapValue, SetOutputCopiesTheValueOnce) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<WritesPose>("WritesPose");
  auto tree = factory.createTreeFromText(mainTree(R"(<WritesPose pose="{pose}"/>)"));
  for (int i = 0; i < 20; i++) {
    tree.tickExactlyOnce();
  }
  const auto counted = canopy_test::countAllocations([&] {
    for (int i = 0; i < 100; i++) {
      tree.tickExactlyOnce();
    }
  });
  EXPECT_EQ(counted.allocations, 100u);
  EXPECT_EQ(tree.rootBlackboard()->get<Pose7>("pose").values[0], 120.0);
}

// The counter itself works: otherwise every case above passes trivially.
// A mock whose status is a script naming a status: the table of status
// names was copied from the node's enums at every completion.
TEST(SteadyStateTickOfATestNode, StatusScriptAllocatesNothing) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Leaf>("Leaf");
  BT::TestNodeConfig mock;
  mock.return_status_script = "SUCCESS";
  factory.addSubstitutionRule("mocked", mock);
  auto tree = factory.createTreeFromText(mainTree(R"(<Sequence><Leaf name="mocked"/>
                                                     <Leaf/></Sequence>)"));
  for (int i = 0; i < 20; i++) {
    ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  }
  const auto counted = canopy_test::countAllocations([&] {
    for (int i = 0; i < 100; i++) {
      tree.tickExactlyOnce();
    }
  });
  EXPECT_EQ(counted.allocations, 0u) << counted.bytes << " bytes";
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST(CountingAllocator, SeesAnAllocation) {
  const auto counted = canopy_test::countAllocations([] {
    auto value = std::make_unique<std::string>(100, 'x');
    EXPECT_EQ(value->size(), 100u);
  });
  EXPECT_GE(counted.allocations, 2u);  // the unique_ptr's string and its buffer
  EXPECT_GE(counted.bytes, 100u);
}

TEST(CountingAllocator, SeesATreeThatAllocates) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<Script code="s := s .. 'abc'"/>)"));
  tree.rootBlackboard()->set("s", std::string());
  tree.tickExactlyOnce();
  const auto counted = canopy_test::countAllocations([&] {
    for (int i = 0; i < 200; i++) {
      tree.tickExactlyOnce();  // a growing string must reallocate now and then
    }
  });
  EXPECT_GT(counted.allocations, 0u);
}

INSTANTIATE_TEST_SUITE_P(BenchmarkTrees, SteadyStateTick, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
