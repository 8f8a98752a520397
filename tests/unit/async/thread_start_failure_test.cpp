// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The library's own threads when the system cannot start one (out of memory
// or at the limit of threads): std::thread throws std::system_error, whose
// text was all an application saw, "Resource temporarily unavailable"; it
// now says whose thread it was, and is still that std::system_error. Found
// by tools.OutOfMemory.RunATreeWithLoggers. Here a default stack as large as
// the whole user address space makes every new thread fail the same way.
#include <gtest/gtest.h>
#include <pthread.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <system_error>

#include "behaviortree_cpp/action_node.h"
#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"
#include "behaviortree_cpp/loggers/bt_minitrace_logger.h"
#include "test_nodes.h"

namespace {

// While it lives, no thread can be started: pthread_create cannot map the
// default stack (128 TiB, x86-64's whole user address space, whatever the
// kernel's overcommit setting) and fails with EAGAIN.
class NoNewThreads {
 public:
  NoNewThreads() {
    EXPECT_EQ(pthread_getattr_default_np(&saved_), 0);
    pthread_attr_t huge;
    pthread_attr_init(&huge);
    pthread_attr_setstacksize(&huge, size_t{1} << 47);
    EXPECT_EQ(pthread_setattr_default_np(&huge), 0);
    pthread_attr_destroy(&huge);
  }
  ~NoNewThreads() {
    pthread_setattr_default_np(&saved_);
    pthread_attr_destroy(&saved_);
  }
  NoNewThreads(const NoNewThreads&) = delete;
  NoNewThreads& operator=(const NoNewThreads&) = delete;

 private:
  pthread_attr_t saved_{};
};

class Crunch : public BT::ThreadedAction {
 public:
  Crunch(const std::string& name, const BT::NodeConfig& config)
      : BT::ThreadedAction(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

std::string xmlOf(const std::string& body) {
  return R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)" + body +
         "</BehaviorTree></root>";
}

const std::string kUnavailable =
    "thread (out of memory, or the limit of threads reached): Resource temporarily "
    "unavailable";

// Ticks until the tree completes or `limit` passes (a tree left waiting for
// a timer that was never armed must fail the test, not hang it).
BT::NodeStatus tickUntilDone(BT::Tree& tree, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  BT::NodeStatus status = tree.tickOnce();
  while (status == BT::NodeStatus::RUNNING &&
         std::chrono::steady_clock::now() < deadline) {
    tree.sleep(std::chrono::milliseconds(1));
    status = tree.tickOnce();
  }
  return status;
}

// What the first tick throws while no thread can be started.
std::string errorOfATickWithoutThreads(BT::Tree& tree) {
  NoNewThreads no_threads;
  try {
    tree.tickOnce();
  } catch (const std::exception& thrown) {
    return thrown.what();
  }
  return "no error";
}

template <typename Logger>
std::string constructionError(BT::Tree& tree, const std::string& file) {
  try {
    Logger logger(tree, file.c_str());
  } catch (const std::system_error& error) {  // std::thread's, as in 4.x
    EXPECT_EQ(error.code(), std::errc::resource_unavailable_try_again);
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST(ThreadStartFailure, ALoggerSaysItsWriterThreadCouldNotStart) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(xmlOf("<AlwaysSuccess/>"));
  const std::string dir =
      testing::TempDir() + "canopy_thread_start_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::string file_logger;
  std::string trace_logger;
  {
    NoNewThreads no_threads;
    file_logger = constructionError<BT::FileLogger2>(tree, dir + "/no_thread.btlog");
    trace_logger = constructionError<BT::MinitraceLogger>(tree, dir + "/no_thread.json");
  }
  EXPECT_EQ(file_logger, "FileLogger2: cannot start the writer " + kUnavailable);
  EXPECT_EQ(trace_logger, "MinitraceLogger: cannot start the writer " + kUnavailable);
  // Neither stayed attached: the tree ticks, and a logger made now works.
  EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  {
    BT::FileLogger2 logger(tree, dir + "/thread.btlog");
    EXPECT_EQ(tree.tickOnce(), BT::NodeStatus::SUCCESS);
  }
  std::filesystem::remove_all(dir);
}

TEST(ThreadStartFailure, ADelaySaysTheTimerThreadCouldNotStart) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      xmlOf(R"(<Delay name="wait" delay_msec="1"><AlwaysSuccess/></Delay>)"));
  const std::string error = errorOfATickWithoutThreads(tree);
  EXPECT_NE(error.find("TimerQueue: cannot start the timer " + kUnavailable),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("wait"), std::string::npos) << error;  // the node
  // Threads again: the next tick arms the timer, and the tree completes
  // (it waited for good, for a timer marked started that did not exist).
  EXPECT_EQ(tree.rootNode()->status(), BT::NodeStatus::IDLE);
  EXPECT_EQ(tickUntilDone(tree, std::chrono::seconds(5)), BT::NodeStatus::SUCCESS);
}

TEST(ThreadStartFailure, ATimeoutArmsItsTimerAtTheNextTick) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);  // AsyncAction: RUNNING until told
  auto tree = factory.createTreeFromText(
      xmlOf(R"(<Timeout name="limit" msec="20"><AsyncAction/></Timeout>)"));
  const std::string error = errorOfATickWithoutThreads(tree);
  EXPECT_NE(error.find("TimerQueue: cannot start the timer " + kUnavailable),
            std::string::npos)
      << error;
  // The child runs for good: only a timer armed by the next tick stops it
  // (the child ran with no limit at all).
  EXPECT_EQ(tickUntilDone(tree, std::chrono::seconds(5)), BT::NodeStatus::FAILURE);
}

TEST(ThreadStartFailure, AThreadedActionSaysItsWorkerCouldNotStart) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Crunch>("Crunch");
  auto tree = factory.createTreeFromText(xmlOf(R"(<Crunch name="crunch"/>)"));
  const std::string error = errorOfATickWithoutThreads(tree);
  EXPECT_NE(error.find("ThreadedAction: cannot start the worker " + kUnavailable),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("crunch"), std::string::npos) << error;
  // The node is still IDLE: the next tick starts its worker, no halt needed.
  auto* crunch = tree.rootNode();
  EXPECT_EQ(crunch->status(), BT::NodeStatus::IDLE);
  EXPECT_EQ(tickUntilDone(tree, std::chrono::seconds(5)), BT::NodeStatus::SUCCESS);
}
