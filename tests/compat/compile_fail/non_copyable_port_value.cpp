// EXPECT: BT::Any requires copyable types
#include <behaviortree_cpp/bt_factory.h>
#include <memory>
class WritesUniquePtr : public BT::SyncActionNode {
 public:
  WritesUniquePtr(const std::string& name, const BT::NodeConfig& config) : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::OutputPort<std::unique_ptr<int>>("out")}; }
  BT::NodeStatus tick() override {
    static_cast<void>(setOutput("out", std::make_unique<int>(1)));
    return BT::NodeStatus::SUCCESS;
  }
};
int main() {}
