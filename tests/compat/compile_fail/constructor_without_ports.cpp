// EXPECT: you MUST implement the static method
#include <behaviortree_cpp/bt_factory.h>
class NoPorts : public BT::SyncActionNode {
 public:
  NoPorts(const std::string& name, const BT::NodeConfig& config) : BT::SyncActionNode(name, config) {}
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};
int main() {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<NoPorts>("X");
}
