// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Delay, Timeout and Sleep (spec 03 §4.6, §4.7, §5.6; 07 §4-§5). These nodes
// use a real steady-clock timer today: delays are kept small and the tests
// wait with Tree::sleep() (which returns early on the timer's wake-up signal)
// and assert statuses, never durations. A `tree.sleep(long)` returning true
// proves that the timer emitted the wake-up signal; a short sleep returning
// false proves that a cancelled timer did not.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "behaviortree_cpp/actions/always_success_node.h"
#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/decorators/delay_node.h"
#include "test_nodes.h"

namespace {

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::mainTree;
using canopy_test::SyncAction;
using std::chrono::milliseconds;

// Generous upper bound for a wake-up that should come after ~30 ms.
constexpr milliseconds kWakeUpBound{5000};
// Window in which a cancelled 30 ms timer would have fired.
constexpr milliseconds kQuietWindow{120};

/// A never-ending async action that records the thread running onHalted().
class HaltThreadAction : public BT::StatefulActionNode {
 public:
  HaltThreadAction(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return NodeStatus::RUNNING; }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  void onHalted() override {
    halts++;
    halt_thread = std::this_thread::get_id();
  }
  int halts = 0;
  std::thread::id halt_thread;
};

class TimedFixture : public ::testing::Test {
 protected:
  TimedFixture() {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<HaltThreadAction>("HaltThreadAction");
  }

  BT::Tree create(const std::string& body) {
    return factory.createTreeFromText(mainTree(body));
  }

  static NodeStatus status(BT::Tree& tree, const std::string& name) {
    auto* node = findNode<BT::TreeNode>(tree, name);
    EXPECT_NE(node, nullptr) << name;
    return node ? node->status() : NodeStatus::IDLE;
  }

  BT::BehaviorTreeFactory factory;
};

void expectNodeError(const std::function<void()>& fn, const std::string& failed_node,
                     const std::string& text) {
  try {
    fn();
    ADD_FAILURE() << "no exception thrown";
  } catch (const BT::NodeExecutionError& e) {
    EXPECT_EQ(e.failedNode().node_name, failed_node) << e.what();
    EXPECT_NE(e.originalMessage().find(text), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected NodeExecutionError, got: " << e.what();
  }
}

using Delay = TimedFixture;
using Timeout = TimedFixture;
using Sleep = TimedFixture;

// ------------------------------------------------------------------- Delay

TEST_F(Delay, TicksChildOnlyAfterDelay_WhenTimerFires) {
  auto tree = create(R"(<Delay name="d" delay_msec="30"><SyncAction name="X"/></Delay>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick        | d       | X
  //  1          | RUNNING | not ticked (delay started)
  //  (wake-up)  |         |
  //  2          | SUCCESS | SUCCESS -> IDLE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 0);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 1);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
}

TEST_F(Delay, WaitsAgain_AfterARunWhoseChildWasSkipped) {
  auto tree = create(R"(<Sequence><Delay name="d" delay_msec="20">)"
                     R"(<SyncAction name="X" _skipIf="skip"/></Delay><SyncAction/></Sequence>)");
  auto* x = findNode<SyncAction>(tree, "X");
  tree.rootBlackboard()->set("skip", true);
  // Run 1: the delay, then X skipped: the Sequence succeeds.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 0);
  // Run 2 waits again before X (it went straight to X).
  tree.rootBlackboard()->set("skip", false);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 0);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 1);
}

TEST_F(Delay, ReturnsChildFailure_WhenChildFailsAfterDelay) {
  auto tree = create(R"(<Delay name="d" delay_msec="20"><SyncAction name="X"/></Delay>)");
  findNode<SyncAction>(tree, "X")->result = NodeStatus::FAILURE;
  // tickWhileRunning | d: RUNNING ... FAILURE | X: FAILURE once
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(5)), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(Delay, KeepsTickingRunningChildWithoutNewDelay_WhenChildRunning) {
  auto tree =
      create(R"(<Delay name="d" delay_msec="20"><AsyncAction name="X"/></Delay>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick       | d       | X
  //  1         | RUNNING | not ticked
  //  (wake-up) |         |
  //  2         | RUNNING | RUNNING (onStart)
  //  3         | RUNNING | RUNNING (onRunning, no new delay)
  //  4         | SUCCESS | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->starts, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->runnings, 1);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Delay, WaitsAgain_WhenReactivatedAfterCompletion) {
  auto tree = create(R"(<Delay name="d" delay_msec="20"><SyncAction name="X"/></Delay>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // activation 1: RUNNING, (wake-up), SUCCESS
  // activation 2: tick 1 RUNNING again, X not ticked
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(5)), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 1);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 2);
}

TEST_F(Delay, CancelsDelayAndRestartsIt_WhenHalted) {
  auto tree = create(R"(<Delay name="d" delay_msec="30"><SyncAction name="X"/></Delay>)");
  auto* x = findNode<SyncAction>(tree, "X");
  // tick       | d       | X
  //  1         | RUNNING | not ticked
  // halt       | IDLE    | IDLE  (timer cancelled: no wake-up)
  //  2         | RUNNING | not ticked (a new delay starts)
  //  (wake-up) |         |
  //  3         | SUCCESS | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(status(tree, "d"), NodeStatus::IDLE);
  EXPECT_FALSE(tree.sleep(kQuietWindow));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->ticks, 0);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(x->ticks, 1);
}

TEST_F(Delay, HaltsRunningChild_WhenHaltedAfterDelay) {
  auto tree =
      create(R"(<Delay name="d" delay_msec="20"><AsyncAction name="X"/></Delay>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick       | d       | X
  //  1         | RUNNING | -
  //  (wake-up) |         |
  //  2         | RUNNING | RUNNING
  // halt       | IDLE    | halted
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(x->halts, 1);
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
}

TEST_F(Delay, ThrowsAtTick_WhenDelayMsecMissing) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree = create(R"(<Delay name="d"><SyncAction/></Delay>)"));
  // tick | d
  //  1   | throws RuntimeError (wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "d",
                  "Missing parameter [delay_msec] in DelayNode");
}

// ----------------------------------------------------------------- Timeout

TEST_F(Timeout, ReturnsChildResult_WhenChildCompletesInTime) {
  for (NodeStatus result : {NodeStatus::SUCCESS, NodeStatus::FAILURE}) {
    auto tree =
        create(R"(<Timeout name="t" msec="1000"><SyncAction name="X"/></Timeout>)");
    findNode<SyncAction>(tree, "X")->result = result;
    // tick | t      | X
    //  1   | result | result -> IDLE
    EXPECT_EQ(tree.tickExactlyOnce(), result);
    EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  }
}

TEST_F(Timeout, FailsAndHaltsChildFromTickThread_WhenTimeExpires) {
  auto tree =
      create(R"(<Timeout name="t" msec="30"><HaltThreadAction name="X"/></Timeout>)");
  auto* x = findNode<HaltThreadAction>(tree, "X");
  // tick       | t       | X
  //  1         | RUNNING | RUNNING
  //  (expiry)  |         | still RUNNING: wake-up only, no halt from the timer
  //  2         | FAILURE | halted -> IDLE (in this thread)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(x->halts, 0);
  EXPECT_EQ(status(tree, "X"), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->halts, 1);
  EXPECT_EQ(x->halt_thread, std::this_thread::get_id());
  EXPECT_EQ(status(tree, "X"), NodeStatus::IDLE);
  EXPECT_EQ(status(tree, "t"), NodeStatus::IDLE);
}

TEST_F(Timeout, RestartsTimerAndChild_WhenReactivatedAfterTimeout) {
  auto tree = create(R"(<Timeout name="t" msec="30"><AsyncAction name="X"/></Timeout>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick       | t       | X
  //  1         | RUNNING | RUNNING
  //  (expiry)  |         |
  //  2         | FAILURE | halted
  //  3         | RUNNING | RUNNING (started again)
  //  (expiry)  |         |
  //  4         | FAILURE | halted
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->starts, 2);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(x->halts, 2);
}

TEST_F(Timeout, CancelsTimer_WhenChildCompletesInTime) {
  auto tree = create(R"(<Timeout name="t" msec="30"><AsyncAction name="X"/></Timeout>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick   | t       | X
  //  1     | RUNNING | RUNNING
  //  2     | SUCCESS | SUCCESS (timer cancelled: no wake-up, no late FAILURE)
  //  3     | RUNNING | RUNNING (fresh timer)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  x->result = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_FALSE(tree.sleep(kQuietWindow));
  x->result = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->halts, 0);
  tree.haltTree();
}

TEST_F(Timeout, NeverExpires_WhenMsecIsZero) {
  auto tree = create(R"(<Timeout name="t" msec="0"><AsyncAction name="X"/></Timeout>)");
  // tick | t       | X
  //  1   | RUNNING | RUNNING
  //  (no timer: no wake-up)
  //  2   | RUNNING | RUNNING
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_FALSE(tree.sleep(milliseconds(60)));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(findNode<AsyncAction>(tree, "X")->halts, 0);
}

TEST_F(Timeout, HaltsChildAndCancelsTimer_WhenHalted) {
  auto tree = create(R"(<Timeout name="t" msec="30"><AsyncAction name="X"/></Timeout>)");
  auto* x = findNode<AsyncAction>(tree, "X");
  // tick | t       | X
  //  1   | RUNNING | RUNNING
  // halt | IDLE    | halted (timer cancelled)
  //  2   | RUNNING | RUNNING (restarted, not failed by the old timer)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(x->halts, 1);
  EXPECT_FALSE(tree.sleep(kQuietWindow));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(x->starts, 2);
  EXPECT_EQ(x->halts, 1);
  tree.haltTree();
}

TEST_F(Timeout, ReturnsSkipped_WhenChildSkipped) {
  auto tree = create(
      R"(<Timeout name="t" msec="1000"><SyncAction name="X" _skipIf="true"/></Timeout>)");
  // tick | t       | X
  //  1   | SKIPPED | SKIPPED
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
}

TEST_F(Timeout, ASkippedRunLeavesNoTimerBehind) {
  // tick | skip  | t       | X
  //  1   | true  | SKIPPED | SKIPPED (the 20 ms timer was started)
  //  (the timer's time passes)
  //  2   | false | SUCCESS | SUCCESS (a fresh run and a fresh timer)
  // The first run's timer stayed armed and made tick 2 fail without ticking X.
  for (const char* body :
       {R"(<Timeout name="t" msec="20"><SyncAction name="X" _skipIf="skip"/></Timeout>)",
        R"(<Sequence><Timeout name="t" msec="20"><SyncAction name="X" _skipIf="skip"/>)"
        R"(</Timeout><SyncAction name="after"/></Sequence>)"}) {
    SCOPED_TRACE(body);
    auto tree = create(body);
    auto* x = findNode<SyncAction>(tree, "X");
    tree.rootBlackboard()->set("skip", true);
    const NodeStatus first = tree.tickExactlyOnce();
    EXPECT_TRUE(first == NodeStatus::SKIPPED || first == NodeStatus::SUCCESS);
    EXPECT_EQ(x->ticks, 0);
    EXPECT_FALSE(tree.sleep(kQuietWindow));  // no timer fires: none is left
    tree.rootBlackboard()->set("skip", false);
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(x->ticks, 1);
  }
}

TEST_F(Timeout, ThrowsAtTick_WhenMsecMissing) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree = create(R"(<Timeout name="t"><SyncAction/></Timeout>)"));
  // tick | t
  //  1   | throws RuntimeError (wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "t",
                  "Missing parameter [msec] in TimeoutNode");
}

// ------------------------------------------------------------------- Sleep

TEST_F(Sleep, ReturnsRunningThenSuccess_WhenTimerFires) {
  auto tree = create(R"(<Sleep name="s" msec="30"/>)");
  // tick       | s
  //  1         | RUNNING
  //  (wake-up) |
  //  2         | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status(tree, "s"), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Sleep, SucceedsAtOnce_WhenMsecIsZero) {
  auto tree = create(R"(<Sleep name="s" msec="0"/>)");
  // tick | s
  //  1   | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Sleep, CompletesSequence_WhenTickedWhileRunning) {
  auto tree = create(R"(
    <Sequence><Sleep name="s" msec="20"/><SyncAction name="X"/></Sequence>)");
  // tickWhileRunning | Sequence: RUNNING ... SUCCESS | s: RUNNING, SUCCESS | X: SUCCESS
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(5)), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(Sleep, StartsNewSleep_WhenHaltedAndTickedAgain) {
  auto tree = create(R"(<Sleep name="s" msec="30"/>)");
  // tick       | s
  //  1         | RUNNING
  // halt       | IDLE
  //  2         | RUNNING (new sleep)
  //  (wake-up) |
  //  3         | SUCCESS
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(status(tree, "s"), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(kWakeUpBound));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Sleep, DoesNotWake_WhenHaltedBeforeExpiry) {
  auto tree = create(R"(<Sleep name="s" msec="30"/>)");
  // tick | s
  //  1   | RUNNING
  // halt | IDLE (timer cancelled: no wake-up signal)
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_FALSE(tree.sleep(kQuietWindow));
}

TEST_F(Sleep, ThrowsAtTick_WhenMsecMissing) {
  BT::Tree tree;
  ASSERT_NO_THROW(tree = create(R"(<Sleep name="s"/>)"));
  // tick | s
  //  1   | throws RuntimeError (wrapped)
  expectNodeError([&] { tree.tickExactlyOnce(); }, "s",
                  "Missing parameter [msec] in SleepNode");
}

}  // namespace

// ------------------------------------- an observer that throws on a start

namespace {
// Throws the first time `node` goes from IDLE to RUNNING (a status observer
// may throw; the exception leaves the tick, 02 §2.3).
BT::TreeNode::StatusChangeSubscriber throwOnFirstStart(BT::TreeNode& node) {
  auto thrown = std::make_shared<bool>(false);
  return node.subscribeToStatusChange(
      [thrown](BT::TimePoint, const BT::TreeNode&, NodeStatus prev, NodeStatus status) {
        if (prev == NodeStatus::IDLE && status == NodeStatus::RUNNING && !*thrown) {
          *thrown = true;
          throw std::runtime_error("observer failure");
        }
      });
}

// Ticks while RUNNING, sleeping on the wake-up signal between ticks; bounded,
// so a node whose timer was never armed fails the test instead of hanging it.
NodeStatus tickWithBound(BT::Tree& tree) {
  NodeStatus status = tree.tickOnce();
  for (int i = 0; i < 100 && status == NodeStatus::RUNNING; i++) {
    tree.sleep(milliseconds(20));
    status = tree.tickOnce();
  }
  return status;
}
}  // namespace

// The observer's exception came after the node had stored "started" and
// RUNNING but before its timer was armed: the delay never ended and the
// timeout never expired (tickWhileRunning hung).
TEST_F(Delay, ArmsItsTimerBeforeAnObserverOfItsStartCanThrow) {
  auto tree = create(R"(<Delay name="d" delay_msec="20"><SyncAction name="X"/></Delay>)");
  auto subscriber = throwOnFirstStart(*findNode<BT::TreeNode>(tree, "d"));
  EXPECT_THROW(tree.tickOnce(), std::exception);
  EXPECT_EQ(tickWithBound(tree), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
}

TEST_F(Timeout, ArmsItsTimerBeforeAnObserverOfItsStartCanThrow) {
  auto tree = create(R"(<Timeout name="t" msec="20"><AsyncAction name="X"/></Timeout>)");
  auto subscriber = throwOnFirstStart(*findNode<BT::TreeNode>(tree, "t"));
  EXPECT_THROW(tree.tickOnce(), std::exception);
  EXPECT_EQ(tickWithBound(tree), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<AsyncAction>(tree, "X")->halts, 1);
}

TEST_F(Sleep, ArmsItsTimerBeforeAnObserverOfItsStartCanThrow) {
  // It went on with no timer and "not waiting": SUCCESS on the next tick.
  auto tree = create(R"(<Sleep name="s" msec="300"/>)");
  auto subscriber = throwOnFirstStart(*findNode<BT::TreeNode>(tree, "s"));
  EXPECT_THROW(tree.tickOnce(), std::exception);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tickWithBound(tree), NodeStatus::SUCCESS);
}

// A timer that fires before the child's first tick (here: an observer of the
// Timeout's start moves the manual clock past msec; on a loaded machine, the
// tick thread held up that long) does not fail a child that never ran: the
// child is ticked, and only a RUNNING child is halted on the next tick.
TEST_F(Timeout, ExpiringBeforeTheChildsFirstTick_StillTicksTheChild) {
  auto clock = std::make_shared<BT::ManualClock>();
  factory.setClock(clock);
  for (const bool child_keeps_running : {false, true}) {
    SCOPED_TRACE(child_keeps_running ? "async child" : "sync child");
    auto tree = create(child_keeps_running
                           ? R"(<Timeout name="t" msec="5"><AsyncAction name="X"/></Timeout>)"
                           : R"(<Timeout name="t" msec="5"><SyncAction name="X"/></Timeout>)");
    auto subscriber = findNode<BT::TreeNode>(tree, "t")->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
          if (status == NodeStatus::RUNNING) {
            clock->advance(milliseconds(20));  // the timer fires before this returns
          }
        });
    if (!child_keeps_running) {
      EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
      EXPECT_EQ(findNode<SyncAction>(tree, "X")->ticks, 1);
      continue;
    }
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(findNode<AsyncAction>(tree, "X")->starts, 1);
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);  // past msec: halted
    EXPECT_EQ(findNode<AsyncAction>(tree, "X")->halts, 1);
  }
}

// A node keeps the id of its last timer after it fired, and cancels it
// before arming the next. After setClock the tree's timers start over in a
// new service; with ids counted per service, the Delay's old id was the id
// of the Sleep's new timer, which the Delay cancelled: the Sleep never woke
// and tickWhileRunning never returned.
TEST_F(Sleep, ATimerIdFromBeforeSetClock_CancelsNoOtherNodesTimer) {
  auto blackboard = BT::Blackboard::create();
  blackboard->set("sleep_ms", 0u);
  auto tree = factory.createTreeFromText(mainTree(R"(
      <Parallel success_count="-1">
        <Sleep name="s" msec="{sleep_ms}"/>
        <Delay delay_msec="10"><AlwaysSuccess/></Delay>
      </Parallel>)"),
                                         blackboard);
  auto first_clock = std::make_shared<BT::ManualClock>();
  tree.setClock(first_clock);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  first_clock->advance(milliseconds(10));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);

  auto second_clock = std::make_shared<BT::ManualClock>();
  tree.setClock(second_clock);
  blackboard->set("sleep_ms", 100u);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // the Sleep arms first
  second_clock->advance(milliseconds(100));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS)
      << "the Sleep's timer was cancelled";
}

// A Sleep kept past its tree (a shared_ptr copied out of `subtrees`) still
// waits and wakes; its timers were refused once the tree had stopped them
// for its destruction, and it stayed RUNNING for ever.
TEST_F(Sleep, KeptPastItsTree_StillWakes) {
  auto clock = std::make_shared<BT::ManualClock>();
  factory.setClock(clock);
  std::shared_ptr<BT::TreeNode> kept;
  {
    auto tree = create(R"(<Sleep name="s" msec="30"/>)");
    kept = tree.subtrees.at(0)->nodes.at(0);
  }
  ASSERT_EQ(kept->name(), "s");
  for (int run = 0; run < 2; ++run) {
    SCOPED_TRACE(run);
    EXPECT_EQ(kept->executeTick(), NodeStatus::RUNNING);
    clock->advance(milliseconds(30));
    EXPECT_EQ(kept->executeTick(), NodeStatus::SUCCESS);
    kept->haltNode();  // what a parent does to its completed child: IDLE again
  }
}

// A Delay in static storage, built before any node outside a tree had used a
// timer, is destroyed at exit after the context shared by such nodes was:
// its destructor cancelled its timer in freed memory (ASan:
// heap-use-after-free; a build without ASan may not notice). The context is
// never destroyed now.
TEST(TimedNodesDeathTest, ANodeOutsideATreeInStaticStorage_ExitsCleanly) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // a fresh process: no context yet
  EXPECT_EXIT(
      {
        static std::unique_ptr<BT::DelayNode> delay;
        static BT::AlwaysSuccessNode child("child");
        delay = std::make_unique<BT::DelayNode>("delay", 5000);
        delay->setChild(&child);
        if (delay->executeTick() == NodeStatus::RUNNING) {  // arms its timer
          std::exit(0);
        }
        std::exit(2);
      },
      testing::ExitedWithCode(0), "");
}

// A Delay given another wake-up signal (a new context) while it waits keeps
// its timer in the context that armed it: it still wakes, and once destroyed
// its timer is cancelled there. The cancel went to the new context, which
// did not have the timer: it fired on the destroyed node (ASan:
// heap-use-after-free on the timer thread).
TEST(TimedNodes, ADelayGivenANewWakeUpSignalWhileWaiting_KeepsItsTimer) {
  BT::AlwaysSuccessNode child("child");
  {
    BT::DelayNode delay("delay", 20);
    delay.setChild(&child);
    ASSERT_EQ(delay.executeTick(), NodeStatus::RUNNING);
    auto signal = std::make_shared<BT::WakeUpSignal>();
    delay.setWakeUpInstance(signal);
    EXPECT_TRUE(signal->waitFor(kWakeUpBound)) << "the new signal was not emitted";
    EXPECT_EQ(delay.executeTick(), NodeStatus::SUCCESS);
  }
  {
    BT::DelayNode delay("delay", 20);
    delay.setChild(&child);
    ASSERT_EQ(delay.executeTick(), NodeStatus::RUNNING);
    delay.setWakeUpInstance(std::make_shared<BT::WakeUpSignal>());
  }
  std::this_thread::sleep_for(kQuietWindow);  // when its timer would have fired
}
