// EXPECT: accepts only classed derived from either ActionNodeBase
#include <behaviortree_cpp/bt_factory.h>
struct NotANode {
  NotANode(const std::string&, const BT::NodeConfig&) {}
  static BT::PortsList providedPorts() { return {}; }
};
int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<NotANode>("X");
}
