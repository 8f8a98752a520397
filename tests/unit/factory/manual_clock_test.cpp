// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The ManualClock: every timed behaviour of a tree (Delay, Timeout, Sleep,
// TestNode delays, tickWhileRunning's pause, blackboard and logger time
// stamps) follows the tree's clock, so hours of virtual time pass in
// microseconds and every tick is deterministic.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_observer.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::mainTree;
using std::chrono::milliseconds;
using std::chrono::minutes;
using std::chrono::seconds;

class ManualClockTest : public ::testing::Test {
 protected:
  ManualClockTest() {
    canopy_test::registerTestNodes(factory);
    factory.setClock(clock);
  }
  BT::Tree create(const std::string& body) {
    return factory.createTreeFromText(mainTree(body));
  }

  std::shared_ptr<BT::ManualClock> clock = std::make_shared<BT::ManualClock>();
  BT::BehaviorTreeFactory factory;
};

}  // namespace

TEST_F(ManualClockTest, TenMinuteTimeoutExpiresExactlyWhenTheClockPassesIt) {
  auto tree = create(R"(<Timeout msec="600000"><AsyncAction name="work"/></Timeout>)");
  auto* work = findNode<AsyncAction>(tree, "work");
  EXPECT_EQ(tree.clock(), clock);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock->advance(minutes(9) + seconds(59));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(work->halts, 0);
  clock->advance(seconds(1));  // exactly 10 minutes: the timer has fired on return
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(work->halts, 1);
}

TEST_F(ManualClockTest, DelayTicksItsChildOnlyAfterTheDelayOfVirtualTime) {
  auto tree = create(R"(<Delay delay_msec="250"><SyncAction name="child"/></Delay>)");
  auto* child = findNode<canopy_test::SyncAction>(tree, "child");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock->advance(milliseconds(249));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(child->ticks, 0);
  clock->advance(milliseconds(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(child->ticks, 1);
}

TEST_F(ManualClockTest, SleepNodeCompletesOnlyWhenAdvanced) {
  auto tree = create(R"(<Sleep msec="3600000"/>)");  // one hour
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  for (int i = 0; i < 59; i++) {
    clock->advance(minutes(1));
    ASSERT_EQ(tree.tickOnce(), NodeStatus::RUNNING) << "minute " << i + 1;
  }
  clock->advance(minutes(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(ManualClockTest, TickWhileRunningLetsVirtualTimePassInsteadOfWaiting) {
  auto tree = create(R"(<Sleep msec="7200000"/>)");  // two hours of virtual time
  const auto wall_start = std::chrono::steady_clock::now();
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(1000)), NodeStatus::SUCCESS);
  EXPECT_EQ(clock->now(), std::chrono::hours(2));  // 7200 sleeps of one second
  EXPECT_LT(std::chrono::steady_clock::now() - wall_start, seconds(60));
}

// Real work on a worker thread: virtual time must not run ahead of it. Before,
// each sleep advanced the clock at once, the loop spun, and the Timeout
// expired in virtual time long before the worker's 30 ms had passed.
class RealWorkOnAWorker : public BT::ThreadedAction {
 public:
  RealWorkOnAWorker(const std::string& name, const BT::NodeConfig& config)
      : BT::ThreadedAction(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    std::this_thread::sleep_for(milliseconds(30));
    return NodeStatus::SUCCESS;
  }
};

TEST_F(ManualClockTest, TickWhileRunningWaitsInRealTimeWhileAWorkerRuns) {
  factory.registerNodeType<RealWorkOnAWorker>("RealWorkOnAWorker");
  // Then, with the worker done (no longer counted), two hours of Sleep pass
  // at once again: 7200 sleeps, each a second of real time if it were.
  auto tree = create(R"(<Sequence>
                          <Timeout msec="60000"><RealWorkOnAWorker/></Timeout>
                          <Sleep msec="7200000"/>
                        </Sequence>)");
  const auto wall_start = std::chrono::steady_clock::now();
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(1000)), NodeStatus::SUCCESS);
  // The worker's signal ended the first sleep (a second of real time at
  // most): the clock moved by whole seconds only while no signal came.
  EXPECT_GE(clock->now(), std::chrono::hours(2));
  EXPECT_LT(clock->now(), std::chrono::hours(2) + seconds(60));
  EXPECT_LT(std::chrono::steady_clock::now() - wall_start, seconds(60));
}

TEST_F(ManualClockTest, HaltedSleepDoesNotCompleteLater) {
  auto tree = create(R"(<Sleep msec="1000"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  clock->advance(seconds(5));
  // a fresh start: the old timer was cancelled, a new one starts now
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock->advance(milliseconds(999));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock->advance(milliseconds(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(ManualClockTest, BlackboardAndLoggerTimeStampsAreVirtual) {
  auto tree =
      create(R"(<Sequence><Script code="x := 1"/><AlwaysSuccess name="ok"/></Sequence>)");
  BT::TreeObserver observer(tree);
  clock->advance(seconds(42));
  tree.tickOnce();
  auto stamped = tree.rootBlackboard()->getStamped<int>("x");
  ASSERT_TRUE(stamped) << stamped.error();
  EXPECT_EQ(stamped->stamp.time, seconds(42));
  // ManualClock's time points are origin (the epoch by default) + now()
  EXPECT_EQ(observer.getStatistics("ok").last_timestamp, seconds(42));
}

TEST_F(ManualClockTest, ATreeTickedInsideAnotherKeepsEachTreesWriteTime) {
  // The inner tree has the default clock; the outer tick's writes share the
  // time read at its first write, before and after the inner tick, even though
  // the manual clock moves while the inner tree runs.
  BT::BehaviorTreeFactory inner_factory;
  auto inner = inner_factory.createTreeFromText(mainTree(R"(<Script code="b := 1"/>)"));
  factory.registerSimpleAction("TickInner", [&](BT::TreeNode&) {
    inner.tickOnce();
    clock->advance(seconds(1));
    return NodeStatus::SUCCESS;
  });
  auto outer = create(R"(<Sequence><Script code="a := 1"/><TickInner/>)"
                      R"(<Script code="c := 1"/></Sequence>)");
  clock->advance(seconds(42));
  const auto before = std::chrono::steady_clock::now().time_since_epoch();
  EXPECT_EQ(outer.tickOnce(), NodeStatus::SUCCESS);
  const auto after = std::chrono::steady_clock::now().time_since_epoch();
  const auto a = outer.rootBlackboard()->getStamped<int>("a");
  const auto c = outer.rootBlackboard()->getStamped<int>("c");
  const auto b = inner.rootBlackboard()->getStamped<int>("b");
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->stamp.time, seconds(42));
  EXPECT_EQ(c->stamp.time, seconds(42));  // not 43 s, not the inner tree's clock
  // The inner write has the steady clock's time.
  EXPECT_GE(b->stamp.time, before - milliseconds(50));
  EXPECT_LE(b->stamp.time, after + milliseconds(50));
}

TEST_F(ManualClockTest, ClocksOfSeveralTreesAdvanceTogether) {
  auto first = create(R"(<Sleep msec="100"/>)");
  auto second = create(R"(<Sleep msec="200"/>)");
  first.tickOnce();
  second.tickOnce();
  clock->advance(milliseconds(150));
  EXPECT_EQ(first.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(second.tickOnce(), NodeStatus::RUNNING);
  clock->advance(milliseconds(50));
  EXPECT_EQ(second.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(ManualClockTest, SetClockOnARunningTreeIsRefused) {
  auto tree = create(R"(<AsyncAction name="work"/>)");
  tree.tickOnce();
  EXPECT_THROW(tree.setClock(BT::SteadyClock::shared()), BT::LogicError);
  tree.haltTree();
  tree.setClock(BT::SteadyClock::shared());
  EXPECT_EQ(tree.clock(), BT::SteadyClock::shared());
}

namespace {
// A plain synchronous leaf: ticked on the inline path, it is not RUNNING
// while it ticks, so only the tick in progress shows that setClock would
// replace the context that tick uses.
class SetsItsTreesClock : public BT::SyncActionNode {
 public:
  SetsItsTreesClock(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    status_during_tick = status();
    try {
      tree->setClock(BT::SteadyClock::shared());
    } catch (const BT::LogicError& e) {
      error = e.what();
    }
    return NodeStatus::SUCCESS;
  }
  BT::Tree* tree = nullptr;
  NodeStatus status_during_tick = NodeStatus::SKIPPED;
  std::string error;
};

// A plain synchronous leaf that ticks another tree.
class TicksAnotherTree : public BT::SyncActionNode {
 public:
  TicksAnotherTree(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return other->tickOnce(); }
  BT::Tree* other = nullptr;
};
}  // namespace

TEST_F(ManualClockTest, SetClockFromInsideTheTreesOwnTickIsRefused) {
  factory.registerNodeType<SetsItsTreesClock>("SetsItsTreesClock");
  auto tree = create(R"(<SetsItsTreesClock name="leaf"/>)");
  auto* leaf = findNode<SetsItsTreesClock>(tree, "leaf");
  leaf->tree = &tree;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(leaf->status_during_tick, NodeStatus::IDLE);  // no RUNNING node to refuse it
  EXPECT_NE(leaf->error.find("called while the tree is being ticked"), std::string::npos)
      << leaf->error;
  EXPECT_EQ(tree.clock(), clock);  // unchanged
  tree.setClock(BT::SteadyClock::shared());  // between ticks: fine
  EXPECT_EQ(tree.clock(), BT::SteadyClock::shared());
}

TEST_F(ManualClockTest, SetClockFromATreeTickedInsideTheTreesTickIsRefused) {
  // The outer tree's leaf root ticks an inner tree whose leaf sets the outer
  // tree's clock: the innermost tick on the thread is the inner tree's, and
  // the outer tick would go on with a freed context.
  factory.registerNodeType<SetsItsTreesClock>("SetsItsTreesClock");
  factory.registerNodeType<TicksAnotherTree>("TicksAnotherTree");
  auto outer = create(R"(<TicksAnotherTree name="outer_leaf"/>)");
  auto inner = create(R"(<SetsItsTreesClock name="inner_leaf"/>)");
  findNode<TicksAnotherTree>(outer, "outer_leaf")->other = &inner;
  auto* inner_leaf = findNode<SetsItsTreesClock>(inner, "inner_leaf");
  inner_leaf->tree = &outer;
  EXPECT_EQ(outer.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_NE(inner_leaf->error.find("called while the tree is being ticked"), std::string::npos)
      << inner_leaf->error;
  EXPECT_EQ(outer.clock(), clock);
}

TEST_F(ManualClockTest, SetClockFromAStatusCallbackIsRefused) {
  // The callbacks of haltTree() and of the completed root's reset run outside
  // the tick; they still read the context setClock would free.
  for (const bool halted : {true, false}) {
    auto tree = create(halted ? R"(<Sequence><Sleep msec="1000"/></Sequence>)"
                              : R"(<Sequence><AlwaysSuccess/></Sequence>)");
    std::string error;
    auto subscription = tree.rootNode()->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus now) {
          if (now == NodeStatus::IDLE) {
            try {
              tree.setClock(BT::SteadyClock::shared());
            } catch (const BT::LogicError& e) {
              error = e.what();
            }
          }
        });
    EXPECT_EQ(tree.tickOnce(), halted ? NodeStatus::RUNNING : NodeStatus::SUCCESS);
    if (halted) {
      tree.haltTree();
    }
    EXPECT_NE(error.find("while a status change of the tree is being notified"),
              std::string::npos)
        << halted << ": " << error;
    EXPECT_EQ(tree.clock(), clock) << halted;
    subscription.reset();
    tree.setClock(BT::SteadyClock::shared());  // afterwards: fine
    EXPECT_EQ(tree.clock(), BT::SteadyClock::shared());
  }
}

TEST_F(ManualClockTest, SetClockFromTheCallbackOfANodeWithItsOwnSignalIsRefused) {
  // A node given a signal by setWakeUpInstance has a context of its own,
  // which its notification reads and setClock's initialize() replaces.
  auto tree = create(R"(<AlwaysSuccess name="leaf"/>)");
  tree.rootNode()->setWakeUpInstance(std::make_shared<BT::WakeUpSignal>());
  std::string error;
  auto subscription = tree.rootNode()->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus now) {
        if (now == NodeStatus::IDLE) {
          try {
            tree.setClock(std::make_shared<BT::ManualClock>());
          } catch (const BT::LogicError& e) {
            error = e.what();
          }
        }
      });
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_NE(error.find("while a status change of the tree is being notified"),
            std::string::npos)
      << error;
  EXPECT_EQ(tree.clock(), clock);
}

TEST_F(ManualClockTest, AHaltRequestedBeforeSetClockIsStillCarriedOut) {
  auto tree = create(R"(<Script code="ran := true"/>)");
  std::thread([&tree] { tree.requestHalt(); }).join();
  tree.setClock(std::make_shared<BT::ManualClock>());
  EXPECT_EQ(tree.tickOnce(), NodeStatus::IDLE);  // the halt, not a tick
  EXPECT_FALSE(tree.rootBlackboard()->getEntry("ran"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(ManualClockTest, OtherThreadsWakingOrHaltingTheTreeDuringSetClockAreSafe) {
  // requestHalt() and emitWakeUpSignal() are thread-safe; setClock, between
  // ticks, replaces the context they use (ASan saw them read the freed one).
  auto tree = create(R"(<AlwaysSuccess/>)");
  std::atomic<bool> stop{false};
  std::atomic<int> calls{0};
  std::thread other([&] {
    while (!stop.load()) {
      if (calls.fetch_add(1) % 2 == 0) {
        tree.emitWakeUpSignal();
      } else {
        tree.requestHalt();
      }
      EXPECT_NE(tree.wakeUpSignal(), nullptr);
    }
  });
  int completed = 0;
  for (int i = 0; i < 20000; ++i) {
    tree.setClock(i % 2 == 0 ? std::shared_ptr<BT::TreeClock>(clock)
                             : BT::SteadyClock::shared());
    const NodeStatus status = tree.tickOnce();
    EXPECT_TRUE(status == NodeStatus::SUCCESS || status == NodeStatus::IDLE);
    completed += status == NodeStatus::SUCCESS ? 1 : 0;
  }
  stop = true;
  other.join();
  EXPECT_GT(calls.load(), 0);
  EXPECT_LE(completed, 20000);
}

TEST_F(ManualClockTest, OtherThreadsHaltingATreeBeingReplacedAreSafe) {
  // The reload pattern: a watchdog halts the tree while the tick thread
  // assigns a newly created one to it (ASan saw the freed context read).
  BT::Tree tree = create(R"(<AlwaysSuccess/>)");
  std::atomic<bool> stop{false};
  std::thread watchdog([&] {
    while (!stop.load()) {
      tree.requestHalt();
      tree.emitWakeUpSignal();
    }
  });
  int ticks = 0;
  for (int i = 0; i < 2000; ++i) {
    tree = create(R"(<AlwaysSuccess/>)");
    ticks += tree.tickOnce() == NodeStatus::SUCCESS ? 1 : 0;
  }
  stop = true;
  watchdog.join();
  EXPECT_LE(ticks, 2000);
  EXPECT_NE(tree.wakeUpSignal(), nullptr);
}

TEST_F(ManualClockTest, SetWakeUpInstanceKeepsTheTreesClock) {
  // 4.x's setWakeUpInstance gives a node a signal; its Sleep still reads the
  // tree's clock (it waited in real time, and a ManualClock tree hung).
  auto tree = create(R"(<Sleep name="nap" msec="60000"/>)");
  tree.rootNode()->setWakeUpInstance(tree.wakeUpSignal());
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock->advance(seconds(61));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(ManualClock, NegativeAdvanceIsIgnoredAndOriginShiftsTimePoints) {
  const BT::TimePoint origin{std::chrono::hours(1000)};
  BT::ManualClock clock(origin);
  clock.advance(seconds(3));
  clock.advance(seconds(-10));
  EXPECT_EQ(clock.now(), seconds(3));
  EXPECT_EQ(clock.toTimePoint(clock.now()), origin + seconds(3));
}

// advance() on another thread waits for the timers it made due. A Timeout
// whose Sleep child completes in the same step cancels its own due timer on
// the tick thread; the timer thread, which never saw it, did not wake the
// waiting advance(), which then waited for good (every tree on the clock
// stuck RUNNING). Each tree here is that race, run to its end; a stuck
// advance() shows as a tree making no progress, reported and ended.
TEST_F(ManualClockTest, AnAdvanceOnAnotherThreadReturnsWhenTheTickCancelsADueTimer) {
  constexpr int kTrees = 200;
  std::vector<BT::Tree> trees;
  for (int i = 0; i < kTrees; i++) {
    trees.push_back(create(R"(<Timeout msec="7"><Sleep msec="7"/></Timeout>)"));
  }
  std::atomic<bool> stop{false};
  std::thread advancing([&] {
    while (!stop) {
      clock->advance(milliseconds(7));
    }
  });
  int completed = 0;
  for (BT::Tree& tree : trees) {
    const auto start = std::chrono::steady_clock::now();
    while (tree.tickOnce() == NodeStatus::RUNNING) {
      std::this_thread::yield();
      if (std::chrono::steady_clock::now() - start > seconds(10)) {
        // The advancing thread cannot be joined: end here, failing.
        std::fprintf(stderr,
                     "tree %d of %d still RUNNING after 10 s: advance() is stuck\n",
                     completed, kTrees);
        std::_Exit(1);
      }
    }
    completed++;
  }
  stop = true;
  advancing.join();
  EXPECT_EQ(completed, kTrees);
}
