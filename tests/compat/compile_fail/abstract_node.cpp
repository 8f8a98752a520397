// EXPECT: Some methods are pure virtual
#include <behaviortree_cpp/bt_factory.h>
class Abstract : public BT::SyncActionNode {
 public:
  Abstract(const std::string& name, const BT::NodeConfig& config) : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
};
int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Abstract>("X");
}
