// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Batched transitions (docs/observability.md): observers that take batches
// see exactly the changes, in exactly the order, that a live observer sees,
// whatever mixes with them; TreeObserver's numbers and FileLogger2's file
// are the same as with one callback per change; a read during a tick, an
// exception, a full buffer and a detach from another thread lose nothing.
// Every comparison is against an identical tree observed live.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"
#include "behaviortree_cpp/loggers/bt_observer.h"
#include "behaviortree_cpp/loggers/btlog_reader.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

std::string line(const BT::TreeNode& node, NodeStatus prev, NodeStatus status) {
  return node.name() + ":" + BT::toStr(prev) + "->" + BT::toStr(status);
}

// Takes batches and also receives the live changes of the nodes where
// another, live, observer forces them; `arrived` is what it saw, in order.
class BatchProbe : public BT::StatusChangeLogger {
 public:
  // Subscribes once fully built, as the built-in loggers do: another thread
  // may be ticking and calling it at once.
  explicit BatchProbe(BT::TreeNode* root) {
    BT::applyRecursiveVisitor(root, [this](BT::TreeNode* node) { mine_.insert(node); });
    subscribeToTreeChanges(root);
  }
  ~BatchProbe() override { unsubscribeFromTreeChanges(); }
  bool batchesTransitions() const override { return true; }
  void onTransitions(const BT::detail::Transition* first, size_t count,
                     const BT::detail::TransitionStamps& stamps) override {
    batches++;
    tsc_counts = stamps.tsc_counts;
    for (const BT::detail::Transition* t = first; t != first + count; ++t) {
      if (mine_.count(t->node) != 0) {
        arrived.push_back(line(*t->node, t->prev, t->status));
        times.push_back(BT::detail::transitionTime(stamps, *t));
        batched++;
      }
    }
  }
  void callback(BT::Duration, const BT::TreeNode& node, NodeStatus prev,
                NodeStatus status) override {
    arrived.push_back(line(node, prev, status));
    live++;
  }
  void flush() override {}

  std::vector<std::string> arrived;
  std::vector<BT::TimePoint> times;  // of the batched changes, in order
  int batches = 0;
  int batched = 0;
  int live = 0;
  bool tsc_counts = false;  // of the last batch: stamps are raw TSC counts

 private:
  std::set<const BT::TreeNode*> mine_;
};

// A plain callback logger: it never batches, so the nodes it watches are live.
class LiveLogger : public BT::StatusChangeLogger {
 public:
  explicit LiveLogger(BT::TreeNode* root) : StatusChangeLogger(root) {}
  ~LiveLogger() override { unsubscribeFromTreeChanges(); }
  void callback(BT::Duration, const BT::TreeNode&, NodeStatus, NodeStatus) override {
    calls++;
  }
  void flush() override {}
  int calls = 0;
};

// A TreeObserver subclass keeps one callback() per change: the reference.
class LiveTreeObserver : public BT::TreeObserver {
 public:
  using BT::TreeObserver::TreeObserver;
};

const char* kMixedTree = R"(
  <Sequence name="root_seq">
    <SyncAction name="first"/>
    <Inverter name="inv">
      <TestCondition name="cond"/>
    </Inverter>
    <Fallback name="fb">
      <TestCondition name="fb_cond"/>
      <AsyncAction name="slow"/>
    </Fallback>
    <SubTree ID="Side"/>
  </Sequence>)";

const char* kSideTree = R"(
  <BehaviorTree ID="Side">
    <Sequence name="side_seq">
      <SyncAction name="side_a"/>
      <SyncAction name="side_b"/>
    </Sequence>
  </BehaviorTree>)";

// Two identical trees driven identically: one observed by the observers
// under test, one by the live reference.
struct TreePair {
  BT::BehaviorTreeFactory factory;
  BT::Tree tested;
  BT::Tree reference;

  TreePair() {
    canopy_test::registerTestNodes(factory);
    factory.registerBehaviorTreeFromText(mainTree(kMixedTree, kSideTree));
    tested = factory.createTree("Main");
    reference = factory.createTree("Main");
  }

  // Round r: `slow` runs for one tick, then succeeds; the conditions vary.
  void tickBoth(int round) {
    for (BT::Tree* tree : {&tested, &reference}) {
      auto* fb_cond = canopy_test::findNode<canopy_test::TestCondition>(*tree, "fb_cond");
      auto* cond = canopy_test::findNode<canopy_test::TestCondition>(*tree, "cond");
      auto* slow = canopy_test::findNode<canopy_test::AsyncAction>(*tree, "slow");
      fb_cond->result = round % 3 == 0 ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
      cond->result = round % 5 == 4 ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
      slow->result = NodeStatus::RUNNING;
      tree->tickOnce();
      slow->result = NodeStatus::SUCCESS;
      tree->tickOnce();
    }
  }
};

// A Sequence of `count` SyncActions named leaf0, leaf1, ...
std::string sequenceOfLeaves(int count) {
  std::string body = "<Sequence>";
  for (int i = 0; i < count; i++) {
    body += "<SyncAction name=\"leaf" + std::to_string(i) + "\"/>";
  }
  return body + "</Sequence>";
}

void expectSameStatistics(const BT::TreeObserver& tested, const BT::TreeObserver& reference) {
  ASSERT_EQ(tested.statistics().size(), reference.statistics().size());
  for (const auto& [uid, expected] : reference.statistics()) {
    const auto& got = tested.getStatistics(uid);
    const std::string path = reference.uidToPath().at(uid);
    EXPECT_EQ(got.transitions_count, expected.transitions_count) << path;
    EXPECT_EQ(got.success_count, expected.success_count) << path;
    EXPECT_EQ(got.failure_count, expected.failure_count) << path;
    EXPECT_EQ(got.skip_count, expected.skip_count) << path;
    EXPECT_EQ(got.current_status, expected.current_status) << path;
    EXPECT_EQ(got.last_result, expected.last_result) << path;
  }
}

}  // namespace

TEST(BatchedTransitions, ABatchingObserverSeesEveryChangeInOrder_OneBatchPerTick) {
  const auto started = std::chrono::system_clock::now().time_since_epoch();
  TreePair trees;
  BatchProbe probe(trees.tested.rootNode());
  canopy_test::TransitionRecorder reference(trees.reference);
  // A node's first change after an attach is notified live; 15 rounds give
  // every node its changes (the conditions' patterns repeat every 15).
  for (int round = 0; round < 15; round++) {
    trees.tickBoth(round);
  }
  const int live_after_warm_up = probe.live;
  const int batches_after_warm_up = probe.batches;
  EXPECT_LE(live_after_warm_up, static_cast<int>(trees.tested.subtrees[0]->nodes.size() +
                                                 trees.tested.subtrees[1]->nodes.size()));
  for (int round = 15; round < 30; round++) {
    trees.tickBoth(round);
  }
  EXPECT_EQ(probe.arrived, reference.transitions);
  EXPECT_EQ(probe.live, live_after_warm_up);
  EXPECT_EQ(probe.batches - batches_after_warm_up, 15 * 2);  // one per tickOnce()
  EXPECT_GT(probe.batched, 200);
  // With the default clock the batch holds TSC counts; transitionTime() turns
  // them into the clock's time: in order, and within the test's run (with
  // room for the clocks' different sources).
  const auto finished = std::chrono::system_clock::now().time_since_epoch();
  ASSERT_FALSE(probe.times.empty());
  for (size_t i = 0; i < probe.times.size(); i++) {
    const auto time = probe.times[i].time_since_epoch();
    EXPECT_GE(time, started - std::chrono::milliseconds(50)) << i;
    EXPECT_LE(time, finished + std::chrono::milliseconds(50)) << i;
    if (i > 0) {
      EXPECT_GE(probe.times[i], probe.times[i - 1]) << i;
    }
  }
}

TEST(BatchedTransitions, LiveNodesAndBatchedNodesReachAnObserverInOneOrder) {
  TreePair trees;
  BatchProbe probe(trees.tested.rootNode());
  // A live logger on the Fallback only: its three nodes notify live, the
  // rest of the tree records. The probe must still see one ordered stream.
  LiveLogger live(canopy_test::findNode<BT::TreeNode>(trees.tested, "fb"));
  canopy_test::TransitionRecorder reference(trees.reference);
  for (int round = 0; round < 15; round++) {
    trees.tickBoth(round);  // every node's first change is live (see above)
  }
  const int probe_live_before = probe.live;
  const int logger_calls_before = live.calls;
  for (int round = 15; round < 30; round++) {
    trees.tickBoth(round);
  }
  EXPECT_EQ(probe.arrived, reference.transitions);
  EXPECT_GT(probe.batched, 100);
  EXPECT_GT(probe.live - probe_live_before, 50);
  // From then on, the live changes are exactly the Fallback's.
  EXPECT_EQ(probe.live - probe_live_before, live.calls - logger_calls_before);
}

TEST(BatchedTransitions, TreeObserverCountsWhatALiveSubclassCounts) {
  TreePair trees;
  BT::TreeObserver batched(trees.tested);
  LiveTreeObserver reference(trees.reference);
  for (int round = 0; round < 40; round++) {
    const auto before = std::chrono::system_clock::now().time_since_epoch();
    trees.tickBoth(round);
    const auto after = std::chrono::system_clock::now().time_since_epoch();
    // The time stamps are converted from the TSC when delivered: they must
    // fall within the tick (with room for the clocks' different sources).
    const auto stamp = batched.getStatistics("first").last_timestamp;
    EXPECT_GE(stamp, before - std::chrono::milliseconds(50)) << round;
    EXPECT_LE(stamp, after + std::chrono::milliseconds(50)) << round;
  }
  expectSameStatistics(batched, reference);
  EXPECT_GE(batched.getStatistics("first").success_count, 40u);
  EXPECT_GE(batched.getStatistics("slow").success_count, 1u);
}

TEST(BatchedTransitions, DisabledOrIdleFilteredTreeObserverMatchesTheLiveOne) {
  TreePair trees;
  BT::TreeObserver batched(trees.tested);
  LiveTreeObserver reference(trees.reference);
  for (int round = 0; round < 12; round++) {
    for (BT::TreeObserver* observer : {static_cast<BT::TreeObserver*>(&batched),
                                       static_cast<BT::TreeObserver*>(&reference)}) {
      observer->setEnabled(round % 4 != 1);
      observer->enableTransitionToIdle(round % 3 != 2);
    }
    trees.tickBoth(round);
  }
  expectSameStatistics(batched, reference);
}

namespace {

BT::TreeObserver* g_peeked_observer = nullptr;

// Reads the observer in the middle of a tick.
class Peek : public BT::SyncActionNode {
 public:
  Peek(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override {
    seen_successes = g_peeked_observer->getStatistics("first").success_count;
    seen_status = g_peeked_observer->getStatistics("first").current_status;
    return NodeStatus::SUCCESS;
  }
  unsigned seen_successes = 0;
  NodeStatus seen_status = NodeStatus::IDLE;
};

class Thrower : public BT::SyncActionNode {
 public:
  Thrower(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override {
    if (throw_now) {
      throw std::runtime_error("thrown on purpose");
    }
    return NodeStatus::SUCCESS;
  }
  bool throw_now = true;
};

}  // namespace

TEST(BatchedTransitions, ReadingATreeObserverDuringATickSeesTheChangesSoFar) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.registerNodeType<Peek>("Peek");
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <SyncAction name="first"/>
      <Peek name="peek"/>
    </Sequence>)"));
  BT::TreeObserver observer(tree);
  g_peeked_observer = &observer;
  auto* peek = canopy_test::findNode<Peek>(tree, "peek");
  for (unsigned round = 1; round <= 5; round++) {
    tree.tickOnce();
    EXPECT_EQ(peek->seen_successes, round);
    EXPECT_EQ(peek->seen_status, NodeStatus::SUCCESS);  // not yet reset to IDLE
  }
  g_peeked_observer = nullptr;
}

TEST(BatchedTransitions, ChangesMadeBeforeAnExceptionAreDelivered) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.registerNodeType<Thrower>("Thrower");
  factory.registerBehaviorTreeFromText(mainTree(R"(
    <Sequence>
      <SyncAction name="first"/>
      <Thrower name="thrower"/>
    </Sequence>)"));
  auto tested = factory.createTree("Main");
  auto reference = factory.createTree("Main");
  BatchProbe probe(tested.rootNode());
  BT::TreeObserver observer(tested);
  LiveTreeObserver live_observer(reference);
  canopy_test::TransitionRecorder recorder(reference);
  // Even rounds throw in the middle of the Sequence, odd ones complete it.
  for (int round = 0; round < 8; round++) {
    for (BT::Tree* tree : {&tested, &reference}) {
      canopy_test::findNode<Thrower>(*tree, "thrower")->throw_now = round % 2 == 0;
      if (round % 2 == 0) {
        EXPECT_THROW(tree->tickOnce(), BT::NodeExecutionError);
      } else {
        EXPECT_EQ(tree->tickOnce(), NodeStatus::SUCCESS);
      }
    }
  }
  EXPECT_GT(probe.batched, 0);  // the later rounds were recorded, then delivered
  EXPECT_EQ(probe.arrived, recorder.transitions);
  expectSameStatistics(observer, live_observer);
  EXPECT_GE(observer.getStatistics("first").success_count, 1u);
}

TEST(BatchedTransitions, MoreChangesThanTheBufferHoldsAreAllCounted) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  // 600 changes per tick, the buffer holds 256
  auto tree = factory.createTreeFromText(mainTree(sequenceOfLeaves(300)));
  BT::TreeObserver observer(tree);
  for (int round = 0; round < 3; round++) {
    tree.tickOnce();
  }
  for (int i = 0; i < 300; i++) {
    const auto& stats = observer.getStatistics("leaf" + std::to_string(i));
    EXPECT_EQ(stats.success_count, 3u) << i;
    EXPECT_EQ(stats.transitions_count, 3u) << i;
    EXPECT_EQ(stats.current_status, NodeStatus::IDLE) << i;
  }
}

TEST(BatchedTransitions, FileLogger2AloneWritesWhatALiveLoggerSeesOnTheTwinTree) {
  TreePair trees;
  const auto path = std::filesystem::temp_directory_path() /
                    ("batched_" + std::to_string(::getpid()) + ".btlog");
  std::vector<std::pair<uint16_t, NodeStatus>> expected;
  std::vector<BT::TreeNode::StatusChangeSubscriber> subscribers;
  trees.reference.applyVisitor([&](BT::TreeNode* node) {
    subscribers.push_back(node->subscribeToStatusChange(
        [&expected](BT::TimePoint, const BT::TreeNode& n, NodeStatus, NodeStatus status) {
          expected.emplace_back(n.UID(), status);
        }));
  });
  std::chrono::steady_clock::duration elapsed{};
  {
    const auto started = std::chrono::steady_clock::now();
    BT::FileLogger2 logger(trees.tested, path);
    for (int round = 0; round < 25; round++) {
      trees.tickBoth(round);
    }
    elapsed = std::chrono::steady_clock::now() - started;
  }
  const BT::BtLog log = BT::ReadBtLog(path);
  ASSERT_EQ(log.transitions.size(), expected.size());
  // Offsets from the logger's T0: the 25 rounds take some time (the "slow"
  // node), and no record is later than the end of the run.
  ASSERT_FALSE(log.transitions.empty());
  EXPECT_GT(log.transitions.back().time_us, 0u);
  EXPECT_LE(log.transitions.back().time_us,
            static_cast<uint64_t>(
                std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count()) +
                50000u);  // room for the TSC and the steady clock to differ
  for (size_t i = 0; i < expected.size(); i++) {
    EXPECT_EQ(log.transitions[i].uid, expected[i].first) << i;
    EXPECT_EQ(log.transitions[i].status, expected[i].second) << i;
    if (i > 0) {
      EXPECT_GE(log.transitions[i].time_us, log.transitions[i - 1].time_us) << i;
    }
  }
  std::filesystem::remove(path);
}

TEST(BatchedTransitions, ObserversComeAndGoWhileAnotherThreadTicks) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <SyncAction name="first"/>
      <SyncAction name="second"/>
    </Sequence>)"));
  std::atomic<bool> stop{false};
  std::atomic<int> ticks{0};
  std::thread ticker([&] {
    while (!stop.load()) {
      tree.tickOnce();
      ticks++;
    }
  });
  // Attach and detach (each detach waits until no delivery can still be
  // calling the observer; AddressSanitizer and ThreadSanitizer check it).
  // Statistics are not read meanwhile: that would race with the tick
  // thread, as in 4.x.
  for (int i = 0; i < 200; i++) {
    BT::TreeObserver observer(tree);
    BatchProbe probe(tree.rootNode());
    std::this_thread::yield();
  }
  stop = true;
  ticker.join();
  EXPECT_GT(ticks.load(), 0);
  // After the churn, a new observer counts exactly.
  BT::TreeObserver last(tree);
  tree.tickOnce();
  tree.tickOnce();
  EXPECT_EQ(last.getStatistics("second").success_count, 2u);
}

TEST(BatchedTransitions, FileLogger2KeepsEveryRecordOfABacklogOfSeveralChunks) {
  // 300 leaves, 603 changes per tick, 60 ticks: about five 64 KiB chunks of
  // records if the writer thread does not drain in between (it may: the
  // file must be the same either way).
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(sequenceOfLeaves(300)));
  const auto path = std::filesystem::temp_directory_path() /
                    ("backlog_" + std::to_string(::getpid()) + ".btlog");
  {
    BT::FileLogger2 logger(tree, path);
    for (int round = 0; round < 60; round++) {
      tree.tickOnce();
    }
  }
  const BT::BtLog log = BT::ReadBtLog(path);
  ASSERT_EQ(log.transitions.size(), 60u * 603u);
  // Per tick: Sequence RUNNING, each leaf SUCCESS, then the resets to IDLE
  // (leaves first, the Sequence last: it is the root), then SUCCESS.
  const uint16_t root_uid = tree.rootNode()->UID();
  size_t index = 0;
  for (int round = 0; round < 60; round++) {
    ASSERT_EQ(log.transitions[index].uid, root_uid) << round;
    EXPECT_EQ(log.transitions[index].status, NodeStatus::RUNNING) << round;
    index++;
    for (int i = 0; i < 300; i++, index++) {
      EXPECT_EQ(log.transitions[index].status, NodeStatus::SUCCESS) << round << " " << i;
      EXPECT_NE(log.transitions[index].uid, root_uid);
    }
    index += 302;  // the resets and the root's SUCCESS and IDLE, counted below
  }
  const auto successes =
      std::count_if(log.transitions.begin(), log.transitions.end(),
                    [](const BT::BtLog::Transition& t) { return t.status == NodeStatus::SUCCESS; });
  EXPECT_EQ(successes, 60 * 301);
  for (size_t i = 1; i < log.transitions.size(); i++) {
    ASSERT_GE(log.transitions[i].time_us, log.transitions[i - 1].time_us) << i;
  }
  std::filesystem::remove(path);
}

TEST(BatchedTransitions, LoggersBuiltOnAnotherThreadDuringSetClockAreSafe) {
  // A logger may be created on another thread while the tick thread sets the
  // clock between ticks; its constructor read the tree's context and clock,
  // which setClock freed (ASan: heap-use-after-free in the constructor).
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kMixedTree, kSideTree));
  const auto path = std::filesystem::temp_directory_path() /
                    ("canopy_setclock_race_" + std::to_string(::getpid()) + ".btlog");
  std::atomic<bool> stop{false};
  std::atomic<int> built{0};
  std::thread loggers([&] {
    while (!stop.load()) {
      BT::TreeObserver observer(tree);
      if (built.fetch_add(1) % 8 == 0) {
        BT::FileLogger2 file(tree, path);
      }
    }
  });
  for (int i = 0; i < 20000 || built.load() < 50; ++i) {
    tree.setClock(std::make_shared<BT::ManualClock>());
    if (i % 100 == 0) {
      tree.tickOnce();
    }
  }
  stop = true;
  loggers.join();
  // A logger attached now counts every change of the tree's current context.
  BT::TreeObserver last(tree);
  tree.tickOnce();
  EXPECT_EQ(last.getStatistics("first").success_count, 1u);
  std::filesystem::remove(path);
}

// The trees of the setWakeUpInstance tests: its leaf "a" is nodes[1].
constexpr const char* kSequenceOfA = R"(<root BTCPP_format="4"><BehaviorTree ID="M">
      <Sequence><AlwaysSuccess name="a"/></Sequence></BehaviorTree></root>)";

TEST(BatchedTransitions, LoggersBuiltOnAnotherThreadDuringSetWakeUpInstanceAreSafe) {
  // setWakeUpInstance replaces a node's context as setClock does (ASan:
  // heap-use-after-free of the replaced context in a logger's detach).
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kSequenceOfA);
  BT::TreeNode* leaf = tree.subtrees[0]->nodes[1].get();
  std::atomic<bool> stop{false};
  std::atomic<int> built{0};
  std::thread loggers([&] {
    while (!stop.load()) {
      BT::TreeObserver observer(tree);
      built++;
    }
  });
  for (int i = 0; i < 20000 || built.load() < 200; ++i) {
    leaf->setWakeUpInstance(std::make_shared<BT::WakeUpSignal>());
    if (i % 2 == 1) {
      tree.initialize();  // gives the leaf the tree's context again
    }
  }
  stop = true;
  loggers.join();
  BT::TreeObserver last(tree);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(last.getStatistics("a").success_count, 1u);
}

TEST(BatchedTransitions, SetWakeUpInstanceFromTheNodesOwnCallbackIsRefused) {
  // The notification in progress reads the context the call would free.
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kSequenceOfA);
  BT::TreeNode* leaf = tree.subtrees[0]->nodes[1].get();
  leaf->setWakeUpInstance(std::make_shared<BT::WakeUpSignal>());
  std::string error;
  // Gives the notified node a new signal, keeping the refusal's text.
  const auto newSignal = [&error](const BT::TreeNode& node) {
    try {
      const_cast<BT::TreeNode&>(node).setWakeUpInstance(
          std::make_shared<BT::WakeUpSignal>());
    } catch (const BT::LogicError& e) {
      error = e.what();
    }
  };
  auto subscription =
      leaf->subscribeToStatusChange([&](BT::TimePoint, const BT::TreeNode& node,
                                        NodeStatus, NodeStatus) { newSignal(node); });
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_NE(error.find("is being notified"), std::string::npos) << error;
  subscription.reset();
  // On the tree's context (which the tree keeps alive) it is allowed.
  tree.initialize();
  error.clear();
  int calls = 0;
  auto on_tree_context = leaf->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode& node, NodeStatus, NodeStatus) {
        if (calls++ == 0) {
          newSignal(node);
        }
      });
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(error, "");
  EXPECT_GT(calls, 0);
  on_tree_context.reset();
  leaf->setWakeUpInstance(std::make_shared<BT::WakeUpSignal>());  // outside: fine
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(BatchedTransitions, InitializeFromACallbackOfANodeWithItsOwnContextIsRefused) {
  // initialize() gives the node the tree's context again, which frees the
  // node's own one: the notification in progress reads it (ASan before).
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kSequenceOfA);
  BT::TreeNode* leaf = tree.subtrees[0]->nodes[1].get();
  leaf->setWakeUpInstance(std::make_shared<BT::WakeUpSignal>());
  std::string error;
  auto subscription = leaf->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus) {
        try {
          tree.initialize();
        } catch (const BT::LogicError& e) {
          error = e.what();
        }
      });
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_NE(error.find("Tree::initialize"), std::string::npos) << error;
  EXPECT_NE(error.find("'a'"), std::string::npos) << error;
  subscription.reset();
  tree.initialize();  // outside a notification: fine
  BT::TreeObserver observer(tree);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(observer.getStatistics("a").success_count, 1u);
}

TEST(BatchedTransitions, AFileLoggerWaitingToOpenItsFileBlocksNoOtherTree) {
  // The open of a FIFO blocks until a reader comes; the process-wide lock
  // that attaches, detaches and node destructions take is not held then.
  const auto fifo = std::filesystem::temp_directory_path() /
                    ("canopy_fifo_" + std::to_string(::getpid()) + ".btlog");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  BT::BehaviorTreeFactory factory;
  const char* const xml = R"(<root BTCPP_format="4"><BehaviorTree ID="M">
      <AlwaysSuccess/></BehaviorTree></root>)";
  auto logged = factory.createTreeFromText(xml);
  std::thread logger_thread([&] { BT::FileLogger2 logger(logged, fifo); });
  std::atomic<bool> destroyed{false};
  std::thread other([&] {
    {
      auto unrelated = factory.createTreeFromText(xml);
      BT::TreeObserver observer(unrelated);
    }  // a detach and a destruction of observed nodes
    destroyed = true;
  });
  for (int i = 0; i < 1000 && !destroyed.load(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(destroyed.load());  // before the logger's file had a reader
  {
    std::ifstream reader(fifo, std::ios::binary);  // lets the logger's open return
    other.join();
    logger_thread.join();
  }
  std::filesystem::remove(fifo);
}

TEST(BatchedTransitions, ALoggerAttachedBeforeSetClockStillCountsEverything) {
  // setClock() gives the tree a new context; the observer attached before is
  // registered with the old one, so its nodes must stay live for it.
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kMixedTree, kSideTree));
  BT::TreeObserver before(tree);
  tree.setClock(std::make_shared<BT::ManualClock>());
  BT::TreeObserver after(tree);  // registered with the new context
  for (int round = 0; round < 10; round++) {
    tree.tickOnce();
  }
  expectSameStatistics(before, after);
  EXPECT_EQ(before.getStatistics("first").success_count, 10u);
  // The observer attached before keeps its time line (the steady clock's,
  // decades after the manual clock's epoch), shifted by one constant.
  std::optional<BT::Duration> shift;
  for (const auto& [uid, stats] : after.statistics()) {
    if (stats.transitions_count == 0) {
      continue;
    }
    const BT::Duration difference =
        before.getStatistics(uid).last_timestamp - stats.last_timestamp;
    if (!shift) {
      shift = difference;
    }
    EXPECT_EQ(difference, *shift) << after.uidToPath().at(uid);
  }
  ASSERT_TRUE(shift.has_value());
  EXPECT_GT(*shift, std::chrono::hours(24 * 365));
}

namespace {

// A user logger watching two trees, opting in to batches.
class TwoTreeProbe : public BT::StatusChangeLogger {
 public:
  TwoTreeProbe(BT::Tree& one, BT::Tree& two) {
    subscribeToTreeChanges(one.rootNode());
    subscribeToTreeChanges(two.rootNode());
    subscribeToTreeChanges(one.rootNode());  // again: must not count twice
  }
  ~TwoTreeProbe() override { unsubscribeFromTreeChanges(); }
  bool batchesTransitions() const override { return true; }
  void onTransitions(const BT::detail::Transition* /*first*/, size_t count,
                     const BT::detail::TransitionStamps& /*stamps*/) override {
    batched += static_cast<int>(count);
  }
  void callback(BT::Duration, const BT::TreeNode&, NodeStatus, NodeStatus) override { live++; }
  void flush() override {}
  int batched = 0;
  int live = 0;
};

}  // namespace

TEST(BatchedTransitions, ALoggerOnTwoTreesGetsEachChangeOnceAndLeavesNoTraceWhenGone) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  const std::string xml = mainTree(R"(
    <Sequence>
      <SyncAction name="first"/>
      <SyncAction name="second"/>
    </Sequence>)");
  auto one = factory.createTreeFromText(xml);
  auto two = factory.createTreeFromText(xml);
  canopy_test::TransitionRecorder reference_one(one);  // live: counts every change
  auto probe = std::make_unique<TwoTreeProbe>(one, two);
  BT::TreeObserver stays(two);
  for (int round = 0; round < 5; round++) {
    one.tickOnce();
    two.tickOnce();
  }
  // Tree one has a live subscriber, so its changes come as callbacks; tree
  // two's come in batches. Each change exactly once.
  EXPECT_EQ(probe->live + probe->batched, 2 * static_cast<int>(reference_one.transitions.size()));
  EXPECT_GT(probe->batched, 0);
  probe.reset();
  // Tree two still delivers batches (to `stays`): the probe must not be among
  // the receivers any more (AddressSanitizer would catch the call).
  for (int round = 0; round < 3; round++) {
    two.tickOnce();
  }
  EXPECT_EQ(stays.getStatistics("first").success_count, 8u);
}

namespace {

BT::Tree* g_inner_tree = nullptr;

// Ticks another tree from inside its own tick.
class TickInner : public BT::SyncActionNode {
 public:
  TickInner(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return g_inner_tree->tickOnce(); }
};

}  // namespace

TEST(BatchedTransitions, AnOuterTreesObserverReadFromAnInnerTreesTickIsUpToDate) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.registerNodeType<Peek>("Peek");
  factory.registerNodeType<TickInner>("TickInner");
  auto outer = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <SyncAction name="first"/>
      <TickInner name="ticks_inner"/>
    </Sequence>)"));
  auto inner = factory.createTreeFromText(mainTree(R"(<Peek name="peek"/>)"));
  g_inner_tree = &inner;
  BT::TreeObserver outer_observer(outer);
  BT::TreeObserver inner_observer(inner);  // the inner tick records too
  g_peeked_observer = &outer_observer;
  auto* peek = canopy_test::findNode<Peek>(inner, "peek");
  for (unsigned round = 1; round <= 4; round++) {
    outer.tickOnce();
    EXPECT_EQ(peek->seen_successes, round);
  }
  EXPECT_EQ(inner_observer.getStatistics("peek").success_count, 4u);
  g_peeked_observer = nullptr;
  g_inner_tree = nullptr;
}

namespace {

// A node that is not in its tree's node lists but shares its context,
// ticked from inside a leaf of the tree, and watched by a
// batching observer of its own: its changes are in the tree's batches.
// It has the UID of the tree's "a", so only checking the node itself keeps
// its changes out of the file.
struct IntruderSetup {
  BT::BehaviorTreeFactory factory;
  std::shared_ptr<canopy_test::SyncAction> intruder;
  BT::Tree tree;

  IntruderSetup() {
    canopy_test::registerTestNodes(factory);
    factory.registerSimpleAction("TickIntruder", [this](BT::TreeNode&) {
      if (intruder && intruder->treeContext() == tree.context()) {
        intruder->executeTick();  // a change per tick: SUCCESS, FAILURE, SUCCESS...
        intruder->result = intruder->result == NodeStatus::SUCCESS ? NodeStatus::FAILURE
                                                                   : NodeStatus::SUCCESS;
      }
      return NodeStatus::SUCCESS;
    });
    tree = factory.createTreeFromText(
        mainTree(R"(<Sequence><SyncAction name="a"/><TickIntruder/></Sequence>)"));
    BT::NodeConfig config;
    config.uid = canopy_test::findNode<canopy_test::SyncAction>(tree, "a")->UID();
    intruder = std::make_shared<canopy_test::SyncAction>("intruder", config);
  }
};

size_t recordsOf(const BT::BtLog& log, uint16_t uid) {
  return static_cast<size_t>(std::count_if(log.transitions.begin(), log.transitions.end(),
                                           [uid](const auto& t) { return t.uid == uid; }));
}

}  // namespace

TEST(BatchedTransitions, FileLogger2WritesNoChangeOfANodeOutsideItsTree_JoinedBefore) {
  IntruderSetup setup;
  // The intruder is in the context before the logger is built: the logger
  // cannot know it, so it must check every change.
  setup.intruder->setTreeContext(setup.tree.context());
  BatchProbe probe(setup.intruder.get());
  const auto path = std::filesystem::temp_directory_path() /
                    ("intruder_before_" + std::to_string(::getpid()) + ".btlog");
  {
    BT::FileLogger2 logger(setup.tree, path);
    for (int round = 0; round < 5; round++) {
      setup.tree.tickOnce();
    }
  }
  // The intruder's changes were in the batches (its first one goes live: a
  // node decides how to notify at its first change after an attach).
  EXPECT_EQ(probe.batched + probe.live, 5);
  EXPECT_GE(probe.batched, 4);
  const BT::BtLog log = BT::ReadBtLog(path);
  EXPECT_EQ(recordsOf(log, setup.intruder->UID()), 10u);  // "a": SUCCESS, IDLE per tick
  std::filesystem::remove(path);
}

TEST(BatchedTransitions, FileLogger2WritesNoChangeOfANodeOutsideItsTree_JoinedAfter) {
  IntruderSetup setup;
  const auto path = std::filesystem::temp_directory_path() /
                    ("intruder_after_" + std::to_string(::getpid()) + ".btlog");
  {
    BT::FileLogger2 logger(setup.tree, path);
    setup.tree.tickOnce();  // before the intruder: 2 records of "a"
    // Joins after the logger was built: the logger must check again.
    setup.intruder->setTreeContext(setup.tree.context());
    BatchProbe probe(setup.intruder.get());
    for (int round = 0; round < 5; round++) {
      setup.tree.tickOnce();
    }
    EXPECT_EQ(probe.batched + probe.live, 5);
    EXPECT_GE(probe.batched, 4);
  }
  const BT::BtLog log = BT::ReadBtLog(path);
  EXPECT_EQ(recordsOf(log, setup.intruder->UID()), 12u);
  std::filesystem::remove(path);
}

TEST(BatchedTransitions, TreeObserverCountsNoChangeOfANodeOutsideItsTree) {
  for (const bool joined_before : {true, false}) {
    IntruderSetup setup;
    const uint16_t uid = setup.intruder->UID();  // also "a"'s
    if (joined_before) {
      setup.intruder->setTreeContext(setup.tree.context());
    }
    BT::TreeObserver observer(setup.tree);
    if (!joined_before) {
      setup.intruder->setTreeContext(setup.tree.context());
    }
    BatchProbe probe(setup.intruder.get());
    for (int round = 0; round < 6; round++) {
      setup.tree.tickOnce();
    }
    EXPECT_GE(probe.batched, 5) << joined_before;
    // "a" succeeds every tick; the intruder's FAILUREs are not "a"'s.
    EXPECT_EQ(observer.getStatistics(uid).success_count, 6u) << joined_before;
    EXPECT_EQ(observer.getStatistics(uid).failure_count, 0u) << joined_before;
    EXPECT_EQ(observer.getStatistics(uid).transitions_count, 6u) << joined_before;
  }
}

TEST(BatchedTransitions, TreeObserverRelativeStampsAreTheAbsoluteOnesLessTheStart) {
  // The observer folds its start time into the batch's scale once (stamps of
  // the default clock are TSC counts) or subtracts it per change (other
  // clocks): either way, relative = absolute - start, exactly.
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(sequenceOfLeaves(3)));
  BT::TreeObserver absolute(tree);
  BT::TreeObserver relative(tree);
  relative.setTimestampType(BT::TimestampType::relative);
  std::set<int64_t> starts;  // absolute - relative, per node and tick
  for (int round = 0; round < 3; round++) {
    tree.tickOnce();
    for (const auto& [uid, stats] : absolute.statistics()) {
      starts.insert((stats.last_timestamp - relative.getStatistics(uid).last_timestamp)
                        .count());
    }
  }
  ASSERT_EQ(starts.size(), 1u);
  const auto start = std::chrono::nanoseconds(*starts.begin());
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  EXPECT_GT(start, now - std::chrono::seconds(60));
  EXPECT_LE(start, now + std::chrono::seconds(1));

  auto clock = std::make_shared<BT::ManualClock>();
  auto manual = factory.createTreeFromText(mainTree(sequenceOfLeaves(2)));
  manual.setClock(clock);
  clock->advance(std::chrono::milliseconds(7));
  BT::TreeObserver from_start(manual);
  from_start.setTimestampType(BT::TimestampType::relative);
  clock->advance(std::chrono::microseconds(1500));
  manual.tickOnce();
  for (const auto& [uid, stats] : from_start.statistics()) {
    EXPECT_EQ(stats.last_timestamp, std::chrono::microseconds(1500)) << uid;
  }
}

namespace {
// The times of the changes `name:prev->status` a probe got, when every
// change it got was batched (then `times` and `arrived` match one to one).
std::vector<BT::TimePoint> timesOf(const BatchProbe& probe, const std::string& change) {
  std::vector<BT::TimePoint> found;
  for (size_t i = 0; i < probe.arrived.size() && i < probe.times.size(); i++) {
    if (probe.arrived[i] == change) {
      found.push_back(probe.times[i]);
    }
  }
  return found;
}
}  // namespace

TEST(BatchedTransitions, OneResetSweepSharesAStamp_AHaltInItStartsANewOne) {
  // A control node's reset of its children reads the clock once for all of
  // them (TransitionBatch::recordInSweep); a halted child's own changes are
  // later, and so is every change after them.
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <Sequence name="swept">
        <SyncAction name="s1"/><SyncAction name="s2"/><SyncAction name="s3"/>
      </Sequence>
      <Parallel success_count="2">
        <SyncAction name="p1"/><AsyncAction name="slow"/><SyncAction name="p2"/>
      </Parallel>
    </Sequence>)"));
  BatchProbe probe(tree.rootNode());
  for (int round = 0; round < 4; round++) {
    tree.tickOnce();  // a node's first change after the attach is live
  }
  probe.arrived.clear();
  probe.times.clear();
  const int live_before = probe.live;
  tree.tickOnce();
  ASSERT_EQ(probe.live, live_before);  // the whole tick was batched
  ASSERT_EQ(probe.arrived.size(), probe.times.size());
  if (!probe.tsc_counts) {
    // Without a usable TSC every record reads the tree's clock itself.
    GTEST_SKIP() << "no invariant TSC on this machine: sweeps do not share stamps";
  }
  const auto s1 = timesOf(probe, "s1:SUCCESS->IDLE");
  const auto s2 = timesOf(probe, "s2:SUCCESS->IDLE");
  const auto s3 = timesOf(probe, "s3:SUCCESS->IDLE");
  ASSERT_EQ(s1.size(), 1u);
  ASSERT_EQ(s2.size(), 1u);
  ASSERT_EQ(s3.size(), 1u);
  EXPECT_EQ(s1[0], s2[0]);
  EXPECT_EQ(s2[0], s3[0]);
  const auto p1 = timesOf(probe, "p1:SUCCESS->IDLE");
  const auto slow = timesOf(probe, "slow:RUNNING->IDLE");
  const auto p2 = timesOf(probe, "p2:SUCCESS->IDLE");
  ASSERT_EQ(p1.size(), 1u);
  ASSERT_EQ(slow.size(), 1u);
  ASSERT_EQ(p2.size(), 1u);
  EXPECT_LE(p1[0], slow[0]);
  EXPECT_LE(slow[0], p2[0]);
  EXPECT_LT(p1[0], p2[0]);  // p2 was not given the sweep's first stamp
  for (size_t i = 1; i < probe.times.size(); i++) {
    EXPECT_GE(probe.times[i], probe.times[i - 1]) << probe.arrived[i];
  }
}

TEST(BatchedTransitions, ASweepThatFillsTheBatchKeepsItsStampsInOrder) {
  // 300 children reset in one sweep: the batch (256 changes) is delivered in
  // the middle of it, and the record that finds it full takes a fresh stamp;
  // the sweep's later changes must not go back to the first one.
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(sequenceOfLeaves(300)));
  BatchProbe probe(tree.rootNode());
  for (int round = 0; round < 3; round++) {
    tree.tickOnce();
  }
  probe.arrived.clear();
  probe.times.clear();
  const int batches_before = probe.batches;
  tree.tickOnce();
  ASSERT_EQ(probe.arrived.size(), probe.times.size());
  ASSERT_EQ(probe.arrived.size(), 603u);  // 300 leaves twice, the Sequence three times
  EXPECT_GE(probe.batches - batches_before, 3);
  EXPECT_EQ(probe.arrived[301], "leaf0:SUCCESS->IDLE");
  for (size_t i = 1; i < probe.times.size(); i++) {
    EXPECT_GE(probe.times[i], probe.times[i - 1]) << i << " " << probe.arrived[i];
  }
}

// The tick loop tests one byte for "observers or a halt request" before
// each tick (TreeContext::tick_attention): detaching the last batching
// observer must stop the recording, attaching one must start it again, and
// a halt requested with an observer attached must still happen, once.
TEST(BatchedTransitions, TheTickLoopFollowsObserversComingAndGoingAndAHaltRequest) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(sequenceOfLeaves(2)));
  auto first = std::make_unique<BatchProbe>(tree.rootNode());
  tree.tickOnce();  // the first change of each node after an attach is live
  const int before = first->batches;
  tree.tickOnce();
  tree.tickOnce();
  EXPECT_EQ(first->batches - before, 2);
  first.reset();
  for (int i = 0; i < 3; i++) {
    EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // no observer: nothing to deliver to
  }
  BatchProbe second(tree.rootNode());
  tree.tickOnce();
  const int second_before = second.batches;
  const size_t arrived_before = second.arrived.size();
  tree.tickOnce();
  EXPECT_EQ(second.batches - second_before, 1);
  // Sequence RUNNING, two leaves SUCCESS then IDLE, Sequence SUCCESS, IDLE.
  EXPECT_EQ(second.arrived.size() - arrived_before, 7u);
  EXPECT_EQ(second.arrived.back(), "Sequence:SUCCESS->IDLE");
  tree.requestHalt();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::IDLE);     // the halt, instead of a tick
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // consumed: ticks again
  EXPECT_EQ(second.arrived.back(), "Sequence:SUCCESS->IDLE");
}

namespace {

// Keeps every change it is given, live or batched, as (node, prev, status),
// with the number of the tree tick that made it (`passes`, counted by the
// test's tick thread before each tick; read here on that thread).
class ChainProbe : public BT::StatusChangeLogger {
 public:
  ChainProbe(BT::TreeNode* root, const std::atomic<int>& passes) : passes_(passes) {
    subscribeToTreeChanges(root);
  }
  ~ChainProbe() override { unsubscribeFromTreeChanges(); }
  /// Once this returns, nothing more arrives (the tick thread may be mid-tick).
  void detach() { unsubscribeFromTreeChanges(); }
  bool batchesTransitions() const override { return true; }
  void onTransitions(const BT::detail::Transition* first, size_t count,
                     const BT::detail::TransitionStamps&) override {
    for (const BT::detail::Transition* t = first; t != first + count; ++t) {
      changes.push_back({t->node, t->prev, t->status, passes_.load()});
    }
  }
  void callback(BT::Duration, const BT::TreeNode& node, NodeStatus prev,
                NodeStatus status) override {
    changes.push_back({&node, prev, status, passes_.load()});
  }
  void flush() override {}

  struct Change {
    const BT::TreeNode* node;
    NodeStatus prev;
    NodeStatus status;
    int pass;
  };
  std::vector<Change> changes;  // written on the tick thread, read once unsubscribed

 private:
  const std::atomic<int>& passes_;
};

// The changes one node went through in the tree ticks numbered (after, before),
// in the order they arrived, must follow each other: each starts from the
// status the one before it ended in. (A tick under way while the observer
// attaches or detaches may reach it in part: nodes are subscribed one by one.)
int brokenChains(const std::vector<ChainProbe::Change>& changes, int after, int before) {
  std::map<const BT::TreeNode*, NodeStatus> last;
  int broken = 0;
  for (const auto& change : changes) {
    if (change.pass <= after || change.pass >= before) {
      continue;
    }
    if (change.prev == change.status) {
      broken++;
    }
    auto it = last.find(change.node);
    if (it != last.end() && it->second != change.prev) {
      broken++;
    }
    last[change.node] = change.status;
  }
  return broken;
}

}  // namespace

// One thread ticks, one requests halts, one attaches and detaches batching
// observers, all at once (ThreadSanitizer runs this binary in CI): every
// tick either ticks or takes a halt, each halt stops the running node once,
// and every observer gets each node's changes of the ticks made while it
// was fully attached, in an order that chains.
TEST(BatchedTransitions, HaltRequestsAndObserversFromOtherThreadsWhileATreeTicks) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(
      mainTree("<Sequence><SyncAction name=\"first\"/><SyncAction name=\"second\"/>"
               "<AsyncAction name=\"busy\"/></Sequence>"));
  auto* busy = canopy_test::findNode<canopy_test::AsyncAction>(tree, "busy");
  ASSERT_NE(busy, nullptr);

  std::atomic<bool> done{false};
  std::atomic<int> passes{0};
  std::atomic<int> requests{0};
  int idle_results = 0;
  int running_results = 0;
  int other_results = 0;
  int expected_starts = 0;
  NodeStatus last_result = NodeStatus::IDLE;
  int ticks = 0;
  std::thread ticker([&] {
    bool restart = true;  // the next RUNNING result starts `busy`
    while (!done) {
      ticks++;
      passes++;
      const NodeStatus result = tree.tickOnce();
      if (result == NodeStatus::IDLE) {
        idle_results++;
        restart = true;
      } else if (result == NodeStatus::RUNNING) {
        running_results++;
        expected_starts += restart ? 1 : 0;
        restart = false;
      } else {
        other_results++;
      }
      last_result = result;
    }
  });
  std::thread halter([&] {
    while (!done) {
      tree.requestHalt();
      requests++;
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
  });
  std::thread observer([&] {
    while (!done) {
      auto probe = std::make_unique<ChainProbe>(tree.rootNode(), passes);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      probe.reset();  // unsubscribed: nothing more arrives
    }
  });
  // This thread attaches too, and checks what its own observers were given:
  // until 30 of them have seen changes and the halter has made requests
  // (or for 20 s at most, on a machine too busy to get there).
  int probes = 0;
  int broken = 0;
  int probes_with_changes = 0;
  size_t checked_changes = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((probes_with_changes < 30 || requests.load() < 30) &&
         std::chrono::steady_clock::now() < give_up) {
    ChainProbe probe(tree.rootNode(), passes);
    const int attached = passes.load();  // later ticks start with the probe attached
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    const int detaching = passes.load();  // earlier ticks ended before the detach
    probe.detach();
    broken += brokenChains(probe.changes, attached, detaching);
    size_t checked = 0;
    for (const auto& change : probe.changes) {
      checked += change.pass > attached && change.pass < detaching ? 1 : 0;
    }
    checked_changes += checked;
    probes_with_changes += checked > 0 ? 1 : 0;
    probes++;
  }
  done = true;
  ticker.join();
  halter.join();
  observer.join();

  EXPECT_GE(probes_with_changes, 30);
  EXPECT_GE(requests.load(), 30);
  EXPECT_EQ(other_results, 0);
  EXPECT_EQ(idle_results + running_results, ticks);
  EXPECT_LE(idle_results, requests.load());
  EXPECT_LE(busy->halts.load(), idle_results);  // a halt of an idle tree stops nothing
  EXPECT_EQ(busy->starts.load(), expected_starts);
  // A RUNNING tick ticks `busy` once, or twice when a request's signal
  // outlived its halt (taken before the signal was sent) and woke a pass.
  EXPECT_GE(busy->runnings.load(), running_results - expected_starts);
  EXPECT_LE(busy->runnings.load(), running_results - expected_starts + requests.load());
  EXPECT_EQ(broken, 0) << "over " << probes << " observers, " << checked_changes << " changes";
  // A request made now is taken by the next tick, and only by it.
  const int halts_before = busy->halts.load();
  tree.requestHalt();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::IDLE);
  // (busy was RUNNING if the last tick ran it, and is stopped now)
  EXPECT_EQ(busy->halts.load(), halts_before + (last_result == NodeStatus::RUNNING ? 1 : 0));
  const int runnings_before = busy->runnings.load();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(busy->runnings.load(), runnings_before);  // a start, and no re-tick for the signal
  tree.haltTree();
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
}

// An observer attached during a tick, by a node of the tree on the tick
// thread, was not told the completion of the nodes already ticking (their
// parents had tested kObserved before): it got `top SUCCESS->IDLE` without
// `top RUNNING->SUCCESS`, and TreeObserver counted no transition of `top`.
// Each one now hears of the change before the next one (4.x's setStatus()
// tested its subscribers at every change).
TEST(BatchedTransitions, AnObserverAttachedDuringATickHearsOfTheNodesAlreadyTicking) {
  BT::BehaviorTreeFactory factory;
  BT::Tree* tree = nullptr;
  std::vector<std::string> heard;
  BT::TreeNode::StatusChangeSubscriber subscriber;
  std::unique_ptr<BT::TreeObserver> observer;
  std::unique_ptr<BT::FileLogger2> file_logger;
  const auto path = std::filesystem::temp_directory_path() /
                    ("late_attach_" + std::to_string(::getpid()) + ".btlog");
  factory.registerSimpleAction("Attach", [&](BT::TreeNode&) {
    if (!observer) {
      subscriber = tree->rootNode()->subscribeToStatusChange(
          [&heard](BT::TimePoint, const BT::TreeNode& node, NodeStatus prev,
                   NodeStatus status) { heard.push_back(line(node, prev, status)); });
      observer = std::make_unique<BT::TreeObserver>(*tree);
      file_logger = std::make_unique<BT::FileLogger2>(*tree, path);
    }
    return NodeStatus::SUCCESS;
  });
  BT::Tree made = factory.createTreeFromText(mainTree(R"(
      <Sequence name="top">
        <Sequence name="inner">
          <AlwaysSuccess name="before"/>
          <Attach name="attach"/>
          <AlwaysSuccess name="after"/>
        </Sequence>
      </Sequence>)"));
  tree = &made;
  EXPECT_EQ(made.tickOnce(), NodeStatus::SUCCESS);

  EXPECT_EQ(heard,
            (std::vector<std::string>{"top:RUNNING->SUCCESS", "top:SUCCESS->IDLE"}));
  // TreeObserver counts the changes to a status other than IDLE: the
  // completion of the nodes ticking at the attach (`attach`, a simple
  // action, was RUNNING then), and of `after`; `before` had completed.
  for (const char* name : {"top", "inner", "attach", "after"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(observer->getStatistics(name).transitions_count, 1u);
    EXPECT_EQ(observer->getStatistics(name).success_count, 1u);
  }
  EXPECT_EQ(observer->getStatistics("before").transitions_count, 0u);

  // The second tick is seen whole, nothing told twice.
  heard.clear();
  EXPECT_EQ(made.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(heard, (std::vector<std::string>{"top:IDLE->RUNNING", "top:RUNNING->SUCCESS",
                                             "top:SUCCESS->IDLE"}));
  EXPECT_EQ(observer->getStatistics("top").transitions_count, 3u);
  EXPECT_EQ(observer->getStatistics("inner").transitions_count, 3u);
  EXPECT_EQ(observer->getStatistics("before").transitions_count, 1u);
  EXPECT_EQ(observer->getStatistics("after").transitions_count, 2u);

  file_logger.reset();
  const BT::BtLog log = BT::ReadBtLog(path);
  const uint16_t top_uid = made.rootNode()->UID();
  std::vector<NodeStatus> top_records;
  for (const auto& record : log.transitions) {
    if (record.uid == top_uid) {
      top_records.push_back(record.status);
    }
  }
  EXPECT_EQ(top_records, (std::vector<NodeStatus>{
                             NodeStatus::SUCCESS, NodeStatus::IDLE, NodeStatus::RUNNING,
                             NodeStatus::SUCCESS, NodeStatus::IDLE}));
  std::filesystem::remove(path);
}

// The same when the tick leaves the root RUNNING: `inner` completes under
// `top`, which goes on RUNNING with `async`, so nothing resets (and
// notifies) `inner` until `top` completes, ticks later. Its completion is
// told at the start of the next tick, before that tick's changes.
TEST(BatchedTransitions,
     AnObserverAttachedDuringATickHearsOfACompletionUnderARunningParent) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<canopy_test::AsyncAction>("Async");
  BT::Tree* tree = nullptr;
  std::vector<std::string> heard;
  std::vector<BT::TreeNode::StatusChangeSubscriber> subscribers;
  std::unique_ptr<BT::TreeObserver> observer;
  factory.registerSimpleAction("Attach", [&](BT::TreeNode&) {
    if (!observer) {
      tree->applyVisitor([&](BT::TreeNode* node) {
        subscribers.push_back(node->subscribeToStatusChange(
            [&heard](BT::TimePoint, const BT::TreeNode& changed, NodeStatus prev,
                     NodeStatus status) {
              heard.push_back(line(changed, prev, status));
            }));
      });
      observer = std::make_unique<BT::TreeObserver>(*tree);
    }
    return NodeStatus::SUCCESS;
  });
  BT::Tree made = factory.createTreeFromText(mainTree(R"(
      <Sequence name="top">
        <Sequence name="inner"><Attach name="attach"/></Sequence>
        <Async name="async"/>
      </Sequence>)"));
  tree = &made;
  EXPECT_EQ(made.tickOnce(), NodeStatus::RUNNING);
  // `attach` (a simple action, RUNNING during its call) and `async` were
  // ticked through paths that test the flag after the tick.
  EXPECT_EQ(heard,
            (std::vector<std::string>{"attach:RUNNING->SUCCESS", "attach:SUCCESS->IDLE",
                                      "async:IDLE->RUNNING"}));
  EXPECT_EQ(observer->getStatistics("inner").success_count, 0u);
  heard.clear();
  EXPECT_EQ(made.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(heard, (std::vector<std::string>{"inner:RUNNING->SUCCESS"}));
  EXPECT_EQ(observer->getStatistics("inner").success_count, 1u);
  EXPECT_EQ(observer->getStatistics("inner").current_status, NodeStatus::SUCCESS);

  // Nothing is told twice when `top` completes.
  heard.clear();
  BT::TreeNode* async = nullptr;
  made.applyVisitor([&](BT::TreeNode* node) {
    if (node->name() == "async") {
      async = node;
    }
  });
  ASSERT_NE(async, nullptr);
  static_cast<canopy_test::AsyncAction*>(async)->result = NodeStatus::SUCCESS;
  EXPECT_EQ(made.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(heard,
            (std::vector<std::string>{"async:RUNNING->SUCCESS", "inner:SUCCESS->IDLE",
                                      "async:SUCCESS->IDLE", "top:RUNNING->SUCCESS",
                                      "top:SUCCESS->IDLE"}));
  EXPECT_EQ(observer->getStatistics("inner").success_count, 1u);
  EXPECT_EQ(observer->getStatistics("top").success_count, 1u);
}

// A waitValidStatus() waiter sets the observed flag too, and nobody is told
// the changes it sees: a status kept for an observer before it was stale
// when the next observer came, which then heard `a: SUCCESS -> IDLE` while
// `a` had been IDLE at the attach.
TEST(BatchedTransitions, AnObserverAttachedAfterAWaiterHearsOnlyWhatHappened) {
  BT::BehaviorTreeFactory factory;
  BT::Tree* tree = nullptr;
  factory.registerSimpleAction("A", [](BT::TreeNode&) { return NodeStatus::SUCCESS; });
  factory.registerSimpleAction("B", [&](BT::TreeNode&) {
    tree->applyVisitor([](BT::TreeNode* node) {
      if (node->name() == "a") {
        EXPECT_EQ(node->waitValidStatus(), NodeStatus::SUCCESS);
      }
    });
    return NodeStatus::SUCCESS;
  });
  BT::Tree made = factory.createTreeFromText(
      mainTree(R"(<Sequence name="top"><A name="a"/><B name="b"/></Sequence>)"));
  tree = &made;
  BT::TreeNode* a = nullptr;
  made.applyVisitor([&](BT::TreeNode* node) {
    if (node->name() == "a") {
      a = node;
    }
  });
  ASSERT_NE(a, nullptr);
  {
    // An observer that comes and goes first, with nothing told to it.
    auto gone = a->subscribeToStatusChange(
        [](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus) {});
  }
  EXPECT_EQ(made.tickOnce(), NodeStatus::SUCCESS);
  std::vector<std::string> heard;
  auto subscriber = a->subscribeToStatusChange(
      [&heard](BT::TimePoint, const BT::TreeNode& node, NodeStatus prev,
               NodeStatus status) { heard.push_back(line(node, prev, status)); });
  EXPECT_EQ(made.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(heard, (std::vector<std::string>{"a:IDLE->RUNNING", "a:RUNNING->SUCCESS",
                                             "a:SUCCESS->IDLE"}));
}

namespace {

std::unique_ptr<BatchProbe> g_late_probe;
BT::Tree* g_attach_tree = nullptr;

// Attaches a batching observer to its own tree from inside its tick.
class AttachBatching : public BT::SyncActionNode {
 public:
  AttachBatching(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override {
    g_late_probe = std::make_unique<BatchProbe>(g_attach_tree->rootNode());
    return NodeStatus::SUCCESS;
  }
};

}  // namespace

// The tree batches for an observer attached before; a second one attached
// during the tick got the whole batch at its delivery, with the changes
// made before it existed (a sibling's RUNNING->SUCCESS; a .btlog's first
// record then lay before its start).
TEST(BatchedTransitions, AnObserverAttachedDuringATickGetsNoChangeMadeBeforeIt) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.registerNodeType<AttachBatching>("AttachBatching");
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence name="seq">
      <AsyncAction name="first"/>
      <AttachBatching name="attach"/>
    </Sequence>)"));
  g_attach_tree = &tree;
  BatchProbe early(tree.rootNode());
  tree.tickOnce();  // first RUNNING: attach is not ticked yet
  ASSERT_EQ(g_late_probe, nullptr);
  canopy_test::findNode<canopy_test::AsyncAction>(tree, "first")->result =
      NodeStatus::SUCCESS;
  tree.tickOnce();  // first RUNNING->SUCCESS, recorded; then attach
  g_attach_tree = nullptr;
  ASSERT_NE(g_late_probe, nullptr);
  const auto& late = g_late_probe->arrived;
  EXPECT_EQ(
      std::count(early.arrived.begin(), early.arrived.end(), "first:RUNNING->SUCCESS"),
      1);
  EXPECT_EQ(std::count(late.begin(), late.end(), "first:RUNNING->SUCCESS"), 0);
  // What came after the attach reaches it: the attaching node's completion,
  // the Sequence's, and the reset of both children.
  for (const char* expected : {"attach:IDLE->SUCCESS", "seq:RUNNING->SUCCESS",
                               "first:SUCCESS->IDLE", "attach:SUCCESS->IDLE"}) {
    EXPECT_EQ(std::count(late.begin(), late.end(), expected), 1) << expected;
  }
  g_late_probe.reset();
}
