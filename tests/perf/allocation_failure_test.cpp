// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Out of memory: every allocation of an operation is made to fail in turn
// (failNthAllocation), and what the operation leaves behind is checked. A
// failed load registers nothing, a failed registration leaves no half of
// itself, a failed script assignment leaves no empty entry, a logger
// destroyed out of memory is detached all the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/json_export.h"
#include "behaviortree_cpp/loggers/abstract_logger.h"
#include "behaviortree_cpp/loggers/bt_cout_logger.h"
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"
#include "behaviortree_cpp/loggers/bt_minitrace_logger.h"
#include "behaviortree_cpp/loggers/bt_observer.h"
#include "counting_allocator.h"
#include "loggers/chunk_queue.h"
#include "loggers/record_queue.h"
#include "util/read_file.h"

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

// Polls `condition` for up to 5 s.
bool waitFor(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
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

// A model of Sub's ports.
const std::string kSubModel = R"(
  <TreeNodesModel>
    <SubTree ID="Sub">
      <input_port name="value" default="7"/>
      <input_port name="other" default="8"/>
    </SubTree>
  </TreeNodesModel>)";

// Replaces Main, adds Sub and the model.
const std::string kSecondDocument = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="Sub" value="7"/><AlwaysSuccess/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><ScriptCondition code="value == 7"/></BehaviorTree>)" +
                                    kSubModel + "\n</root>";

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
  const std::string kModelOnly = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="Other"><AlwaysSuccess/></BehaviorTree>)" +
                                 kSubModel + "\n</root>";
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

namespace {
constexpr const char* kTwoLeaves = R"(
<root BTCPP_format="4"><BehaviorTree ID="M">
  <Sequence><AlwaysSuccess name="a"/><AlwaysSuccess name="b"/></Sequence>
</BehaviorTree></root>)";
}  // namespace

// A logger whose constructor ran out of memory is attached to nothing: it
// stayed registered with the tree's batch (registered before it was listed
// for unregistering), and the next tick delivered to it once it was freed
// (ASan: heap-use-after-free).
TEST(OutOfMemory, ALoggerWhoseConstructionFailedIsAttachedToNothing) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kTwoLeaves);
  const std::string btlog = testing::TempDir() + "canopy_oom_logger.btlog";
  using Make = std::function<std::shared_ptr<void>()>;
  const std::vector<std::pair<const char*, Make>> loggers{
      {"TreeObserver", [&] { return std::make_shared<BT::TreeObserver>(tree); }},
      {"FileLogger2", [&] { return std::make_shared<BT::FileLogger2>(tree, btlog); }}};
  for (const auto& [name, make] : loggers) {
    SCOPED_TRACE(name);
    std::shared_ptr<void> logger;
    const size_t allocations = forEachFailingAllocation(
        [&] { logger.reset(); },  // destroyed with memory: its detaching allocates
        [&, &make = make] { logger = make(); },
        [&](size_t n, bool) {
          SCOPED_TRACE(n);
          logger.reset();
          BT::TreeObserver witness(tree);
          EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
          EXPECT_EQ(witness.getStatistics("a").success_count, 1u);
        });
    EXPECT_GT(allocations, 10u);
  }
  std::remove(btlog.c_str());
}

// The same while the tree ticks on another thread. A constructor that failed
// part-way left the logger on some nodes until its base's destructor, which
// runs after the members are freed: a tick meanwhile wrote from StdCoutLogger's
// freed line buffer, or looked up a node in TreeObserver's freed index (ASan
// and UBSan reports, about one sweep in four). A race, so not every run of the
// old code failed; each sweep here is repeated.
TEST(OutOfMemory, ALoggerWhoseConstructionFailedIsNotCalledByATickOnAnotherThread) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kTwoLeaves);
  BT::TreeObserver keeper(tree);  // the nodes batch for it, and go on ticking
  std::ostringstream discarded;
  std::streambuf* const console = std::cout.rdbuf(discarded.rdbuf());
  std::atomic<bool> stop{false};
  std::atomic<size_t> runs{0};
  std::thread ticker([&] {
    while (!stop) {
      if (tree.tickWhileRunning() == NodeStatus::SUCCESS) {
        runs++;
      }
    }
  });
  using Make = std::function<std::shared_ptr<void>()>;
  const std::vector<std::pair<const char*, Make>> loggers{
      {"StdCoutLogger", [&] { return std::make_shared<BT::StdCoutLogger>(tree); }},
      {"TreeObserver", [&] { return std::make_shared<BT::TreeObserver>(tree); }}};
  for (int round = 0; round < 4; round++) {
    for (const auto& [name, make] : loggers) {
      SCOPED_TRACE(name);
      std::shared_ptr<void> logger;
      const size_t allocations = forEachFailingAllocation(
          [&] { logger.reset(); }, [&, &make = make] { logger = make(); },
          [&](size_t, bool) {
            std::this_thread::sleep_for(std::chrono::microseconds(200));
          });
      EXPECT_GT(allocations, 5u);
      logger.reset();
    }
  }
  stop = true;
  ticker.join();
  std::cout.rdbuf(console);
  EXPECT_GT(runs.load(), 0u);
  EXPECT_EQ(keeper.getStatistics(tree.rootNode()->UID()).success_count, runs.load());
}

namespace {
// Counts the changes it is told, one call per change (it takes no batches).
class CountingLogger : public BT::StatusChangeLogger {
 public:
  explicit CountingLogger(BT::Tree& tree) : StatusChangeLogger(tree.rootNode()) {}
  ~CountingLogger() override { unsubscribeFromTreeChanges(); }
  void callback(BT::Duration /*timestamp*/, const BT::TreeNode& /*node*/,
                NodeStatus /*prev*/, NodeStatus /*status*/) override {
    changes++;
  }
  void flush() override {}
  size_t changes = 0;
};
}  // namespace

// Detaching a logger (its destructor) made each node's observer list anew
// without it, and a bad_alloc there ended the program (std::terminate, out
// of a destructor). The removal now never fails: the list left is empty (no
// allocation), or the logger's slot is overwritten in place when the
// shorter list cannot be made. Whichever allocation fails, the loggers that
// stay are told every change, the one destroyed nothing (ASan: a call to it
// is a heap-use-after-free), and one attached afterwards works. With the
// logger alone on the tree, or beside one that batches (the nodes keep
// batching with a placeholder in their lists), or beside a batching and a
// live one (the nodes notify live).
TEST(OutOfMemory, ALoggerDestroyedOutOfMemoryIsDetachedFromEveryNode) {
  const std::string btlog = testing::TempDir() + "canopy_oom_detach.btlog";
  for (const int keepers : {0, 1, 2}) {
    SCOPED_TRACE(keepers);
    BT::BehaviorTreeFactory factory;
    auto tree = factory.createTreeFromText(kTwoLeaves);
    std::unique_ptr<BT::TreeObserver> batching_keeper;
    std::unique_ptr<CountingLogger> live_keeper;
    if (keepers >= 1) {
      batching_keeper = std::make_unique<BT::TreeObserver>(tree);
    }
    if (keepers >= 2) {
      live_keeper = std::make_unique<CountingLogger>(tree);
    }
    using Make = std::function<std::shared_ptr<void>()>;
    const std::vector<std::pair<const char*, Make>> loggers{
        {"TreeObserver", [&] { return std::make_shared<BT::TreeObserver>(tree); }},
        {"FileLogger2", [&] { return std::make_shared<BT::FileLogger2>(tree, btlog); }},
        {"CountingLogger", [&] { return std::make_shared<CountingLogger>(tree); }}};
    size_t ticks = 0;
    for (const auto& [name, make] : loggers) {
      SCOPED_TRACE(name);
      std::shared_ptr<void> logger;
      const size_t allocations = forEachFailingAllocation(
          [&, &make = make] { logger = make(); },  // attached with memory
          [&] { logger.reset(); },
          [&](size_t n, bool /*threw*/) {
            SCOPED_TRACE(n);
            const size_t live_before = live_keeper ? live_keeper->changes : 0;
            EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
            ticks++;
            if (batching_keeper) {
              EXPECT_EQ(batching_keeper->getStatistics("a").success_count, ticks);
              EXPECT_EQ(batching_keeper->getStatistics("b").success_count, ticks);
            }
            if (live_keeper) {
              // The Sequence: RUNNING, SUCCESS, IDLE; each leaf: SUCCESS, IDLE.
              EXPECT_EQ(live_keeper->changes - live_before, 7u);
            }
          });
      if (keepers == 0 && std::string(name) != "FileLogger2") {
        EXPECT_EQ(allocations, 0u);  // the lists left are empty: nothing to allocate
      } else if (keepers > 0) {
        EXPECT_GT(allocations, 5u);  // the shorter lists
      }
    }
    BT::TreeObserver attached_after(tree);
    EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
    EXPECT_EQ(attached_after.getStatistics("a").success_count, 1u);
    if (batching_keeper) {
      EXPECT_EQ(batching_keeper->getStatistics("a").success_count, ticks + 1);
    }
  }
  std::remove(btlog.c_str());
}

// A file of a few bytes read while memory runs out was refused as "too
// large to be read into memory" (the CLI said so of a 1 KB tree): the
// reason is now that there was not enough memory, and a read that gets
// its memory returns the whole file.
TEST(OutOfMemory, ASmallFileReadOutOfMemorySaysSoNotTooLarge) {
  const std::string path = testing::TempDir() + "canopy_oom_read.xml";
  const std::string text(1000, 'x');
  ASSERT_TRUE(std::ofstream(path) << text);
  size_t failed = 0;
  forEachFailingAllocation(
      [] {},
      [&] {
        std::string problem;
        const auto bytes = BT::detail::tryReadFile(path, 1 << 20, problem);
        if (bytes) {
          EXPECT_EQ(*bytes, text);
        } else {
          failed++;
          EXPECT_EQ(problem, "there is not enough memory to read it");
        }
      },
      [](size_t, bool) {});
  EXPECT_GT(failed, 0u);
  std::remove(path.c_str());
}

// The timer thread out of memory when a Delay's timer fires: keeping the
// timer's map node as a spare grew a vector, and the bad_alloc ended the
// program (std::terminate). A spare is a cache: it is dropped instead.
TEST(OutOfMemory, TheTimerThreadGoesOnWhenItsAllocationsFail) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="M">
  <Delay delay_msec="20"><AlwaysSuccess/></Delay>
</BehaviorTree></root>)");
  {
    canopy_test::OtherThreadsOutOfMemory no_memory;
    ASSERT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // the timer is armed (this thread)
    // It fires on the timer thread, whose allocations fail.
    EXPECT_TRUE(
        waitFor([] { return canopy_test::OtherThreadsOutOfMemory::failures() > 0; }));
  }
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
}

namespace {
// The (name, phase) of each event of a MinitraceLogger's file.
std::vector<std::pair<std::string, std::string>> traceEvents(const std::string& path) {
  std::ifstream file(path);
  const nlohmann::json trace = nlohmann::json::parse(file);
  std::vector<std::pair<std::string, std::string>> events;
  for (const auto& event : trace.at("traceEvents")) {
    events.emplace_back(event.at("name").get<std::string>(),
                        event.at("ph").get<std::string>());
  }
  return events;
}
}  // namespace

// A MinitraceLogger's writer thread out of memory while it takes the
// events: the bad_alloc ended the program (std::terminate). The events now
// wait in the queue, in their order, and the file gets them all once memory
// is back: the same events as a twin logger's that had memory.
TEST(OutOfMemory, ATraceWriterOutOfMemoryKeepsTheEventsInOrder) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kTwoLeaves);
  const std::string starved = testing::TempDir() + "canopy_oom_starved.json";
  const std::string reference = testing::TempDir() + "canopy_oom_reference.json";
  const auto three_ticks = [&] {
    for (int i = 0; i < 3; i++) {
      EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
    }
  };
  {
    BT::MinitraceLogger logger(tree, reference.c_str());  // with memory
    three_ticks();
  }
  {
    BT::MinitraceLogger logger(tree, starved.c_str());
    canopy_test::OtherThreadsOutOfMemory no_memory;
    three_ticks();
    // The writer takes the events every 10 ms: it has failed at least once.
    EXPECT_TRUE(
        waitFor([] { return canopy_test::OtherThreadsOutOfMemory::failures() > 0; }));
  }  // memory is back before the logger's last drain (members go in reverse order)
  const auto expected = traceEvents(reference);
  ASSERT_EQ(expected.size(), 12u);  // per tick: the Sequence begins, two leaves, it ends
  EXPECT_EQ(traceEvents(starved), expected);
  std::remove(starved.c_str());
  std::remove(reference.c_str());
}

namespace {
// One record queue's records, pushed in order and taken by takes whose
// allocations fail now and then: each comes out once, in order.
TEST(OutOfMemory, ARecordQueueTakeThatFailsKeepsItsRecords) {
  BT::detail::RecordQueue<int> queue;
  std::vector<int> taken;
  int next = 0;
  size_t failed_takes = 0;
  for (int round = 0; round < 40; round++) {
    for (int i = 0; i < 3000; i++) {
      queue.push(next++);
    }
    std::vector<int> out;  // new each time: its room is allocated by the take
    try {
      canopy_test::failNthAllocation(1 + round % 3, [&] { queue.takeInto(out); });
      taken.insert(taken.end(), out.begin(), out.end());
    } catch (const std::bad_alloc&) {
      failed_takes++;
    }
  }
  std::vector<int> out;
  queue.takeInto(out);
  taken.insert(taken.end(), out.begin(), out.end());
  EXPECT_GT(failed_takes, 5u);
  ASSERT_EQ(taken.size(), static_cast<size_t>(next));
  for (int i = 0; i < next; i++) {
    ASSERT_EQ(taken[i], i);
  }
  EXPECT_EQ(queue.pending(), 0u);
}

// The same for FileLogger2's byte queue, whose write may also fail: what a
// failed drain wrote is not written again (a chunk once written is emptied).
TEST(OutOfMemory, AChunkQueueDrainThatFailsWritesEachByteOnce) {
  BT::detail::ChunkQueue queue;
  std::vector<uint32_t> written;
  uint32_t next = 0;
  size_t failed_drains = 0;
  for (int round = 0; round < 12; round++) {
    // 20 chunks: more than the lists' reserved room, so their pushes allocate.
    for (size_t i = 0; i < 20 * BT::detail::ChunkQueue::kChunkBytes / 4; i++) {
      queue.push(4, [&](unsigned char* out) {
        std::memcpy(out, &next, 4);
        next++;
        return size_t(4);
      });
    }
    int writes = 0;
    const auto write = [&](const unsigned char* bytes, size_t size) {
      if (round % 4 == 3 && ++writes == 3) {
        throw std::runtime_error("the disk");  // a failed write mid-drain
      }
      // All or nothing, as FileLogger2's (it formats, then writes).
      std::vector<uint32_t> values(size / 4);
      std::memcpy(values.data(), bytes, values.size() * 4);
      written.insert(written.end(), values.begin(), values.end());
    };
    try {
      // The test's own vector grows in `write` too: that may be what fails.
      canopy_test::failNthAllocation(1 + round % 4, [&] { queue.drain(write); });
    } catch (const std::exception&) {
      failed_drains++;
    }
  }
  queue.drain([&](const unsigned char* bytes, size_t size) {
    for (size_t at = 0; at + 4 <= size; at += 4) {
      uint32_t value = 0;
      std::memcpy(&value, bytes + at, 4);
      written.push_back(value);
    }
  });
  EXPECT_GT(failed_drains, 3u);
  ASSERT_EQ(written.size(), static_cast<size_t>(next));
  for (uint32_t i = 0; i < next; i++) {
    ASSERT_EQ(written[i], i);
  }
}
}  // namespace

// ---- JSON and substitution rules

namespace oom_json {
struct Sample3 {
  double x = 0, y = 0, z = 0;
};
BT_JSON_CONVERTER(Sample3, v) {
  add_field("x", &v.x);
  add_field("y", &v.y);
  add_field("z", &v.z);
}
// The import test's own type: registered there, so that the registration
// test, in whichever order they run, starts from an unregistered type.
struct Imported3 {
  double x = 0, y = 0, z = 0;
};
BT_JSON_CONVERTER(Imported3, v) {
  add_field("x", &v.x);
  add_field("y", &v.y);
  add_field("z", &v.z);
}
}  // namespace oom_json

// A JSON converter registration out of memory registers all of it or none:
// a converter assigned through operator[] was left empty when its copy
// failed (std::bad_function_call from every later toJson/fromJson). The
// explicit converters are registered here: addConverter<T>() also makes and
// destroys a JSON value, and nlohmann 3.11.2's destructor allocates (out of
// memory there, std::terminate; docs/observability.md).
TEST(OutOfMemory, AFailedJsonConverterRegistrationLeavesNoEmptyConverter) {
  using oom_json::Sample3;
  auto& exporter = BT::JsonExporter::get();
  nlohmann::json encoded;
  to_json(encoded, Sample3{4, 5, 6});
  const size_t allocations = forEachFailingAllocation(
      [] {},
      [&] {
        exporter.addConverter<Sample3>(
            [](const Sample3& value, nlohmann::json& dst) { to_json(dst, value); },
            false);
        exporter.addConverter<Sample3>(
            [](const nlohmann::json& src, Sample3& value) { from_json(src, value); });
      },
      [&](size_t n, bool threw) {
        SCOPED_TRACE(n);
        nlohmann::json out;
        const bool exported = exporter.toJson(BT::Any(Sample3{1, 2, 3}), out);
        if (exported) {
          EXPECT_EQ(out.at("x"), 1.0);
        }
        const auto decoded = exporter.fromJson(encoded, typeid(Sample3));
        if (decoded) {
          EXPECT_EQ(decoded->first.cast<Sample3>().y, 5.0);
        }
        if (!threw) {
          EXPECT_TRUE(exported);
          EXPECT_TRUE(decoded);
        }
      });
  EXPECT_GT(allocations, 5u);
}

// An import out of memory throws: it skipped the member silently, as one the
// exporter cannot decode. What it imported before is whole.
TEST(OutOfMemory, AnImportOutOfMemoryThrowsInsteadOfSkippingMembers) {
  BT::JsonExporter::get().addConverter<oom_json::Imported3>();
  nlohmann::json json = {
      {"count", 3}, {"name", std::string(40, 'n')}, {"list", {1.5, 2.5}}};
  to_json(json["point"], oom_json::Imported3{7, 8, 9});
  auto bb = BT::Blackboard::create();
  const size_t allocations = forEachFailingAllocation(
      [&] {
        bb = BT::Blackboard::create();
        // Declared already: the member is read as the entry's type.
        bb->set("list", std::vector<double>{});
      },
      [&] { BT::ImportBlackboardFromJSON(json, *bb); },
      [&](size_t n, bool threw) {
        SCOPED_TRACE(n);
        if (!threw) {
          EXPECT_EQ(bb->get<int>("count"), 3);
          EXPECT_EQ(bb->get<std::string>("name"), std::string(40, 'n'));
          EXPECT_EQ(bb->get<oom_json::Imported3>("point").z, 9.0);
          EXPECT_EQ(bb->get<std::vector<double>>("list"),
                    (std::vector<double>{1.5, 2.5}));
        }
        for (const auto& key : bb->getKeys()) {
          EXPECT_FALSE(bb->getEntry(std::string(key))->value.empty()) << key;
        }
        const auto list = bb->get<std::vector<double>>("list");  // old or new, whole
        EXPECT_TRUE(list.empty() || list == (std::vector<double>{1.5, 2.5}));
      });
  EXPECT_GT(allocations, 5u);
}

// A substitution rule is added whole or not at all: out of memory after its
// place in the order, the order named a filter with no rule.
// (loadSubstitutionRuleFromJSON adds its rules to copies swapped in at the
// end; it parses JSON, whose values' destructor allocates, so it is not
// swept here.)
TEST(OutOfMemory, AFailedRuleAdditionAddsNoHalfRule) {
  BT::BehaviorTreeFactory factory;
  const std::string filter(40, 'f');  // beyond the short-string buffer
  const std::string xml =
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><AlwaysSuccess name=\"" + filter +
      "\"/></BehaviorTree></root>";
  const size_t allocations = forEachFailingAllocation(
      [&] {
        factory.clearSubstitutionRules();
        factory.addSubstitutionRule("unrelated",
                                    "AlwaysSuccess");  // the rules are looked at
      },
      [&] { factory.addSubstitutionRule(filter, "AlwaysFailure"); },
      [&](size_t n, bool threw) {
        SCOPED_TRACE(n);
        EXPECT_EQ(factory.substitutionRules().count(filter), threw ? 0u : 1u);
        // The node the filter names: substituted only by a whole rule (a
        // half one made the build throw std::out_of_range).
        auto tree = factory.createTreeFromText(xml);
        EXPECT_EQ(tree.tickWhileRunning(),
                  threw ? NodeStatus::SUCCESS : NodeStatus::FAILURE);
      });
  EXPECT_GT(allocations, 1u);
}
