// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tutorial 4: an asynchronous action in a ReactiveSequence. MoveBase runs
// for several ticks; the condition before it is checked again on every tick,
// and when the battery runs low the move is halted.
#include <iostream>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_cout_logger.h"

namespace {

int g_battery = 100;

class MoveBaseAction : public BT::StatefulActionNode {
 public:
  MoveBaseAction(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}

  static BT::PortsList providedPorts() { return {BT::InputPort<int>("steps")}; }

  BT::NodeStatus onStart() override {
    if (!getInput("steps", remaining_)) {
      throw BT::RuntimeError("missing required input [steps]");
    }
    std::cout << "[ MoveBase: SEND REQUEST ] steps: " << remaining_ << std::endl;
    return BT::NodeStatus::RUNNING;
  }

  BT::NodeStatus onRunning() override {
    if (--remaining_ > 0) {
      std::cout << "[ MoveBase: moving, " << remaining_ << " steps left ]" << std::endl;
      return BT::NodeStatus::RUNNING;
    }
    std::cout << "[ MoveBase: FINISHED ]" << std::endl;
    return BT::NodeStatus::SUCCESS;
  }

  void onHalted() override { std::cout << "[ MoveBase: ABORTED ]" << std::endl; }

 private:
  int remaining_ = 0;
};

const char* kXml = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence>
      <BatteryOK/>
      <MoveBase steps="5"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
)";

}  // namespace

int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerSimpleCondition("BatteryOK", [](BT::TreeNode&) {
    g_battery -= 30;
    std::cout << "[ Battery: " << g_battery << "% ]" << std::endl;
    return g_battery > 0 ? BT::NodeStatus::SUCCESS : BT::NodeStatus::FAILURE;
  });
  factory.registerNodeType<MoveBaseAction>("MoveBase");

  auto tree = factory.createTreeFromText(kXml);
  BT::StdCoutLogger logger(tree);
  logger.enableTransitionToIdle(false);

  BT::NodeStatus status = BT::NodeStatus::RUNNING;
  for (int tick = 1; status == BT::NodeStatus::RUNNING; tick++) {
    std::cout << "--- tick " << tick << " ---" << std::endl;
    status = tree.tickOnce();
  }
  std::cout << "result: " << BT::toStr(status) << std::endl;
  // The battery runs out on the 4th tick, before MoveBase's 5 steps.
  return status == BT::NodeStatus::FAILURE ? 0 : 1;
}
