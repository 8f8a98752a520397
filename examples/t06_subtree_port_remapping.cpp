// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tutorial 6: each SubTree has its own blackboard; ports are connected to
// the parent's entries by explicit remapping (`target="{move_goal}"`).
#include <iostream>

#include "behaviortree_cpp/bt_factory.h"

namespace {

class MoveBase : public BT::SyncActionNode {
 public:
  MoveBase(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}

  static BT::PortsList providedPorts() {
    return {BT::InputPort<std::string>("goal"), BT::OutputPort<std::string>("result")};
  }

  BT::NodeStatus tick() override {
    const std::string goal = getInput<std::string>("goal").value();
    std::cout << "[ MoveBase: going to " << goal << " ]" << std::endl;
    setOutput("result", "arrived at " + goal);
    return BT::NodeStatus::SUCCESS;
  }
};

const char* kXml = R"(
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Script code=" move_goal:='kitchen' " />
      <SubTree ID="MoveRobot" target="{move_goal}" result="{move_result}" />
      <Script code=" done := move_result " />
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="MoveRobot">
    <Fallback>
      <Sequence>
        <MoveBase goal="{target}" result="{result}"/>
        <Script code=" trips := 1 " />
      </Sequence>
      <ForceFailure>
        <Script code=" result:='error' " />
      </ForceFailure>
    </Fallback>
  </BehaviorTree>
</root>
)";

}  // namespace

int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<MoveBase>("MoveBase");
  auto tree = factory.createTreeFromText(kXml);
  const BT::NodeStatus status = tree.tickWhileRunning();

  // "move_result" was written inside the subtree through the remapping;
  // "trips" stayed in the subtree's own blackboard.
  auto main_bb = tree.subtrees[0]->blackboard;
  auto sub_bb = tree.subtrees[1]->blackboard;
  std::cout << "main: move_result = " << main_bb->get<std::string>("move_result") << std::endl;
  std::cout << "main has 'trips': " << (main_bb->getEntry("trips") ? "yes" : "no") << std::endl;
  std::cout << "subtree: trips = " << sub_bb->get<int>("trips") << std::endl;
  const bool ok = status == BT::NodeStatus::SUCCESS && !main_bb->getEntry("trips") &&
                  main_bb->get<std::string>("move_result") == "arrived at kitchen";
  return ok ? 0 : 1;
}
