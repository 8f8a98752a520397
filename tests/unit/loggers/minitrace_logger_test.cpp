// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// MinitraceLogger writes a Chrome trace-event JSON file: it parses, RUNNING
// periods are B/E pairs, nodes that complete at once are instants.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <thread>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_minitrace_logger.h"
#include "file_size_limit.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

std::string tempJson(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "_" + std::to_string(::getpid()) + ".json"))
      .string();
}

nlohmann::json load(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(MinitraceLogger, WritesParsableTraceEventsWithPhasesPerTransition) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence name="seq">
      <AsyncAction name="slow"/>
      <SyncAction name="quick &quot;q&quot; \ name"/>
    </Sequence>)"));
  auto* slow = canopy_test::findNode<canopy_test::AsyncAction>(tree, "slow");
  const std::string path = tempJson("trace");
  {
    BT::MinitraceLogger logger(tree, path.c_str());
    tree.tickOnce();  // seq B, slow B
    slow->result = NodeStatus::SUCCESS;
    tree.tickOnce();  // slow E, quick I, seq E
  }
  const auto trace = load(path);
  ASSERT_TRUE(trace.contains("traceEvents"));
  const auto& events = trace["traceEvents"];
  std::vector<std::string> seen;
  int64_t last_ts = -1;
  for (const auto& event : events) {
    seen.push_back(event["name"].get<std::string>() + ":" +
                   event["ph"].get<std::string>() + ":" +
                   event["cat"].get<std::string>());
    EXPECT_EQ(event["pid"].get<int>(), ::getpid());
    EXPECT_TRUE(event["tid"].is_number_integer());
    EXPECT_TRUE(event["args"].is_object());
    const auto ts = event["ts"].get<int64_t>();
    EXPECT_GE(ts, last_ts);
    last_ts = ts;
  }
  const std::vector<std::string> expected = {
      "seq:B:Control", "slow:B:Action", "slow:E:Action", "quick \"q\" \\ name:I:Action",
      "seq:E:Control"};
  EXPECT_EQ(seen, expected);
  std::filesystem::remove(path);
}

// A backlog larger than one write chunk (64 KiB of text): every event is in
// the file once, in order, and the file still parses.
TEST(MinitraceLogger, ABacklogOfManyChunksIsWrittenWhole) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  std::string leaves;
  for (int i = 0; i < 50; i++) {
    leaves += "<SyncAction name=\"leaf_" + std::to_string(i) + "\"/>";
  }
  auto tree = factory.createTreeFromText(mainTree("<Sequence name=\"seq\">" + leaves + "</Sequence>"));
  const std::string path = tempJson("trace_backlog");
  constexpr int kTicks = 200;  // 52 events per tick, about 100 bytes each: 1 MB
  {
    BT::MinitraceLogger logger(tree, path.c_str());
    for (int i = 0; i < kTicks; i++) {
      tree.tickOnce();
    }
  }
  const auto trace = load(path);
  const auto& events = trace["traceEvents"];
  ASSERT_EQ(events.size(), size_t(kTicks) * 52);
  for (int tick = 0; tick < kTicks; tick++) {
    const auto& first = events[size_t(tick) * 52];
    const auto& leaf = events[size_t(tick) * 52 + 1 + 49];
    ASSERT_EQ(first["name"], "seq");
    ASSERT_EQ(first["ph"], "B");
    ASSERT_EQ(leaf["name"], "leaf_49");
  }
  std::filesystem::remove(path);
}

TEST(MinitraceLogger, FileHasTheSpecsFrameAndEmptyTraceIsValid) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  const std::string path = tempJson("empty");
  { BT::MinitraceLogger logger(tree, path.c_str()); }
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)),
                         std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "{\"traceEvents\":[\n\n]}\n");
  EXPECT_TRUE(load(path)["traceEvents"].empty());
  std::filesystem::remove(path);
}

// As FileLogger2: a file another logger writes is refused, not truncated
// under it (the first trace then had a hole of NUL bytes and did not parse).
TEST(MinitraceLogger, ASecondLoggerOnTheSameFile_IsRefusedAndTheFirstTraceParses) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  const std::string path = tempJson("shared");
  {
    BT::MinitraceLogger first(tree, path.c_str());
    tree.tickOnce();
    try {
      BT::MinitraceLogger second(tree, path.c_str());
      FAIL() << "no exception";
    } catch (const BT::RuntimeError& err) {
      EXPECT_EQ(std::string(err.what()),
                "MinitraceLogger: cannot open file [" + path +
                    "]: another logger is writing it (it holds a lock on the file)");
    }
    tree.tickOnce();
  }
  const nlohmann::json trace = load(path);
  EXPECT_EQ(trace["traceEvents"].size(), 2u)
      << trace.dump();  // one instant event per tick
  std::filesystem::remove(path);
}

// The lock is taken on regular files only: loggers may share /dev/null.
TEST(MinitraceLogger, TwoLoggersMayShareAFileThatIsNotRegular) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  BT::MinitraceLogger first(tree, "/dev/null");
  EXPECT_NO_THROW(BT::MinitraceLogger(tree, "/dev/null"));
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
}

TEST(MinitraceLogger, UnwritablePathThrowsNamingItAndTheReason) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  try {
    BT::MinitraceLogger logger(tree, "/nonexistent-dir/t.json");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(),
                 "MinitraceLogger: cannot open file [/nonexistent-dir/t.json]: "
                 "No such file or directory");
  }
}

// An empty tree is refused before the open, which would truncate the file.
TEST(MinitraceLogger, AnEmptyTreeIsRefusedAndTheFileIsLeftAsItWas) {
  const std::string path = tempJson("empty_tree");
  {
    std::ofstream out(path);
    out << "an earlier trace";
  }
  EXPECT_THROW(BT::MinitraceLogger(BT::Tree{}, path.c_str()), BT::LogicError);
  std::ifstream in(path);
  EXPECT_EQ(
      std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()),
      "an earlier trace");
  std::filesystem::remove(path);
}

// A halted node's slice ends (RUNNING -> IDLE writes "E"): 4.x wrote nothing
// there, so the viewer closed the open slice with the parent's end, and
// every later slice was drawn one level off.
TEST(MinitraceLogger, AHaltedNodeEndsItsSlice_BeginsAndEndsNest) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence name="seq">
      <AsyncAction name="slow"/>
    </Sequence>)"));
  const std::string path = tempJson("halted");
  {
    BT::MinitraceLogger logger(tree, path.c_str());
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
    tree.haltTree();
  }
  const nlohmann::json trace = load(path);
  std::vector<std::string> events;
  for (const auto& event : trace["traceEvents"]) {
    events.push_back(event["ph"].get<std::string>() + " " +
                     event["name"].get<std::string>());
  }
  EXPECT_EQ(events, (std::vector<std::string>{"B seq", "B slow", "E slow", "E seq"}));
  std::filesystem::remove(path);
}

// A disk that fills up while the tree runs is reported on stderr, naming the
// file; nothing is written after the failure (no closing "]}": the trace is
// cut where the disk filled, which is said rather than silent).
TEST(MinitraceLogger, ADiskThatFillsUp_IsReportedNamingTheFile) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><AlwaysSuccess/><AlwaysSuccess/><AlwaysFailure/></Sequence>)"));
  const std::string path = tempJson("filling");
  struct RemovedAtExit {
    std::string path;
    ~RemovedAtExit() { std::remove(path.c_str()); }
  } removed{path};
  testing::internal::CaptureStderr();
  {
    BT::MinitraceLogger logger(tree, path.c_str());
    const canopy_test::FileSizeLimit limit(20000);
    for (int round = 0; round < 2000; round++) {
      tree.tickOnce();
    }
    logger.flush();
  }
  const std::string errors = testing::internal::GetCapturedStderr();
  EXPECT_NE(errors.find("MinitraceLogger: cannot write the file '" + path + "'"),
            std::string::npos)
      << errors;
  EXPECT_NE(errors.find("MinitraceLogger: events not written to '" + path + "': "),
            std::string::npos)
      << errors;
  std::ifstream in(path);
  const std::string written{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(written.rfind("{\"traceEvents\":[\n", 0), 0u);
  EXPECT_EQ(written.find("]}"), std::string::npos);
}

TEST(MinitraceLogger, ANodeNameThatIsNotUtf8IsWrittenWithReplacementCharacters) {
  // A node built by hand may have any bytes in its name; nlohmann's dump()
  // threw on them, out of the logger's constructor.
  BT::Tree tree;
  auto subtree = std::make_shared<BT::Tree::Subtree>();
  subtree->blackboard = BT::Blackboard::create();
  subtree->nodes.push_back(std::make_shared<BT::AlwaysSuccessNode>("caf\xE9"));
  tree.subtrees.push_back(subtree);
  tree.initialize();
  const std::string path = tempJson("trace_utf8");
  {
    BT::MinitraceLogger logger(tree, path.c_str());
    EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  }
  const auto trace = load(path);  // valid JSON, so valid UTF-8
  ASSERT_FALSE(trace["traceEvents"].empty());
  EXPECT_EQ(trace["traceEvents"][0]["name"].get<std::string>(), "caf\xEF\xBF\xBD");
  std::filesystem::remove(path);
}

TEST(MinitraceLogger, AttachedWhileAnotherThreadTicks_EveryTimeIsRelativeToTheStart) {
  // The trace's time 0 was stored after the subscription: a transition on the
  // ticking thread in between was written with the absolute time (and raced
  // with the store).
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Repeat num_cycles="-1"><Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence></Repeat>)"));
  std::atomic<bool> stop{false};
  std::thread ticker([&] {
    while (!stop) {
      tree.tickExactlyOnce();
    }
  });
  const std::string path = tempJson("attach_live");
  int files_with_absolute_times = 0;
  for (int round = 0; round < 40; round++) {
    { BT::MinitraceLogger logger(tree, path.c_str()); }
    const nlohmann::json trace = load(path);
    for (const auto& event : trace["traceEvents"]) {
      if (std::llabs(event["ts"].get<int64_t>()) > 1000000000LL) {  // > 1000 s
        files_with_absolute_times++;
        break;
      }
    }
  }
  stop = true;
  ticker.join();
  std::filesystem::remove(path);
  EXPECT_EQ(files_with_absolute_times, 0);
}
