// EXPECT: since you have a static method providedPorts()
#include <behaviortree_cpp/bt_factory.h>
class NoConfigConstructor : public BT::SyncActionNode {
 public:
  explicit NoConfigConstructor(const std::string& name) : BT::SyncActionNode(name, {}) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("x")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};
int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<NoConfigConstructor>("X");
}
