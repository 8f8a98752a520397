// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// StatusChangeLogger (filtering, timestamps, several loggers on one tree,
// teardown), TreeObserver statistics and the StdCoutLogger line format.
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_cout_logger.h"
#include "behaviortree_cpp/loggers/bt_observer.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

struct Transition {
  std::string name;
  NodeStatus prev;
  NodeStatus status;
  BT::Duration timestamp;
};

class RecordingLogger : public BT::StatusChangeLogger {
 public:
  explicit RecordingLogger(const BT::Tree& tree) : StatusChangeLogger(tree.rootNode()) {}
  ~RecordingLogger() override { unsubscribeFromTreeChanges(); }
  void callback(BT::Duration timestamp, const BT::TreeNode& node, NodeStatus prev,
                NodeStatus status) override {
    transitions.push_back({node.name(), prev, status, timestamp});
  }
  void flush() override { flushes++; }
  std::vector<Transition> transitions;
  int flushes = 0;
};

const char* kTwoActions = R"(
  <Sequence name="seq">
    <SyncAction name="a"/>
    <SyncAction name="b"/>
  </Sequence>)";

BT::Tree makeTree(BT::BehaviorTreeFactory& factory, const std::string& body) {
  canopy_test::registerTestNodes(factory);
  return factory.createTreeFromText(mainTree(body));
}

// What `run` printed on std::cout (restored even if `run` throws).
template <typename Run>
std::string coutOf(Run&& run) {
  std::ostringstream captured;
  struct Restore {
    std::streambuf* previous;
    ~Restore() { std::cout.rdbuf(previous); }
  } restore{std::cout.rdbuf(captured.rdbuf())};
  run();
  return captured.str();
}

}  // namespace

TEST(StatusChangeLogger, SeesEveryTransitionInOrder_IdleIncludedByDefault) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, kTwoActions);
  RecordingLogger logger(tree);
  EXPECT_TRUE(logger.showsTransitionToIdle());
  EXPECT_TRUE(logger.enabled());
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);

  std::vector<std::string> seen;
  for (const auto& t : logger.transitions) {
    seen.push_back(t.name + ":" + BT::toStr(t.prev) + "->" + BT::toStr(t.status));
  }
  const std::vector<std::string> expected = {
      "seq:IDLE->RUNNING", "a:IDLE->SUCCESS",      "b:IDLE->SUCCESS",  "a:SUCCESS->IDLE",
      "b:SUCCESS->IDLE",   "seq:RUNNING->SUCCESS", "seq:SUCCESS->IDLE"};
  EXPECT_EQ(seen, expected);
}

TEST(StatusChangeLogger, TransitionsToIdleCanBeHidden) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, kTwoActions);
  RecordingLogger logger(tree);
  logger.enableTransitionToIdle(false);
  tree.tickOnce();
  ASSERT_EQ(logger.transitions.size(), 4u);
  for (const auto& t : logger.transitions) {
    EXPECT_NE(t.status, NodeStatus::IDLE) << t.name;
  }
}

TEST(StatusChangeLogger, DisabledLoggerSeesNothingUntilEnabledAgain) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, kTwoActions);
  RecordingLogger logger(tree);
  logger.setEnabled(false);
  tree.tickOnce();
  EXPECT_TRUE(logger.transitions.empty());
  logger.setEnabled(true);
  tree.tickOnce();
  EXPECT_EQ(logger.transitions.size(), 7u);
}

TEST(StatusChangeLogger, SeveralLoggersOnOneTreeEachSeeEverything) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, kTwoActions);
  RecordingLogger first(tree);
  RecordingLogger second(tree);
  {
    RecordingLogger third(tree);
    tree.tickOnce();
    EXPECT_EQ(third.transitions.size(), 7u);
  }
  tree.tickOnce();  // the destroyed logger is no longer called
  EXPECT_EQ(first.transitions.size(), 14u);
  EXPECT_EQ(second.transitions.size(), 14u);
}

TEST(StatusChangeLogger, CoversTheNodesOfSubtrees) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><SubTree ID="Sub" name="inner"/></Sequence>)",
               R"(<BehaviorTree ID="Sub"><SyncAction name="deep"/></BehaviorTree>)"));
  RecordingLogger logger(tree);
  tree.tickOnce();
  bool saw_deep = false;
  for (const auto& t : logger.transitions) {
    saw_deep = saw_deep || (t.name == "deep" && t.status == NodeStatus::SUCCESS);
  }
  EXPECT_TRUE(saw_deep);
}

TEST(StatusChangeLogger, RelativeTimestampsStartNearZero_AbsoluteOnesNearNow) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, kTwoActions);
  RecordingLogger logger(tree);
  logger.setTimestampType(BT::TimestampType::relative);
  tree.tickOnce();
  logger.setTimestampType(BT::TimestampType::absolute);
  tree.tickOnce();
  ASSERT_EQ(logger.transitions.size(), 14u);
  const auto relative = logger.transitions.front().timestamp;
  EXPECT_GE(relative.count(), 0);
  EXPECT_LT(relative, std::chrono::seconds(60));
  const auto absolute = logger.transitions.back().timestamp;
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  EXPECT_LT(std::chrono::abs(now - absolute), std::chrono::seconds(60));
  // within one logger, time never goes backwards
  for (size_t i = 8; i < logger.transitions.size(); i++) {
    EXPECT_LE(logger.transitions[i - 1].timestamp, logger.transitions[i].timestamp);
  }
}

TEST(StatusChangeLogger, LoggerOutlivingItsTree_IsNotCalledAndDestroysCleanly) {
  auto logger = std::unique_ptr<RecordingLogger>();
  {
    BT::BehaviorTreeFactory factory;
    auto tree = makeTree(factory, kTwoActions);
    logger = std::make_unique<RecordingLogger>(tree);
    tree.tickOnce();
  }
  EXPECT_EQ(logger->transitions.size(), 7u);
  logger.reset();  // must not touch the destroyed nodes (ASan checks it)
}

TEST(TreeObserver, CountsResultsPerNode) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, R"(
    <Fallback name="root">
      <TestCondition name="cond"/>
      <SyncAction name="act"/>
    </Fallback>)");
  auto* cond = canopy_test::findNode<canopy_test::TestCondition>(tree, "cond");
  BT::TreeObserver observer(tree);
  cond->result = NodeStatus::FAILURE;
  tree.tickOnce();
  tree.tickOnce();
  cond->result = NodeStatus::SUCCESS;
  tree.tickOnce();

  const auto& cond_stats = observer.getStatistics("cond");
  EXPECT_EQ(cond_stats.failure_count, 2u);
  EXPECT_EQ(cond_stats.success_count, 1u);
  EXPECT_EQ(cond_stats.transitions_count, 3u);
  EXPECT_EQ(cond_stats.last_result, NodeStatus::SUCCESS);
  EXPECT_EQ(cond_stats.current_status, NodeStatus::IDLE);

  const auto act_uid = observer.pathToUID().at("act");
  const auto& act_stats = observer.getStatistics(act_uid);
  EXPECT_EQ(act_stats.success_count, 2u);
  EXPECT_EQ(act_stats.failure_count, 0u);
  EXPECT_EQ(observer.uidToPath().at(act_uid), "act");
  EXPECT_EQ(observer.statistics().size(), 3u);
  EXPECT_GT(act_stats.last_timestamp.count(), 0);

  observer.resetStatistics();
  EXPECT_EQ(observer.getStatistics("cond").transitions_count, 0u);
  EXPECT_EQ(observer.getStatistics("cond").last_result, NodeStatus::IDLE);
}

TEST(TreeObserver, UnknownPathOrUidThrowsTheSpecsMessages) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, kTwoActions);
  BT::TreeObserver observer(tree);
  try {
    (void)observer.getStatistics("nope");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(), "TreeObserver::getStatistics: Invalid pattern");
  }
  try {
    (void)observer.getStatistics(uint16_t(999));
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(), "TreeObserver::getStatistics: Invalid UID");
  }
}

TEST(TreeObserver, FullPathsOfSubtreeNodesAndUnnamedNodes) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><SubTree ID="Sub" name="inner"/><AlwaysSuccess/></Sequence>)",
               R"(<BehaviorTree ID="Sub"><SyncAction name="deep"/></BehaviorTree>)"));
  BT::TreeObserver observer(tree);
  tree.tickOnce();
  EXPECT_EQ(observer.getStatistics("inner/deep").success_count, 1u);
  EXPECT_EQ(observer.getStatistics("AlwaysSuccess::4").success_count, 1u);
  EXPECT_EQ(observer.getStatistics("Sequence::1").success_count, 1u);
}

TEST(StdCoutLogger, PrintsTheSpecsLineFormat) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, R"(<SyncAction name="a"/>)");
  const std::string out = coutOf([&] {
    BT::StdCoutLogger logger(tree);
    tree.tickOnce();
    logger.flush();
  });
  // "[<seconds with 3 decimals>]: a" + 24 spaces + " " + colored statuses
  const std::string idle = "\x1b[36mIDLE\x1b[0m";
  const std::string success = "\x1b[32mSUCCESS\x1b[0m";
  const std::string line1 =
      "]: a" + std::string(24, ' ') + " " + idle + " -> " + success + "\n";
  const std::string line2 =
      "]: a" + std::string(24, ' ') + " " + success + " -> " + idle + "\n";
  ASSERT_EQ(out.front(), '[');
  EXPECT_NE(out.find(line1), std::string::npos) << out;
  EXPECT_NE(out.find(line2), std::string::npos) << out;
  const auto dot = out.find('.');
  ASSERT_NE(dot, std::string::npos);
  EXPECT_EQ(out.substr(dot + 4, 2), "]:");  // three decimals
}

TEST(StdCoutLogger, LongNamesGetNoPadding) {
  BT::BehaviorTreeFactory factory;
  const std::string name(30, 'n');
  auto tree = makeTree(factory, "<SyncAction name=\"" + name + "\"/>");
  const std::string out = coutOf([&] {
    BT::StdCoutLogger logger(tree);
    tree.tickOnce();
  });
  EXPECT_NE(out.find("]: " + name + " \x1b[36mIDLE"), std::string::npos) << out;
}

TEST(StdCoutLogger, TimeStampsAreSecondsRoundedToTheMillisecond) {
  BT::BehaviorTreeFactory factory;
  auto tree = makeTree(factory, R"(<SyncAction name="a"/>)");
  const std::string out = coutOf([&] {
    BT::StdCoutLogger logger(tree);
    logger.setEnabled(false);  // only the direct calls below print
    const BT::TreeNode& node = *tree.rootNode();
    using std::chrono::nanoseconds;
    for (const int64_t ns : {int64_t(0), int64_t(1'234'567'890), int64_t(999'999'999),
                             int64_t(42'000'499'999), int64_t(-1'500'000),
                             int64_t(1'000'500'000)}) {
      logger.callback(nanoseconds(ns), node, NodeStatus::IDLE, NodeStatus::RUNNING);
    }
  });
  std::vector<std::string> stamps;
  std::istringstream lines(out);
  for (std::string text; std::getline(lines, text);) {
    stamps.push_back(text.substr(0, text.find(']') + 1));
  }
  // 12 §3's printf("%.3f") of the seconds as a double: 1.0005 is just below
  // the half as a double, so it prints 1.000 (rounding the integer 1.001).
  EXPECT_EQ(stamps, (std::vector<std::string>{"[0.000]", "[1.235]", "[1.000]", "[42.000]",
                                              "[-0.002]", "[1.000]"}));
}

// A tree and its logger destroyed at once on two threads (the tree owned by
// the tick thread, the logger by main, at shutdown): each side detached from
// the other without waiting, so one freed what the other was reading (ASan:
// heap-use-after-free in ~TreeNode or in the logger's detach; TSan: races).
TEST(StatusChangeLogger, TreeAndLoggerDestroyedAtOnceOnTwoThreads) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  const std::string text = mainTree(
      "<Sequence><SyncAction/><SyncAction/><SyncAction/><SyncAction/>"
      "<SyncAction/><SyncAction/><SyncAction/><SyncAction/></Sequence>");
  size_t seen = 0;
  for (int round = 0; round < 600; round++) {
    auto tree = std::make_unique<BT::Tree>(factory.createTreeFromText(text));
    std::unique_ptr<RecordingLogger> recording;
    std::unique_ptr<BT::TreeObserver> observer;
    if (round % 2 == 0) {
      recording = std::make_unique<RecordingLogger>(*tree);
    } else {
      observer = std::make_unique<BT::TreeObserver>(*tree);
    }
    ASSERT_EQ(tree->tickOnce(), NodeStatus::SUCCESS);
    seen += recording ? recording->transitions.size()
                      : observer->getStatistics(tree->rootNode()->UID()).success_count;
    std::thread tree_thread([&tree] { tree.reset(); });
    std::thread logger_thread([&] {
      recording.reset();
      observer.reset();
    });
    tree_thread.join();
    logger_thread.join();
  }
  EXPECT_EQ(seen, 300u * 19u + 300u * 1u);  // 19 transitions, or one root success
}

// A StdCoutLogger attached while another thread ticks: it subscribed from its
// base's constructor, before its own vtable and members existed, and the tick
// thread's first callback was a pure virtual call (abort).
TEST(StdCoutLogger, AttachedWhileAnotherThreadTicks_PrintsOnlyWholeLines) {
  BT::BehaviorTreeFactory factory;
  BT::Tree tree = makeTree(factory, kTwoActions);
  std::atomic<bool> stop{false};
  std::atomic<int> ticks{0};
  const std::string printed = coutOf([&] {
    std::thread ticker([&] {
      while (!stop) {
        tree.tickOnce();
        ticks++;
      }
    });
    for (int round = 0; round < 2000; round++) {
      BT::StdCoutLogger logger(tree);
    }
    {
      // On a loaded machine the ticker may not have run while the loggers
      // above lived: one more stays for two whole ticks, so lines exist.
      BT::StdCoutLogger logger(tree);
      const int target = ticks.load() + 2;
      while (ticks.load() < target) {
        std::this_thread::yield();
      }
    }
    stop = true;
    ticker.join();
  });
  std::istringstream lines(printed);
  std::string line;
  size_t count = 0;
  while (std::getline(lines, line)) {
    ASSERT_FALSE(line.empty());
    ASSERT_EQ(line.front(), '[') << line;
    ASSERT_NE(line.find("]: "), std::string::npos) << line;
    count++;
  }
  EXPECT_GT(count, 0u);
}

namespace {
// Runs `on_change` from its callback (live) or its batch delivery.
class ActingLogger : public BT::StatusChangeLogger {
 public:
  ActingLogger(const BT::Tree& tree, bool batches) : batches_(batches) {
    subscribeToTreeChanges(tree.rootNode());
  }
  ~ActingLogger() override { unsubscribeFromTreeChanges(); }
  void callback(BT::Duration, const BT::TreeNode&, NodeStatus, NodeStatus) override {
    act();
  }
  void flush() override {}
  bool batchesTransitions() const override { return batches_; }
  void onTransitions(const BT::detail::Transition*, size_t,
                     const BT::detail::TransitionStamps&) override {
    act();
  }
  std::function<void()> on_change;

 private:
  void act() {
    if (on_change) {
      on_change();
    }
  }
  bool batches_;
};

// Counts the callbacks it gets.
class CountingLogger : public BT::StatusChangeLogger {
 public:
  explicit CountingLogger(const BT::Tree& tree) {
    subscribeToTreeChanges(tree.rootNode());
  }
  ~CountingLogger() override { unsubscribeFromTreeChanges(); }
  void callback(BT::Duration, const BT::TreeNode&, NodeStatus, NodeStatus) override {
    calls++;
  }
  void flush() override {}
  int calls = 0;
};
}  // namespace

// A logger destroyed by another logger's callback gets no more callbacks,
// also not the rest of the notification in progress (12 §2 teardown): the
// notification called the observers of its snapshot, the destroyed one
// included (ASan: heap-use-after-free), on the first change of a node, on a
// later one, and in a batch delivery.
TEST(StatusChangeLogger, ALoggerDestroyedByAnotherLoggersCallbackIsNotCalledAgain) {
  for (const int delete_on_tick : {1, 2}) {
    BT::BehaviorTreeFactory factory;
    auto tree = factory.createTreeFromText(mainTree("<AlwaysSuccess/>"));
    ActingLogger first(tree, false);
    auto* second = new CountingLogger(tree);
    int tick = 0;
    int calls_at_delete = -1;
    first.on_change = [&] {
      if (tick == delete_on_tick && second != nullptr) {
        calls_at_delete = second->calls;
        delete second;
        second = nullptr;
      }
    };
    for (tick = 1; tick <= 3; tick++) {
      EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
    }
    EXPECT_EQ(second, nullptr);
    EXPECT_EQ(calls_at_delete, 2 * (delete_on_tick - 1));
  }
  // Batches: a TreeObserver attached after a batching logger that destroys it.
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence>"));
  ActingLogger batching(tree, true);
  auto* observer = new BT::TreeObserver(tree);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  batching.on_change = [&] {
    delete observer;
    observer = nullptr;
  };
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(observer, nullptr);
  batching.on_change = nullptr;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

// A logger whose callback throws does not keep the transition from the
// loggers attached after it (their files would have a hole, and a replay a
// node going from IDLE to IDLE); the first logger's error is what the tick
// throws, a later one's is dropped.
TEST(StatusChangeLogger, ALoggerThatThrowsDoesNotHideTheTransitionFromTheOthers) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree("<AlwaysSuccess name=\"leaf\"/>"));
  ActingLogger first(tree, false);
  ActingLogger second(tree, false);
  RecordingLogger recorder(tree);
  first.on_change = [] { throw std::runtime_error("the first logger failed"); };
  second.on_change = [] { throw std::runtime_error("the second logger failed"); };
  try {
    tree.tickOnce();
    ADD_FAILURE() << "the first logger's error was not thrown";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("the first logger failed"),
              std::string::npos)
        << error.what();
  }
  ASSERT_EQ(recorder.transitions.size(), 1u);
  EXPECT_EQ(recorder.transitions[0].name, "leaf");
  EXPECT_EQ(recorder.transitions[0].prev, NodeStatus::IDLE);
  EXPECT_EQ(recorder.transitions[0].status, NodeStatus::SUCCESS);
}

// The same with a 4.x subscriber of the node, told after the loggers, and
// with a thrower that first destroys a logger attached after it: that one
// is not called (ASan: use after free) and the others still are.
TEST(StatusChangeLogger, ALoggerThatThrowsDoesNotHideTheTransitionFromSubscribers) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree("<AlwaysSuccess name=\"leaf\"/>"));
  ActingLogger thrower(tree, false);
  auto* destroyed = new CountingLogger(tree);
  RecordingLogger recorder(tree);
  std::vector<NodeStatus> told;
  auto subscription = tree.rootNode()->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
        told.push_back(status);
      });
  thrower.on_change = [&] {
    delete destroyed;
    destroyed = nullptr;
    throw std::runtime_error("the logger failed");
  };
  EXPECT_THROW(tree.tickOnce(), std::exception);
  EXPECT_EQ(destroyed, nullptr);
  ASSERT_EQ(recorder.transitions.size(), 1u);
  EXPECT_EQ(recorder.transitions[0].status, NodeStatus::SUCCESS);
  EXPECT_EQ(told, std::vector<NodeStatus>{NodeStatus::SUCCESS});
  thrower.on_change = nullptr;
}
