// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tutorial 1: a first tree. Three kinds of user nodes (a simple condition,
// a class derived from SyncActionNode, a member function registered as a
// simple action) in a Sequence written in XML.
#include <iostream>

#include "behaviortree_cpp/bt_factory.h"

namespace {

BT::NodeStatus CheckBattery() {
  std::cout << "[ Battery: OK ]" << std::endl;
  return BT::NodeStatus::SUCCESS;
}

class GripperInterface {
 public:
  BT::NodeStatus open() {
    open_ = true;
    std::cout << "GripperInterface::open" << std::endl;
    return BT::NodeStatus::SUCCESS;
  }
  BT::NodeStatus close() {
    open_ = false;
    std::cout << "GripperInterface::close" << std::endl;
    return BT::NodeStatus::SUCCESS;
  }

 private:
  bool open_ = true;
};

class ApproachObject : public BT::SyncActionNode {
 public:
  explicit ApproachObject(const std::string& name) : BT::SyncActionNode(name, {}) {}

  BT::NodeStatus tick() override {
    std::cout << "ApproachObject: " << this->name() << std::endl;
    return BT::NodeStatus::SUCCESS;
  }
};

const char* kXml = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <Sequence name="root_sequence">
      <CheckBattery   name="check_battery"/>
      <OpenGripper    name="open_gripper"/>
      <ApproachObject name="approach_object"/>
      <CloseGripper   name="close_gripper"/>
    </Sequence>
  </BehaviorTree>
</root>
)";

}  // namespace

int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ApproachObject>("ApproachObject");
  factory.registerSimpleCondition("CheckBattery", [](BT::TreeNode&) { return CheckBattery(); });

  GripperInterface gripper;
  factory.registerSimpleAction("OpenGripper", [&](BT::TreeNode&) { return gripper.open(); });
  factory.registerSimpleAction("CloseGripper", [&](BT::TreeNode&) { return gripper.close(); });

  auto tree = factory.createTreeFromText(kXml);
  const BT::NodeStatus status = tree.tickWhileRunning();
  std::cout << "Tree finished: " << BT::toStr(status) << std::endl;
  return status == BT::NodeStatus::SUCCESS ? 0 : 1;
}
