// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A user project written the way BehaviorTree.CPP 4.x users write them.
#include <behaviortree_cpp/bt_factory.h>

#include <iostream>

class SaySomething : public BT::SyncActionNode {
 public:
  SaySomething(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<std::string>("message")}; }
  BT::NodeStatus tick() override {
    auto msg = getInput<std::string>("message");
    if (!msg) {
      throw BT::RuntimeError("missing required input [message]: ", msg.error());
    }
    std::cout << "Robot says: " << msg.value() << std::endl;
    return BT::NodeStatus::SUCCESS;
  }
};

int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<SaySomething>("SaySomething");
  auto tree = factory.createTreeFromText(R"(
    <root BTCPP_format="4">
      <BehaviorTree ID="Main">
        <Sequence>
          <Script code="greeting := 'hello'"/>
          <SaySomething message="{greeting}"/>
        </Sequence>
      </BehaviorTree>
    </root>)");
  const BT::NodeStatus status = tree.tickWhileRunning();
  std::cout << "consumer tree: " << BT::toStr(status) << std::endl;
  return status == BT::NodeStatus::SUCCESS ? 0 : 1;
}
