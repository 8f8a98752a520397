// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// ThreadedAction: tick() on a worker thread, controlled by the test through
// a gate, so every step is deterministic (no timing assumptions).
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/clock.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

// A one-shot gate the test opens to let the worker finish.
class Gate {
 public:
  void open() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = true;
    }
    cv_.notify_all();
  }
  // Waits until open, or until `stop` returns true (polled every 1 ms).
  template <typename Stop>
  bool wait(Stop stop) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!open_) {
      if (stop()) {
        return false;
      }
      cv_.wait_for(lock, std::chrono::milliseconds(1));
    }
    return true;
  }
  void reset() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = false;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool open_ = false;
};

class GatedWorker : public BT::ThreadedAction {
 public:
  GatedWorker(const std::string& name, const BT::NodeConfig& config, Gate* gate)
      : BT::ThreadedAction(name, config), gate_(gate) {}
  static BT::PortsList providedPorts() { return {BT::OutputPort<int>("result")}; }

  NodeStatus tick() override {
    worker_thread = std::this_thread::get_id();
    started++;
    if (!gate_->wait([this] { return isHaltRequested(); })) {
      stopped_by_halt++;
      if (throw_when_halted) {
        throw std::runtime_error("cancelled");  // some workers answer a halt so
      }
      return NodeStatus::FAILURE;  // ignored: the node was halted
    }
    static_cast<void>(setOutput("result", 42));  // a write from the worker thread
    if (throw_in_tick) {
      throw std::runtime_error("worker failure");
    }
    return outcome;
  }
  void halt() override {
    halts++;
    BT::ThreadedAction::halt();
  }

  Gate* gate_;
  std::atomic<int> halts{0};
  std::atomic<int> started{0};
  std::atomic<int> stopped_by_halt{0};
  std::thread::id worker_thread;
  NodeStatus outcome = NodeStatus::SUCCESS;
  bool throw_in_tick = false;
  bool throw_when_halted = false;
};

// A reactive parent whose condition `ok` can stop the worker `w`.
constexpr const char* kConditionOverWorker = R"(
    <ReactiveSequence>
      <TestCondition name="ok"/>
      <GatedWorker name="w"/>
    </ReactiveSequence>)";

struct ThreadedFixture : ::testing::Test {
  Gate gate;
  BT::BehaviorTreeFactory factory;
  void SetUp() override {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<GatedWorker>("GatedWorker", &gate);
  }
};

// Ticks until the result is not RUNNING, sleeping on the wake-up signal the
// worker emits when it finishes (bounded: a hang fails the test).
NodeStatus tickUntilDone(BT::Tree& tree) {
  for (int i = 0; i < 10000; i++) {
    const NodeStatus status = tree.tickOnce();
    if (status != NodeStatus::RUNNING) {
      return status;
    }
    tree.sleep(std::chrono::milliseconds(100));
  }
  return NodeStatus::RUNNING;
}

}  // namespace

TEST_F(ThreadedFixture, TickRunsOnAWorkerAndNeverBlocksTheTree) {
  auto tree =
      factory.createTreeFromText(mainTree(R"(<GatedWorker name="w" result="{r}"/>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  // tick 1: the worker starts and waits at the gate: RUNNING at once
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  // tick 2: still waiting: RUNNING again, the tree thread is not blocked
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  gate.open();
  // the worker finishes and wakes the tree; the result is collected
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);
  EXPECT_NE(worker->worker_thread, std::this_thread::get_id());
  EXPECT_EQ(worker->started.load(), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("r"), 42);
}

TEST_F(ThreadedFixture, StatusChangesAreObservedOnTheTreeThread) {
  auto tree = factory.createTreeFromText(mainTree(R"(<GatedWorker name="w"/>)"));
  std::vector<std::thread::id> threads;
  auto subscriber = tree.rootNode()->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus) {
        threads.push_back(std::this_thread::get_id());
      });
  gate.open();
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);
  ASSERT_GE(threads.size(), 2u);  // IDLE->RUNNING, RUNNING->SUCCESS (and ->IDLE)
  for (const auto& id : threads) {
    EXPECT_EQ(id, std::this_thread::get_id());
  }
}

TEST_F(ThreadedFixture, ReactiveParentHaltsTheWorker) {
  auto tree = factory.createTreeFromText(mainTree(kConditionOverWorker));
  auto* ok = canopy_test::findNode<canopy_test::TestCondition>(tree, "ok");
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  // tick 1: ok SUCCESS, w RUNNING (worker waits at the gate)
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  // tick 2: ok FAILURE -> w halted: halt() waits for the worker to see it
  ok->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(worker->stopped_by_halt.load(), 1);
  EXPECT_TRUE(worker->isHaltRequested());
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
  // a new activation clears the halt request
  ok->result = NodeStatus::SUCCESS;
  gate.open();
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);
  EXPECT_EQ(worker->started.load(), 2);
}

TEST_F(ThreadedFixture, ExceptionInTheWorker_IsRethrownWithTheNodePath) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><GatedWorker name="w"/></Sequence>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  worker->throw_in_tick = true;
  gate.open();
  try {
    tickUntilDone(tree);
    FAIL() << "expected NodeExecutionError";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_name, "w");
    EXPECT_EQ(err.originalMessage(), "worker failure");
    EXPECT_THROW(std::rethrow_exception(err.originalException()), std::runtime_error);
  }
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
  tree.haltTree();
  worker->throw_in_tick = false;
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);
}

// An observer that throws when the node is reset after its worker's error
// (what tick() threw, or the RUNNING it must not return): the worker's error
// reaches the caller (the first error wins, as among observers); the
// observer's replaced it.
TEST_F(ThreadedFixture, AnObserversErrorOnTheResetAfterTheWorkersError_DoesNotReplaceIt) {
  for (const bool throws : {true, false}) {
    SCOPED_TRACE(throws ? "tick() throws" : "tick() returns RUNNING");
    gate.reset();
    auto tree = factory.createTreeFromText(mainTree(R"(<GatedWorker name="w"/>)"));
    auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
    worker->throw_in_tick = throws;
    worker->outcome = NodeStatus::RUNNING;
    auto subscriber = worker->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
          if (status == NodeStatus::IDLE) {
            throw std::runtime_error("observer failure");
          }
        });
    gate.open();
    try {
      tickUntilDone(tree);
      FAIL() << "expected NodeExecutionError";
    } catch (const BT::NodeExecutionError& err) {
      EXPECT_EQ(err.failedNode().node_name, "w");
      EXPECT_EQ(
          err.originalMessage(),
          throws ? "worker failure" : "ThreadedAction::tick() must not return RUNNING");
    } catch (const std::exception& err) {
      FAIL() << "the observer's error: " << err.what();
    }
    EXPECT_EQ(worker->status(), NodeStatus::IDLE);
  }
}

TEST_F(ThreadedFixture, TickReturningIdle_IsAnErrorNamingTheNode) {
  // IDLE is not a result (4.x threw from setStatus); it was taken for FAILURE.
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Fallback><GatedWorker name="w"/><AlwaysSuccess/></Fallback>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  worker->outcome = NodeStatus::IDLE;
  gate.open();
  try {
    tickUntilDone(tree);
    FAIL() << "expected NodeExecutionError";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_name, "w");
    EXPECT_EQ(err.originalMessage(), "ThreadedAction::tick() must not return IDLE");
  }
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
  tree.haltTree();
  worker->outcome = NodeStatus::FAILURE;
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);  // the Fallback's second child
  EXPECT_EQ(worker->started.load(), 2);
}

TEST_F(ThreadedFixture, PreConditionsAreCheckedBeforeTheWorkerStarts) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <Script code="go := false; done := 0"/>
      <GatedWorker name="w" _skipIf="!go" _onSuccess="done := 1"/>
    </Sequence>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  // tick: _skipIf is true -> the worker is never started
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(worker->started.load(), 0);
  // with go: the worker runs, _onSuccess runs when its result is collected
  tree.rootBlackboard()->set("go", true);
  auto again = factory.createTreeFromText(mainTree(R"(
    <GatedWorker name="w" _onSuccess="done := 1"/>)"));
  gate.open();
  EXPECT_EQ(tickUntilDone(again), NodeStatus::SUCCESS);
  EXPECT_EQ(again.rootBlackboard()->get<int>("done"), 1);
}

TEST_F(ThreadedFixture, PostTickHookSeesEveryRunningTick_AndItsSubstituteStopsTheWorker) {
  // 11 §2 step 6: the post-tick callback runs after every tick with its
  // result, RUNNING included, as for a StatefulActionNode (it ran only when
  // the worker's result was collected, so a Groot2 POST breakpoint or
  // replacement never acted on a running worker).
  auto tree = factory.createTreeFromText(mainTree(R"(<GatedWorker name="w"/>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  std::vector<NodeStatus> seen;
  NodeStatus substitute = NodeStatus::IDLE;  // IDLE: no substitution
  worker->setPostTickFunction([&](BT::TreeNode&, NodeStatus status) {
    seen.push_back(status);
    return substitute;
  });
  // tick | worker       | post-tick hook sees | result
  //  1   | started      | RUNNING             | RUNNING
  //  2   | at the gate  | RUNNING             | RUNNING
  //  3   | at the gate  | RUNNING -> FAILURE  | FAILURE, worker halted
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  substitute = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(seen, (std::vector<NodeStatus>(3, NodeStatus::RUNNING)));
  EXPECT_EQ(worker->stopped_by_halt.load(), 1);
  // The next activation starts a new worker; its result reaches the hook.
  substitute = NodeStatus::IDLE;
  seen.clear();
  gate.open();
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);
  EXPECT_EQ(worker->started.load(), 2);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), NodeStatus::SUCCESS);
}

TEST_F(ThreadedFixture, StartsItsWorkerBeforeAnObserverOfItsStartCanThrow) {
  // A status observer that throws on IDLE -> RUNNING: the node was left
  // RUNNING with "the worker is busy" stored and no worker, so every later
  // tick returned RUNNING (tickWhileRunning hung).
  auto tree = factory.createTreeFromText(mainTree(R"(<GatedWorker name="w"/>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  bool thrown = false;
  auto subscriber = worker->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus prev, NodeStatus status) {
        if (prev == NodeStatus::IDLE && status == NodeStatus::RUNNING && !thrown) {
          thrown = true;
          throw std::runtime_error("observer failure");
        }
      });
  EXPECT_THROW(tree.tickOnce(), std::exception);
  gate.open();
  NodeStatus status = tree.tickOnce();
  for (int i = 0; i < 100 && status == NodeStatus::RUNNING; i++) {  // bounded: no hang
    tree.sleep(std::chrono::milliseconds(20));
    status = tree.tickOnce();
  }
  EXPECT_EQ(status, NodeStatus::SUCCESS);
  EXPECT_EQ(worker->started.load(), 1);
}

TEST_F(ThreadedFixture, WhileTurningFalse_HaltsTheRunningWorker) {
  auto bb = BT::Blackboard::create();
  bb->set("keep", true);
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><GatedWorker name="w" _while="keep"/></Sequence>)"), bb);
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  // tick 1: w RUNNING; tick 2: keep false -> w halted, SKIPPED -> Sequence SKIPPED
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  bb->set("keep", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(worker->stopped_by_halt.load(), 1);
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
}

// Waits until the worker has stored its result (it wakes the tree after).
void waitForTheWorkersResult(BT::Tree& tree) {
  ASSERT_TRUE(tree.wakeUpSignal()->waitFor(std::chrono::seconds(10)));
}

// A worker that finished inside its Timeout: its result, not FAILURE, when
// the next tick comes after the deadline (a fixed-rate loop's tick). 4.x's
// timer found the SUCCESS its worker had stored; the timer here found the
// node still RUNNING (results are published on the tick thread) and failed
// it, halting work that was done.
TEST_F(ThreadedFixture,
       FinishedInsideItsTimeout_KeepsItsResultWhenTickedAfterTheDeadline) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Timeout msec="300"><GatedWorker name="w"/></Timeout>)"));
  auto clock = std::make_shared<BT::ManualClock>();
  tree.setClock(clock);
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  gate.open();
  waitForTheWorkersResult(tree);
  clock->advance(std::chrono::milliseconds(400));  // the deadline passes
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(worker->halts.load(), 0);
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
}

// Finished after the deadline: FAILURE, and halted (halt(), `_onHalted`),
// as 4.x's timer halted it at the deadline; its success is not published.
TEST_F(ThreadedFixture, FinishedAfterItsTimeout_FailsAndIsHalted) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Timeout msec="300">
      <GatedWorker name="w" _onHalted="halted := true" _onSuccess="succeeded := true"/>
    </Timeout>)"));
  auto clock = std::make_shared<BT::ManualClock>();
  tree.setClock(clock);
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock->advance(std::chrono::milliseconds(400));
  gate.open();
  waitForTheWorkersResult(tree);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(worker->halts.load(), 1);
  EXPECT_TRUE(tree.rootBlackboard()->get<bool>("halted"));
  EXPECT_FALSE(tree.rootBlackboard()->getEntry("succeeded"));
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
}

// A post-condition that throws while a parent stops a finished worker: the
// error reaches the tick and the node is still left IDLE, as a halt that
// throws leaves it (it stayed RUNNING, and the next tick took it for done).
TEST_F(ThreadedFixture, AFinishedWorkersPostConditionThrowingWhileStopped_LeavesItIdle) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <ReactiveSequence>
      <TestCondition name="ok"/>
      <GatedWorker name="w" _onSuccess="x := missing_entry"/>
    </ReactiveSequence>)"));
  auto* ok = canopy_test::findNode<canopy_test::TestCondition>(tree, "ok");
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  gate.open();
  waitForTheWorkersResult(tree);
  ok->result = NodeStatus::FAILURE;
  EXPECT_ANY_THROW(tree.tickOnce());
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
  EXPECT_EQ(worker->halts.load(), 0);
}

// A parent that stops a worker whose work is done does not halt it: 4.x's
// parent found the result the worker had stored and only reset the child,
// so neither halt() nor `_onHalted` ran. The result is published first.
TEST_F(ThreadedFixture,
       AParentStoppingAFinishedWorker_PublishesItsResultAndHaltsNothing) {
  auto tree = factory.createTreeFromText(mainTree(R"(
    <ReactiveSequence>
      <TestCondition name="ok"/>
      <GatedWorker name="w" _onHalted="halted := true" _onSuccess="succeeded := true"/>
    </ReactiveSequence>)"));
  auto* ok = canopy_test::findNode<canopy_test::TestCondition>(tree, "ok");
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  std::vector<std::pair<NodeStatus, NodeStatus>> changes;
  auto subscriber = worker->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus prev, NodeStatus status) {
        changes.emplace_back(prev, status);
      });
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  gate.open();
  waitForTheWorkersResult(tree);
  ok->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(worker->halts.load(), 0);
  EXPECT_FALSE(tree.rootBlackboard()->getEntry("halted"));
  EXPECT_TRUE(tree.rootBlackboard()->get<bool>("succeeded"));
  EXPECT_EQ(changes, (std::vector<std::pair<NodeStatus, NodeStatus>>{
                         {NodeStatus::IDLE, NodeStatus::RUNNING},
                         {NodeStatus::RUNNING, NodeStatus::SUCCESS},
                         {NodeStatus::SUCCESS, NodeStatus::IDLE}}));
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
}

// haltNode() called by user code (a custom control restarting its child)
// halts a finished worker as 4.x's did: halt(), `_onHalted`, IDLE, and the
// next tick starts new work. It published the stale SUCCESS instead, so the
// next tick returned it without running the work again.
TEST_F(ThreadedFixture, HaltNodeOfAFinishedWorker_HaltsItAndTheNextTickStartsAgain) {
  auto tree = factory.createTreeFromText(
      mainTree(R"(<GatedWorker name="w" _onHalted="halted := true"/>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  EXPECT_EQ(worker->executeTick(), NodeStatus::RUNNING);
  gate.open();
  waitForTheWorkersResult(tree);
  worker->haltNode();
  EXPECT_EQ(worker->halts.load(), 1);
  EXPECT_EQ(worker->status(), NodeStatus::IDLE);
  EXPECT_TRUE(tree.rootBlackboard()->get<bool>("halted"));
  EXPECT_EQ(worker->executeTick(), NodeStatus::RUNNING);  // new work
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);
  EXPECT_EQ(worker->started.load(), 2);
}

// Work that failed with an exception, stopped by its parent before a tick
// collected the result: the error is thrown by the node's next tick, before
// new work starts (it was lost: the next start cleared it), as 4.x threw it
// at the next tick.
TEST_F(ThreadedFixture, ErrorOfWorkStoppedBeforeItWasCollected_IsThrownByTheNextTick) {
  auto tree = factory.createTreeFromText(mainTree(kConditionOverWorker));
  auto* ok = canopy_test::findNode<canopy_test::TestCondition>(tree, "ok");
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  worker->throw_in_tick = true;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  gate.open();
  waitForTheWorkersResult(tree);
  ok->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // w stopped, its error not collected
  ok->result = NodeStatus::SUCCESS;
  try {
    tree.tickOnce();
    FAIL() << "expected the stopped work's error";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_name, "w");
    EXPECT_EQ(err.originalMessage(), "worker failure");
  }
  EXPECT_EQ(worker->started.load(), 1);  // nothing new started before the throw
  tree.haltTree();
  worker->throw_in_tick = false;
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);  // thrown once
  EXPECT_EQ(worker->started.load(), 2);
}

// An exception thrown by work that was still running when the halt came is
// how it answered the halt: dropped with it, not thrown by the next tick.
TEST_F(ThreadedFixture, ErrorThrownByWorkAnsweringAHalt_IsDropped) {
  auto tree = factory.createTreeFromText(mainTree(R"(<GatedWorker name="w"/>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  worker->throw_when_halted = true;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(worker->stopped_by_halt.load(), 1);
  worker->throw_when_halted = false;
  gate.open();
  EXPECT_EQ(tickUntilDone(tree), NodeStatus::SUCCESS);
}

TEST_F(ThreadedFixture, DestroyingTheTree_HaltsAndJoinsTheWorker) {
  std::atomic<int>* stopped = nullptr;
  GatedWorker* worker = nullptr;
  {
    auto tree = factory.createTreeFromText(mainTree(R"(<GatedWorker name="w"/>)"));
    worker = canopy_test::findNode<GatedWorker>(tree, "w");
    stopped = &worker->stopped_by_halt;
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(stopped->load(), 0);
    EXPECT_EQ(worker->stopped_by_halt.load(), 0);
  }  // the destructor halts w: its worker returns and is joined (no hang, no leak)
  SUCCEED();
}

TEST_F(ThreadedFixture, HaltFromTheTreeWhileTheWorkerRuns_DoesNotDeadlock) {
  auto tree = factory.createTreeFromText(mainTree(R"(<GatedWorker name="w"/>)"));
  auto* worker = canopy_test::findNode<GatedWorker>(tree, "w");
  for (int round = 0; round < 20; round++) {
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
    tree.haltTree();
    EXPECT_EQ(worker->status(), NodeStatus::IDLE);
  }
  EXPECT_EQ(worker->stopped_by_halt.load(), 20);
}

namespace {
class PollsHalt : public BT::ThreadedAction {
 public:
  PollsHalt(const std::string& name, const BT::NodeConfig& config)
      : BT::ThreadedAction(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    while (!isHaltRequested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    halted_runs++;
    return NodeStatus::SUCCESS;
  }
  static inline std::atomic<int> halted_runs{0};
};
}  // namespace

// haltTree() from another thread is not thread-safe (07 §7: use
// requestHalt()), but a common 4.x pattern: the halt and the tick collecting
// the worker's result both joined the worker, which hung every time.
TEST(ThreadedActionHaltedFromAnotherThread, TheLoopAndTheHaltBothReturn) {
#if defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "racy by design (07 §7); ThreadSanitizer would report it";
#endif
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<PollsHalt>("PollsHalt");
  for (int round = 0; round < 5; round++) {
    auto tree = factory.createTreeFromText(mainTree("<PollsHalt/>"));
    std::atomic<bool> stop{false};
    std::atomic<bool> finished{false};
    std::thread watchdog([&finished] {
      for (int i = 0; i < 3000 && !finished; i++) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (!finished) {
        std::fprintf(stderr, "haltTree from another thread hung\n");
        std::abort();
      }
    });
    std::thread halter([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      tree.haltTree();
      stop = true;
    });
    while (!stop) {
      tree.tickOnce();
      tree.sleep(std::chrono::milliseconds(5));
    }
    halter.join();
    finished = true;
    watchdog.join();
    EXPECT_GE(PollsHalt::halted_runs.load(), round + 1);  // the halt reached the worker
  }
}
