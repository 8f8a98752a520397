// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tutorial 3: ports of a user type. Position2D is parsed from "x;y" with a
// convertFromString specialisation; a literal is converted once, when the
// tree is created.
#include <iostream>

#include "behaviortree_cpp/bt_factory.h"

struct Position2D {
  double x = 0;
  double y = 0;
};

namespace BT {
template <>
inline Position2D convertFromString(StringView str) {
  const auto parts = splitString(str, ';');
  if (parts.size() != 2) {
    throw RuntimeError("invalid input: expected 'x;y'");
  }
  return {convertFromString<double>(parts[0]), convertFromString<double>(parts[1])};
}
}  // namespace BT

namespace {

class CalculateGoal : public BT::SyncActionNode {
 public:
  CalculateGoal(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}

  static BT::PortsList providedPorts() { return {BT::OutputPort<Position2D>("goal")}; }

  BT::NodeStatus tick() override {
    setOutput("goal", Position2D{1.1, 2.3});
    return BT::NodeStatus::SUCCESS;
  }
};

class PrintTarget : public BT::SyncActionNode {
 public:
  PrintTarget(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}

  static BT::PortsList providedPorts() {
    return {BT::InputPort<Position2D>("target", "the position to print")};
  }

  BT::NodeStatus tick() override {
    auto target = getInput<Position2D>("target");
    if (!target) {
      throw BT::RuntimeError("error reading port [target]: ", target.error());
    }
    std::cout << "Target positions: [ " << target->x << ", " << target->y << " ]" << std::endl;
    return BT::NodeStatus::SUCCESS;
  }
};

const char* kXml = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <Sequence name="root">
      <CalculateGoal goal="{GoalPosition}" />
      <PrintTarget   target="{GoalPosition}" />
      <Script        code="OtherGoal := '-1;3'" />
      <PrintTarget   target="{OtherGoal}" />
      <PrintTarget   target="0.5;-7" />
    </Sequence>
  </BehaviorTree>
</root>
)";

}  // namespace

int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<CalculateGoal>("CalculateGoal");
  factory.registerNodeType<PrintTarget>("PrintTarget");
  auto tree = factory.createTreeFromText(kXml);
  return tree.tickWhileRunning() == BT::NodeStatus::SUCCESS ? 0 : 1;
}
