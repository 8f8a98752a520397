// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A program that uses the library's time and threads as an application
// does: Sleep, Delay and Timeout (the tree's timer thread), a ThreadedAction
// (a worker thread and its wake-up signal), a retry and a Parallel, run to
// the end once on the steady clock and once on a ManualClock (whose sleep
// advances the clock). oom_sweep runs it with one of its allocations
// failing (tests/tools/CMakeLists.txt): the result must be the right one or
// an error that says memory ran out. A timer that could not be armed must
// not leave a node waiting for good, nor a child running without its limit
// (each run is also bounded by the sweep's timeout).
//
//   oom_timers_run
//
// stdout: "<clock>: <status>, worker steps <n>, attempts <n>" per clock.
// Errors: "Error: <what>" on stderr, exit code 1.
#include <behaviortree_cpp/bt_factory.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

namespace {

// Counts `steps` on its worker thread, a short pause each, then SUCCESS.
class CountInThread : public BT::ThreadedAction {
 public:
  CountInThread(const std::string& name, const BT::NodeConfig& config)
      : BT::ThreadedAction(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("steps")}; }
  BT::NodeStatus tick() override {
    const int steps = getInput<int>("steps").value();
    for (int i = 0; i < steps; i++) {
      if (isHaltRequested()) {
        return BT::NodeStatus::IDLE;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      total_steps.fetch_add(1);
    }
    return BT::NodeStatus::SUCCESS;
  }
  static inline std::atomic<int> total_steps{0};
};

// FAILURE on its first two ticks of a run, then SUCCESS.
class SucceedsThirdTime : public BT::SyncActionNode {
 public:
  SucceedsThirdTime(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override {
    ++attempts;
    return attempts % 3 == 0 ? BT::NodeStatus::SUCCESS : BT::NodeStatus::FAILURE;
  }
  static inline int attempts = 0;
};

const char* const kTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Sleep msec="1" />
      <Delay delay_msec="1"><Script code="delayed := true" /></Delay>
      <Timeout msec="60000"><CountInThread steps="3" /></Timeout>
      <Inverter>
        <Timeout msec="2"><Sleep msec="60000" /></Timeout>
      </Inverter>
      <RetryUntilSuccessful num_attempts="3"><SucceedsThirdTime /></RetryUntilSuccessful>
      <Parallel success_count="2" failure_count="1">
        <Sleep msec="1" />
        <CountInThread steps="2" />
      </Parallel>
      <ScriptCondition code="delayed" />
    </Sequence>
  </BehaviorTree>
</root>
)";

std::string runOnce(BT::BehaviorTreeFactory& factory,
                    const std::shared_ptr<BT::ManualClock>& manual) {
  CountInThread::total_steps = 0;
  SucceedsThirdTime::attempts = 0;
  BT::Tree tree = factory.createTree("Main");
  if (manual) {
    tree.setClock(manual);
  }
  const BT::NodeStatus status = tree.tickWhileRunning(std::chrono::milliseconds(1));
  return std::string(manual ? "manual" : "steady") + ": " + BT::toStr(status) +
         ", worker steps " + std::to_string(CountInThread::total_steps.load()) +
         ", attempts " + std::to_string(SucceedsThirdTime::attempts) + "\n";
}

int run() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<CountInThread>("CountInThread");
  factory.registerNodeType<SucceedsThirdTime>("SucceedsThirdTime");
  factory.registerBehaviorTreeFromText(kTree);
  // A std::string, not a stringstream (oom_tree_run.cpp says why), printed whole.
  std::string out = runOnce(factory, nullptr);
  out += runOnce(factory, std::make_shared<BT::ManualClock>());
  std::cout << out << std::flush;
  return std::cout ? 0 : 1;
}

}  // namespace

int main() {
  try {
    return run();
  } catch (const std::exception& error) {
    std::cerr << "Error: " << error.what() << "\n";
    return 1;
  }
}
