// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// CoroActionNode: a coroutine that yields RUNNING and resumes on the next
// tick; halting it unwinds its stack.
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/asan_interface.h>
#endif

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

int g_live_guards = 0;

struct Guard {
  Guard() { g_live_guards++; }
  ~Guard() { g_live_guards--; }
  Guard(const Guard&) = delete;
  Guard& operator=(const Guard&) = delete;
};

// Yields `steps` times, then succeeds. A Guard lives on the coroutine stack.
class Stepper : public BT::CoroActionNode {
 public:
  Stepper(const std::string& name, const BT::NodeConfig& config)
      : BT::CoroActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("steps", 3, "yields")}; }

  NodeStatus tick() override {
    Guard guard;
    int steps = 0;
    static_cast<void>(getInput("steps", steps));
    for (int i = 0; i < steps; i++) {
      progress = i + 1;
      setStatusRunningAndYield();
    }
    completions++;
    return NodeStatus::SUCCESS;
  }

  int progress = 0;
  int completions = 0;
};

class ThrowsAfterYield : public BT::CoroActionNode {
 public:
  ThrowsAfterYield(const std::string& name, const BT::NodeConfig& config)
      : BT::CoroActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    Guard guard;
    setStatusRunningAndYield();
    throw std::runtime_error("coroutine failure");
  }
};

// Code ported from 4.x, where a halt discarded the stack without unwinding,
// may catch everything around a yield. The halt's unwinding must get through
// whatever the catch block does.
class CatchesEverything : public BT::CoroActionNode {
 public:
  enum class Then { ReturnFailure, YieldAgain, ThrowAnother };
  CatchesEverything(const std::string& name, const BT::NodeConfig& config)
      : BT::CoroActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    Guard guard;
    try {
      setStatusRunningAndYield();
    } catch (...) {
      caught++;
      switch (then) {
        case Then::ReturnFailure:
          return NodeStatus::FAILURE;
        case Then::YieldAgain:
          setStatusRunningAndYield();
          break;
        case Then::ThrowAnother:
          throw std::runtime_error("not the halt");
      }
    }
    after_catch++;
    return NodeStatus::SUCCESS;
  }
  Then then = Then::ReturnFailure;
  int caught = 0;
  int after_catch = 0;
};

BT::BehaviorTreeFactory makeFactory() {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  factory.registerNodeType<Stepper>("Stepper");
  factory.registerNodeType<ThrowsAfterYield>("ThrowsAfterYield");
  factory.registerNodeType<CatchesEverything>("CatchesEverything");
  return factory;
}

}  // namespace

TEST(CoroActionNode, YieldsRunningAndResumesWhereItStopped) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Stepper name="s" steps="3"/>)"));
  auto* node = canopy_test::findNode<Stepper>(tree, "s");
  // tick 1-3: RUNNING after each yield (progress 1, 2, 3); tick 4: SUCCESS
  for (int tick = 1; tick <= 3; tick++) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << tick;
    EXPECT_EQ(node->progress, tick);
    EXPECT_EQ(g_live_guards, 1);  // the stack is alive between ticks
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node->completions, 1);
  EXPECT_EQ(g_live_guards, 0);
  // a new activation starts from the beginning
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->progress, 1);
  tree.haltTree();
}

TEST(CoroActionNode, HaltUnwindsTheCoroutineStack) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Stepper name="s" steps="5"/>)"));
  // tick 1-2: RUNNING; then halt: the Guard on the coroutine stack is destroyed
  tree.tickExactlyOnce();
  tree.tickExactlyOnce();
  EXPECT_EQ(g_live_guards, 1);
  tree.haltTree();
  EXPECT_EQ(g_live_guards, 0);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  // restarting runs from the beginning
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(canopy_test::findNode<Stepper>(tree, "s")->progress, 1);
}

TEST(CoroActionNode, ReactiveParentInterruptsIt) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <ReactiveSequence>
      <TestCondition name="ok"/>
      <Stepper name="s" steps="10"/>
    </ReactiveSequence>)"));
  auto* ok = canopy_test::findNode<canopy_test::TestCondition>(tree, "ok");
  // tick 1: ok SUCCESS, s RUNNING; tick 2: ok FAILURE -> s halted, FAILURE
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  ok->result = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(g_live_guards, 0);
  EXPECT_EQ(canopy_test::findNode<Stepper>(tree, "s")->status(), NodeStatus::IDLE);
}

TEST(CoroActionNode, ExceptionInsideTheCoroutine_IsWrappedOnTheTickThread) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<ThrowsAfterYield name="t"/>)"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  try {
    tree.tickExactlyOnce();
    FAIL() << "expected an exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_name, "t");
    EXPECT_EQ(err.originalMessage(), "coroutine failure");
  }
  EXPECT_EQ(g_live_guards, 0);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);  // usable again
  tree.haltTree();
}

// An observer of the node's change that throws is outside tick(): the
// parent, whose tick it escapes, wraps its error (02 §3), exactly as for a
// synchronous action in the same place, and the node keeps the status it
// had. So is a post-tick hook that throws. The coroutine wrapped them as its
// own error, and reset the node, so its observers saw SUCCESS -> IDLE as
// well. A post-condition script's error is the node's own (compat.md) for both.
TEST(CoroActionNode, ErrorsFromOutsideItsTick_AreWrappedAsForAnyOtherNode) {
  enum class Thrower { Observer, PostTickHook, Script };
  struct Case {
    const char* what;
    const char* attributes;
    Thrower thrower;
    const char* failed_node;
  };
  for (const Case& c :
       {Case{"observer", "", Thrower::Observer, "seq"},
        Case{"post-tick hook", "", Thrower::PostTickHook, "seq"},
        Case{"_onSuccess", R"( _onSuccess="text * 2")", Thrower::Script, "n"}}) {
    for (const char* id : {"Stepper", "AlwaysSuccess"}) {
      SCOPED_TRACE(std::string(c.what) + " on " + id);
      auto factory = makeFactory();
      auto bb = BT::Blackboard::create();
      bb->set("text", std::string("not a number"));
      auto tree = factory.createTreeFromText(
          mainTree(std::string(R"(<Sequence name="seq"><)") + id + R"( name="n")" +
                   c.attributes + "/></Sequence>"),
          bb);
      auto* node = canopy_test::findNode<BT::TreeNode>(tree, "n");
      std::vector<NodeStatus> seen;
      auto subscriber = node->subscribeToStatusChange(
          [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
            seen.push_back(status);
            if (c.thrower == Thrower::Observer && status == NodeStatus::SUCCESS) {
              throw std::runtime_error("observer failure");
            }
          });
      if (c.thrower == Thrower::PostTickHook) {
        node->setPostTickFunction([](BT::TreeNode&, NodeStatus status) -> NodeStatus {
          if (status == NodeStatus::SUCCESS) {
            throw std::runtime_error("hook failure");
          }
          return NodeStatus::IDLE;  // no substitute
        });
      }
      try {
        for (int i = 0; i < 5; i++) {  // the Stepper yields 3 times
          ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
        }
        FAIL() << "no exception";
      } catch (const BT::NodeExecutionError& err) {
        EXPECT_EQ(err.failedNode().node_name, c.failed_node) << err.what();
      }
      if (c.thrower == Thrower::Observer) {
        EXPECT_EQ(node->status(), NodeStatus::SUCCESS);
        ASSERT_FALSE(seen.empty());
        EXPECT_EQ(seen.back(), NodeStatus::SUCCESS);
      } else {
        // The script and the hook run before the status is stored (02 §3
        // steps 5-6); a coroutine's run ended there, nothing is left to resume.
        EXPECT_EQ(node->status(), NodeStatus::IDLE);
      }
      EXPECT_EQ(g_live_guards, 0);
      subscriber.reset();
      tree.haltTree();
      EXPECT_EQ(node->status(), NodeStatus::IDLE);
    }
  }
}

// An observer that throws when the node is reset after its coroutine's own
// error: the coroutine's error reaches the caller (the first error wins, as
// among observers); the observer's replaced it.
TEST(CoroActionNode, AnObserversErrorOnTheResetAfterItsError_DoesNotReplaceIt) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<ThrowsAfterYield name="t"/>)"));
  auto subscriber = tree.rootNode()->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
        if (status == NodeStatus::IDLE) {
          throw std::runtime_error("observer failure");
        }
      });
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  try {
    tree.tickExactlyOnce();
    FAIL() << "expected an exception";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_name, "t");
    EXPECT_EQ(err.originalMessage(), "coroutine failure");
  } catch (const std::exception& err) {
    FAIL() << "the observer's error: " << err.what();
  }
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  EXPECT_EQ(g_live_guards, 0);
}

TEST(CoroActionNode, PreConditionsApply) {
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<Sequence><Script code="skip := true"/><Stepper name="s" _skipIf="skip"/></Sequence>)"));
  // the Script succeeds, the skipped coroutine never starts
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<Stepper>(tree, "s")->progress, 0);
  EXPECT_EQ(g_live_guards, 0);
}

TEST(CoroActionNode, DestroyingARunningTree_ReleasesTheCoroutine) {
  {
    auto factory = makeFactory();
    auto tree = factory.createTreeFromText(mainTree(R"(<Stepper steps="4"/>)"));
    tree.tickExactlyOnce();
    EXPECT_EQ(g_live_guards, 1);
  }
  EXPECT_EQ(g_live_guards, 0);
}

TEST(CoroActionNode, HaltGetsThroughATickThatCatchesEverything) {
  using Then = CatchesEverything::Then;
  for (Then then : {Then::ReturnFailure, Then::YieldAgain, Then::ThrowAnother}) {
    SCOPED_TRACE(static_cast<int>(then));
    auto factory = makeFactory();
    auto tree = factory.createTreeFromText(mainTree(R"(<CatchesEverything name="c"/>)"));
    auto* node = canopy_test::findNode<CatchesEverything>(tree, "c");
    node->then = then;
    std::vector<NodeStatus> seen;
    auto subscriber = node->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
          seen.push_back(status);
        });
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(g_live_guards, 1);
    // Before: the catch block's way out left the fiber nothing to switch back
    // to, and the process crashed.
    tree.haltTree();
    EXPECT_EQ(node->caught, 1);
    EXPECT_EQ(node->after_catch, 0);
    EXPECT_EQ(g_live_guards, 0);
    EXPECT_EQ(node->status(), NodeStatus::IDLE);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back(), NodeStatus::IDLE);
    // The node works again, and completes normally.
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(node->caught, 1);
    EXPECT_EQ(node->after_catch, 1);
    EXPECT_EQ(g_live_guards, 0);
  }
}

TEST(CoroActionNode, DestroyingItWhileATickThatCatchesEverythingIsSuspended) {
  {
    auto factory = makeFactory();
    auto tree = factory.createTreeFromText(mainTree(R"(<CatchesEverything/>)"));
    tree.tickExactlyOnce();
    EXPECT_EQ(g_live_guards, 1);
  }
  EXPECT_EQ(g_live_guards, 0);
}

TEST(CoroActionNode, WhileTurningFalse_HaltsTheSuspendedCoroutine) {
  // Resumed ticks skipped the pre-conditions: `_while` never interrupted it.
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(
      R"(<Stepper name="s" steps="5" _while="go" _onHalted="halted := true"/>)"));
  auto blackboard = tree.rootBlackboard();
  blackboard->set("go", true);
  blackboard->set("halted", false);
  auto* node = canopy_test::findNode<Stepper>(tree, "s");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->progress, 2);
  blackboard->set("go", false);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(node->progress, 2);  // not resumed
  EXPECT_EQ(g_live_guards, 0);   // unwound
  EXPECT_EQ(node->status(), NodeStatus::IDLE);
  EXPECT_TRUE(blackboard->get<bool>("halted"));
  // True again: a new activation from the beginning.
  blackboard->set("go", true);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node->progress, 1);
  tree.haltTree();
}

TEST(CoroActionNode, PostTickHookSeesEveryRunningTick_AndItsSubstituteUnwindsTheCoroutine) {
  // 11 §2 step 6: the post-tick callback runs after every tick with its
  // result, as for a StatefulActionNode. It ran inside the coroutine, so
  // only when tick() returned: a suspended tick skipped it.
  auto factory = makeFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Stepper name="s" steps="3"/>)"));
  auto* node = canopy_test::findNode<Stepper>(tree, "s");
  std::vector<NodeStatus> seen;
  NodeStatus substitute = NodeStatus::IDLE;  // IDLE: no substitution
  node->setPostTickFunction([&](BT::TreeNode&, NodeStatus status) {
    seen.push_back(status);
    return substitute;
  });
  // tick | coroutine  | post-tick hook sees | result
  //  1-3 | yields     | RUNNING             | RUNNING
  //  4   | returns    | SUCCESS             | SUCCESS
  for (int tick = 1; tick <= 3; tick++) {
    EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING) << tick;
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(seen, (std::vector<NodeStatus>{NodeStatus::RUNNING, NodeStatus::RUNNING,
                                           NodeStatus::RUNNING, NodeStatus::SUCCESS}));
  // A substitute on a suspended tick ends the run: the stack is unwound.
  seen.clear();
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(g_live_guards, 1);
  substitute = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(g_live_guards, 0);
  EXPECT_EQ(node->completions, 1);
  EXPECT_EQ(seen, (std::vector<NodeStatus>{NodeStatus::RUNNING, NodeStatus::RUNNING}));
}

// ---- Exceptions handled inside a coroutine (each stack has its own) -------

namespace {

// A coroutine whose tick() is given by the test.
class Scripted : public BT::CoroActionNode {
 public:
  Scripted(const std::string& name, const BT::NodeConfig& config)
      : BT::CoroActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return body(*this); }
  std::function<NodeStatus(Scripted&)> body;
};

class ThrowsAtOnce : public BT::SyncActionNode {
 public:
  ThrowsAtOnce(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override { throw std::runtime_error("thrown by the action"); }
};

BT::BehaviorTreeFactory makeScriptedFactory() {
  BT::BehaviorTreeFactory factory = makeFactory();
  factory.registerNodeType<Scripted>("Scripted");
  factory.registerNodeType<ThrowsAtOnce>("ThrowsAtOnce");
  return factory;
}

}  // namespace

// The usual recovery (06: catch the tick's exception, haltTree()) done in
// the catch block, while a coroutine waits inside a catch block of its own:
// the halt's unwinding ended the coroutine's handler, which took the
// caller's exception off the thread's chain and freed it under the caller.
TEST(CoroActionNode, HaltingInsideTheCallersCatchBlock_KeepsTheCaughtExceptionAlive) {
  auto factory = makeScriptedFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Parallel success_count="2" failure_count="1">
      <Scripted name="c"/>
      <ThrowsAtOnce/>
    </Parallel>)"));
  canopy_test::findNode<Scripted>(tree, "c")->body = [](Scripted& node) {
    for (;;) {
      try {
        throw std::runtime_error("the coroutine's own");
      } catch (const std::exception&) {
        node.setStatusRunningAndYield();  // retries at the next tick
      }
    }
    return NodeStatus::FAILURE;
  };
  std::string message;
  try {
    tree.tickOnce();
  } catch (const std::exception& error) {
    tree.haltTree();
    message = error.what();
  }
  EXPECT_NE(message.find("thrown by the action"), std::string::npos) << message;
  EXPECT_FALSE(std::current_exception());
  EXPECT_EQ(std::uncaught_exceptions(), 0);
}

// Two coroutines each inside a catch block across a yield: the second one's
// exception was linked above the first's, and the first handler's end freed it.
TEST(CoroActionNode, EachCoroutineKeepsItsOwnCaughtException) {
  auto factory = makeScriptedFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Parallel success_count="2" failure_count="1">
      <Scripted name="a"/>
      <Scripted name="b"/>
    </Parallel>)"));
  std::map<std::string, std::string> seen;
  for (const char* name : {"a", "b"}) {
    canopy_test::findNode<Scripted>(tree, name)->body = [&seen](Scripted& node) {
      try {
        node.setStatusRunningAndYield();
        throw std::runtime_error(node.name());
      } catch (const std::exception& error) {
        node.setStatusRunningAndYield();  // both handlers are open here
        seen[node.name()] = error.what();
      }
      return NodeStatus::SUCCESS;
    };
  }
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // both yield
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // both throw, catch and yield
  EXPECT_FALSE(std::current_exception());           // theirs, not the tick thread's
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(seen, (std::map<std::string, std::string>{{"a", "a"}, {"b", "b"}}));
}

// `throw;` in a coroutine's handler re-throws the coroutine's exception,
// also when the coroutine is resumed from inside a handler of the caller's
// (it re-threw the caller's).
TEST(CoroActionNode,
     RethrowInsideItsHandler_IsItsOwnException_WhenResumedFromTheCallersHandler) {
  auto factory = makeScriptedFactory();
  auto tree = factory.createTreeFromText(mainTree(R"(<Scripted name="c"/>)"));
  std::string rethrown;
  canopy_test::findNode<Scripted>(tree, "c")->body = [&rethrown](Scripted& node) {
    try {
      throw std::runtime_error("inner");
    } catch (...) {
      node.setStatusRunningAndYield();
      try {
        throw;
      } catch (const std::exception& error) {
        rethrown = error.what();
      }
    }
    return NodeStatus::SUCCESS;
  };
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_FALSE(std::current_exception());
  try {
    throw std::runtime_error("outer");
  } catch (...) {
    EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  }
  EXPECT_EQ(rethrown, "inner");
}

// halt() from the coroutine's own stack cannot unwind it: a clear error
// through the tick (it forgot the running fiber, returned IDLE, and the next
// run aborted under ASan destroying the old fiber on top of the new one).
TEST(CoroActionNode, HaltFromItsOwnRun_IsAnErrorOfTheTick_AndTheNodeWorksAgain) {
  auto factory = makeScriptedFactory();
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><Scripted name="c"/></Sequence>)"));
  auto* node = canopy_test::findNode<Scripted>(tree, "c");
  node->body = [](Scripted& self) {
    self.halt();
    self.setStatusRunningAndYield();
    return NodeStatus::SUCCESS;
  };
  try {
    tree.tickOnce();
    FAIL() << "expected the halt's error";
  } catch (const BT::NodeExecutionError& err) {
    EXPECT_EQ(err.failedNode().node_name, "c");
    EXPECT_NE(err.originalMessage().find("halt() called while its coroutine runs"),
              std::string::npos)
        << err.what();
  }
  EXPECT_EQ(node->status(), NodeStatus::IDLE);
  tree.haltTree();
  node->body = [](Scripted& self) {
    self.setStatusRunningAndYield();
    return NodeStatus::SUCCESS;
  };
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

// The same from a status subscriber that halts the tree when the coroutine
// yields RUNNING (its callback runs on the coroutine's stack).
TEST(CoroActionNode, HaltOfTheTreeFromACallbackOfItsYield_IsAnErrorOfTheTick) {
  auto factory = makeScriptedFactory();
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><Scripted name="c"/></Sequence>)"));
  auto* node = canopy_test::findNode<Scripted>(tree, "c");
  node->body = [](Scripted& self) {
    self.setStatusRunningAndYield();
    return NodeStatus::SUCCESS;
  };
  bool halt_on_running = true;
  auto subscriber = node->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus status) {
        if (status == NodeStatus::RUNNING && halt_on_running) {
          halt_on_running = false;
          tree.haltTree();
        }
      });
  EXPECT_THROW(tree.tickOnce(), BT::NodeExecutionError);
  EXPECT_EQ(node->status(), NodeStatus::IDLE);
  tree.haltTree();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

// ---- Destroyed outside a tree while suspended ------------------------------

namespace {

// Its tick() keeps a local whose destructor writes into the node.
class WritesIntoItselfOnUnwind : public BT::CoroActionNode {
 public:
  WritesIntoItselfOnUnwind(const std::string& name, int* unwound,
                           bool halt_when_destroyed)
      : BT::CoroActionNode(name, BT::NodeConfig{}),
        unwound_(unwound),
        halt_when_destroyed_(halt_when_destroyed) {
    log_.reserve(4);
  }
  ~WritesIntoItselfOnUnwind() override {
    if (halt_when_destroyed_) {
      halt();  // while this subclass is alive: tick()'s locals are destroyed
    }
  }
  NodeStatus tick() override {
    struct Writer {
      WritesIntoItselfOnUnwind* node;
      ~Writer() {
        node->log_.push_back(1);
        (*node->unwound_)++;
      }
    } writer{this};
    setStatusRunningAndYield();
    return NodeStatus::SUCCESS;
  }

 private:
  std::vector<int> log_;
  int* unwound_;
  bool halt_when_destroyed_;
};

}  // namespace

// A tree halts its nodes before destroying them; a node destroyed on its own
// while suspended has lost its subclass by the time ~CoroActionNode runs, and
// unwinding tick() wrote into the destroyed members (ASan: use after free).
// Its stack is dropped as it is (4.x did the same), unless the subclass
// halts in its own destructor.
TEST(CoroActionNode,
     DestroyedOnItsOwnWhileSuspended_DoesNotUnwindIntoTheDestroyedSubclass) {
  int unwound = 0;
  auto dropped = std::make_unique<WritesIntoItselfOnUnwind>("dropped", &unwound, false);
  EXPECT_EQ(dropped->executeTick(), NodeStatus::RUNNING);
  dropped.reset();
  EXPECT_EQ(unwound, 0);

  auto halted = std::make_unique<WritesIntoItselfOnUnwind>("halted", &unwound, true);
  EXPECT_EQ(halted->executeTick(), NodeStatus::RUNNING);
  halted.reset();
  EXPECT_EQ(unwound, 1);
}

// ---- The coroutine's stack ---------------------------------------------------

namespace {
volatile int g_deeper_than_any_stack =
    1 << 30;  // volatile: a bound the compiler cannot see

// Frames of 16 KiB: larger than a page, so a one-page guard is stepped over.
__attribute__((noinline)) int recurseFarTooDeep(int depth) {
  volatile char frame[16 * 1024];
  frame[0] = static_cast<char>(depth);
  frame[sizeof(frame) - 1] = static_cast<char>(depth);
  if (depth >= g_deeper_than_any_stack) {
    return frame[0];
  }
  return recurseFarTooDeep(depth + 1) + frame[0];  // not a tail call
}

NodeStatus yieldOnce(Scripted& node) {
  node.setStatusRunningAndYield();
  return NodeStatus::SUCCESS;
}
}  // namespace

// A tick() that needs more than its stack (128 KiB, docs/async.md) stops in
// the guard region under the stack: a stack overflow, not a write into the
// memory below, which is often the stack of the coroutine that mapped its
// stack next (a plain heap block before; then a one-page guard, which frames
// larger than a page stepped over).
TEST(CoroActionNodeDeathTest, RecursionDeeperThanItsStack_StopsAtTheStacksEnd) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
#if defined(__SANITIZE_ADDRESS__)
  const char* expected = "stack-overflow";
#else
  const char* expected = "";
#endif
  EXPECT_DEATH(
      {
        Scripted deep("deep", BT::NodeConfig{});
        Scripted below("below", BT::NodeConfig{});
        deep.body = yieldOnce;
        below.body = yieldOnce;
        deep.executeTick();   // maps deep's stack,
        below.executeTick();  // then below's, under it
        deep.body = [](Scripted&) {
          recurseFarTooDeep(0);
          return NodeStatus::SUCCESS;
        };
        deep.halt();
        deep.executeTick();
        below.executeTick();
      },
      expected);
}

namespace {
struct Mapping {
  uintptr_t start = 0;
  uintptr_t end = 0;
  std::string permissions;
};

std::vector<Mapping> processMappings() {
  std::vector<Mapping> mappings;
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    Mapping mapping;
    char perms[5] = {};
    unsigned long start = 0;
    unsigned long end = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx %4s", &start, &end, perms) == 3) {
      mapping.start = start;
      mapping.end = end;
      mapping.permissions = perms;
      mappings.push_back(mapping);
    }
  }
  return mappings;
}
}  // namespace

// Deterministic form of the test above: the stack a tick() runs on is a
// mapping of its own with at least 64 KiB of no access right under it (one
// page before, which frames larger than a page stepped over; a heap block
// before that).
TEST(CoroActionNode, ItsStackHasANoAccessRegionOf64KiBUnderIt) {
  Scripted node("n", BT::NodeConfig{});
  uintptr_t local_address = 0;
  node.body = [&local_address](Scripted& self) {
    int local = 0;
    local_address = reinterpret_cast<uintptr_t>(&local);
    self.setStatusRunningAndYield();
    return NodeStatus::SUCCESS;
  };
  EXPECT_EQ(node.executeTick(), NodeStatus::RUNNING);
  const auto mappings = processMappings();
  const Mapping* stack = nullptr;
  for (const auto& mapping : mappings) {
    if (mapping.start <= local_address && local_address < mapping.end) {
      stack = &mapping;
    }
  }
  ASSERT_NE(stack, nullptr);
  EXPECT_EQ(stack->permissions.substr(0, 2), "rw");
  EXPECT_GE(stack->end - stack->start, 128u * 1024);
  const Mapping* guard = nullptr;
  for (const auto& mapping : mappings) {
    if (mapping.end == stack->start) {
      guard = &mapping;
    }
  }
  ASSERT_NE(guard, nullptr) << "nothing mapped right under the stack";
  EXPECT_EQ(guard->permissions.substr(0, 3), "---");
  EXPECT_GE(guard->end - guard->start, 64u * 1024);
  EXPECT_EQ(node.executeTick(), NodeStatus::SUCCESS);
}

#if defined(__SANITIZE_ADDRESS__)
// ASan does not clear its marks on munmap: the redzones of frames that never
// returned (the fiber's entry) stayed marked, and a later mapping at the same
// address reported a write into it as a stack-buffer-underflow.
TEST(CoroActionNode, ReleasedStack_LeavesNoAddressSanitizerMarksBehind) {
  constexpr size_t kMappedBytes = (64 + 128) * 1024;  // guard and stack
  {
    Scripted node("n", BT::NodeConfig{});
    node.body = yieldOnce;
    EXPECT_EQ(node.executeTick(), NodeStatus::RUNNING);
    EXPECT_EQ(node.executeTick(), NodeStatus::SUCCESS);
  }
  void* mapping = mmap(nullptr, kMappedBytes, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(mapping, MAP_FAILED);
  EXPECT_EQ(__asan_region_is_poisoned(mapping, kMappedBytes), nullptr);
  munmap(mapping, kMappedBytes);
}
#endif
