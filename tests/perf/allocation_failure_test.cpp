// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Out of memory: every allocation of an operation is made to fail in turn
// (failNthAllocation), and what the operation leaves behind is checked. A
// failed load registers nothing, a failed registration leaves no half of
// itself, a failed script assignment leaves no empty entry.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "counting_allocator.h"

using BT::NodeStatus;

namespace {

// For each allocation `operation` makes, from the state `setup` makes: runs
// it with that allocation failing, then `check(n, threw)`: whether the
// operation threw, or handled the failure itself (and must then have done
// its whole work). Returns how many allocations it made; the bound only
// stops a runaway loop.
size_t forEachFailingAllocation(const std::function<void()>& setup,
                                const std::function<void()>& operation,
                                const std::function<void(size_t n, bool threw)>& check) {
  for (size_t n = 1; n < 20000; n++) {
    setup();
    bool reached = false;
    bool threw = false;
    try {
      reached = canopy_test::failNthAllocation(n, operation);
    } catch (const std::exception&) {
      reached = true;
      threw = true;
    }
    if (!reached) {
      return n - 1;
    }
    check(n, threw);
  }
  ADD_FAILURE() << "the operation never completed";
  return 0;
}

std::vector<std::string> sorted(std::vector<std::string> ids) {
  std::sort(ids.begin(), ids.end());
  return ids;
}

NodeStatus tickMain(BT::BehaviorTreeFactory& factory) {
  auto tree = factory.createTree("Main");
  return tree.tickWhileRunning();
}

constexpr const char* kFirstMain = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="Main"><AlwaysFailure/></BehaviorTree>
</root>)";

// Replaces Main, adds Sub and a model of Sub's ports.
constexpr const char* kSecondDocument = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="Sub" value="7"/><AlwaysSuccess/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><ScriptCondition code="value == 7"/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Sub">
      <input_port name="value" default="7"/>
      <input_port name="other" default="8"/>
    </SubTree>
  </TreeNodesModel>
</root>)";

}  // namespace

// Committed one tree at a time, a failed load left trees registered whose
// document the failure freed (the next build read freed memory), and
// replaced a good Main with such a tree.
TEST(OutOfMemory, AFailedLoadLeavesTheFactoryAsItWas) {
  std::unique_ptr<BT::BehaviorTreeFactory> factory;
  const size_t allocations = forEachFailingAllocation(
      [&] {
        factory = std::make_unique<BT::BehaviorTreeFactory>();
        factory->registerBehaviorTreeFromText(kFirstMain);
      },
      [&] { factory->registerBehaviorTreeFromText(kSecondDocument); },
      [&](size_t n, bool threw) {
        SCOPED_TRACE(n);
        if (threw) {
          EXPECT_EQ(factory->registeredBehaviorTrees(), std::vector<std::string>{"Main"});
          EXPECT_EQ(tickMain(*factory), NodeStatus::FAILURE);  // the first Main
          // Loaded again, with memory: the second document, whole.
          factory->registerBehaviorTreeFromText(kSecondDocument);
        }
        EXPECT_EQ(sorted(factory->registeredBehaviorTrees()),
                  (std::vector<std::string>{"Main", "Sub"}));
        EXPECT_EQ(tickMain(*factory), NodeStatus::SUCCESS);
      });
  EXPECT_GT(allocations, 20u);
}

// The same model loaded again after a failed load of it: a failure between
// a port's index entry and the port left the index naming a port that did
// not exist, and the next load wrote through it (undefined behaviour). The
// commit now merges into a copy, so this checks the whole load; the order
// in mergePortModel is what keeps a batch's own models whole.
TEST(OutOfMemory, AModelLoadedAgainAfterAFailedLoadIsWhole) {
  constexpr const char* kModelOnly = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="Other"><AlwaysSuccess/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Sub">
      <input_port name="value" default="7"/>
      <input_port name="other" default="8"/>
    </SubTree>
  </TreeNodesModel>
</root>)";
  std::unique_ptr<BT::BehaviorTreeFactory> factory;
  const size_t allocations = forEachFailingAllocation(
      [&] { factory = std::make_unique<BT::BehaviorTreeFactory>(); },
      [&] { factory->registerBehaviorTreeFromText(kModelOnly); },
      [&](size_t n, bool threw) {
        SCOPED_TRACE(n);
        EXPECT_EQ(factory->registeredBehaviorTrees().size(), threw ? 0u : 1u);
        factory->registerBehaviorTreeFromText(kModelOnly);
        factory->registerBehaviorTreeFromText(kSecondDocument);
        EXPECT_EQ(tickMain(*factory), NodeStatus::SUCCESS);
      });
  EXPECT_GT(allocations, 20u);
}

// A first document whose load fails does not name the main tree: set
// before the commit, its main_tree_to_execute stayed, and the next
// document's only tree could not be built as the main one.
TEST(OutOfMemory, AFailedFirstLoadChoosesNoMainTree) {
  constexpr const char* kAlpha = R"(
<root BTCPP_format="4" main_tree_to_execute="Alpha">
  <BehaviorTree ID="Alpha"><AlwaysFailure/></BehaviorTree>
</root>)";
  constexpr const char* kBeta = R"(
<root BTCPP_format="4"><BehaviorTree ID="Beta"><AlwaysSuccess/></BehaviorTree></root>)";
  std::unique_ptr<BT::BehaviorTreeFactory> factory;
  const size_t allocations = forEachFailingAllocation(
      [&] { factory = std::make_unique<BT::BehaviorTreeFactory>(); },
      [&] { factory->registerBehaviorTreeFromText(kAlpha); },
      [&](size_t n, bool threw) {
        SCOPED_TRACE(n);
        if (!threw) {
          return;  // Alpha registered, and its main tree
        }
        factory->registerBehaviorTreeFromText(kBeta);
        auto tree = factory->createTree("");
        EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
      });
  EXPECT_GT(allocations, 10u);
}

// A node type is registered whole or not at all: a builder without its
// manifest could be neither used ("Node not recognized") nor registered
// again ("already registered").
TEST(OutOfMemory, AFailedRegistrationLeavesNoHalfOfIt) {
  BT::BehaviorTreeFactory factory;
  const auto register_simple = [&] {
    factory.registerSimpleAction("Simple",
                                 [](BT::TreeNode&) { return NodeStatus::SUCCESS; },
                                 {BT::InputPort<int>("level")});
  };
  const size_t allocations = forEachFailingAllocation(
      [&] { factory.unregisterBuilder("Simple"); }, register_simple,
      [&](size_t n, bool threw) {
        SCOPED_TRACE(n);
        EXPECT_EQ(factory.builders().count("Simple"), threw ? 0u : 1u);
        EXPECT_EQ(factory.manifests().count("Simple"), threw ? 0u : 1u);
      });
  EXPECT_GT(allocations, 3u);
  factory.unregisterBuilder("Simple");
  register_simple();
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="M"><Simple level="2"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
}

// An assignment that creates an entry and fails (no memory for the copy of
// its value) leaves no entry: it left an empty one (scripting.md: an
// assignment is all-or-nothing).
TEST(OutOfMemory, AFailedAssignmentCreatesNoEntry) {
  const std::string text(100, 'x');  // beyond the short-string buffer: copied on the heap
  BT::BehaviorTreeFactory factory;
  auto bb = BT::Blackboard::create();
  bb->set("text", text);
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="M"><Script code="copy := text"/></BehaviorTree></root>)",
                                         bb);
  const size_t allocations = forEachFailingAllocation(
      [&] {
        tree.haltTree();
        bb->unset("copy");
      },
      [&] { tree.tickWhileRunning(); },
      [&](size_t n, bool) {
        SCOPED_TRACE(n);
        if (const auto entry = bb->getEntry("copy")) {
          EXPECT_EQ(bb->get<std::string>("copy"), text);  // written whole
        }
      });
  EXPECT_GT(allocations, 0u);
  EXPECT_EQ(bb->get<std::string>("copy"), text);
}

// Out of memory while a Script's code is read at creation: the message
// says why, not only "Missing port [code]".
TEST(OutOfMemory, AScriptWhoseCodeCannotBeReadSaysWhy) {
  BT::BehaviorTreeFactory factory;
  const std::string xml = R"(
<root BTCPP_format="4"><BehaviorTree ID="M">
  <Script code="value := 'a text long enough to be copied on the heap, not in place'"/>
</BehaviorTree></root>)";
  size_t missing_port_errors = 0;
  for (size_t n = 1; n < 20000; n++) {
    try {
      if (!canopy_test::failNthAllocation(
              n, [&] { static_cast<void>(factory.createTreeFromText(xml)); })) {
        break;
      }
    } catch (const std::exception& err) {
      const std::string what = err.what();
      if (what.find("Missing port [code]") != std::string::npos) {
        missing_port_errors++;
        EXPECT_NE(what.find("bad_alloc"), std::string::npos) << n << ": " << what;
      }
    }
  }
  EXPECT_GT(missing_port_errors, 0u);  // the case this test is about was reached
}
