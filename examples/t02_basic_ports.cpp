// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tutorial 2: input and output ports. ThinkWhatToSay writes a blackboard
// entry through an output port; SaySomething reads it (or a literal)
// through an input port; a Script writes another entry.
#include <iostream>

#include "behaviortree_cpp/bt_factory.h"

namespace {

class SaySomething : public BT::SyncActionNode {
 public:
  SaySomething(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}

  static BT::PortsList providedPorts() { return {BT::InputPort<std::string>("message")}; }

  BT::NodeStatus tick() override {
    BT::Expected<std::string> msg = getInput<std::string>("message");
    if (!msg) {
      throw BT::RuntimeError("missing required input [message]: ", msg.error());
    }
    std::cout << "Robot says: " << msg.value() << std::endl;
    return BT::NodeStatus::SUCCESS;
  }
};

class ThinkWhatToSay : public BT::SyncActionNode {
 public:
  ThinkWhatToSay(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}

  static BT::PortsList providedPorts() { return {BT::OutputPort<std::string>("text")}; }

  BT::NodeStatus tick() override {
    setOutput("text", "The answer is 42");
    return BT::NodeStatus::SUCCESS;
  }
};

const char* kXml = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <Sequence name="root_sequence">
      <SaySomething     message="hello" />
      <ThinkWhatToSay   text="{the_answer}"/>
      <SaySomething     message="{the_answer}" />
      <Script           code="greeting := 'good morning'"/>
      <SaySomething     message="{greeting}" />
    </Sequence>
  </BehaviorTree>
</root>
)";

}  // namespace

int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<SaySomething>("SaySomething");
  factory.registerNodeType<ThinkWhatToSay>("ThinkWhatToSay");

  auto tree = factory.createTreeFromText(kXml);
  const BT::NodeStatus status = tree.tickWhileRunning();
  std::cout << "the_answer on the blackboard: "
            << tree.rootBlackboard()->get<std::string>("the_answer") << std::endl;
  return status == BT::NodeStatus::SUCCESS ? 0 : 1;
}
