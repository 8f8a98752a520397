// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A plugin, as users write them: node types and a port type whose string
// converter exists only inside this library (and, with CANOPY_PLUGIN_TREE
// set, a tree).
#include <cstdlib>
#include <string>

#include "behaviortree_cpp/bt_factory.h"

namespace plugin_types {
struct Speed {
  double meters_per_second = 0;
};
}  // namespace plugin_types

namespace BT {
template <>
inline plugin_types::Speed convertFromString<plugin_types::Speed>(StringView text) {
  // "<number>kmh" or "<number>" (m/s)
  std::string str(text);
  plugin_types::Speed speed;
  if (str.size() > 3 && str.compare(str.size() - 3, 3, "kmh") == 0) {
    speed.meters_per_second = std::stod(str.substr(0, str.size() - 3)) / 3.6;
  } else {
    speed.meters_per_second = std::stod(str);
  }
  return speed;
}
}  // namespace BT

namespace {

class PluginDrive : public BT::SyncActionNode {
 public:
  PluginDrive(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<plugin_types::Speed>("speed", "how fast"),
            BT::OutputPort<double>("mps", "the speed in m/s")};
  }
  BT::NodeStatus tick() override {
    auto speed = getInput<plugin_types::Speed>("speed");
    if (!speed) {
      throw BT::RuntimeError(speed.error());
    }
    setOutput("mps", speed->meters_per_second);
    return BT::NodeStatus::SUCCESS;
  }
};

class PluginCheck : public BT::ConditionNode {
 public:
  PluginCheck(const std::string& name, const BT::NodeConfig& config)
      : BT::ConditionNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

}  // namespace

BT_REGISTER_NODES(factory) {
  factory.registerNodeType<PluginDrive>("PluginDrive");
  factory.registerNodeType<PluginCheck>("PluginCheck");
  // A plugin may bring trees of its own; `canopy validate` must not take
  // them for the file's.
  // CANOPY_PLUGIN_TREE=main: its document names it the main tree, which a
  // file naming none falls back on (06 §1).
  if (const char* tree = std::getenv("CANOPY_PLUGIN_TREE")) {
    const bool main = std::string(tree) == "main";
    factory.registerBehaviorTreeFromText(
        std::string("<root BTCPP_format=\"4\"") +
        (main ? " main_tree_to_execute=\"PluginTree\"" : "") +
        "><BehaviorTree ID=\"PluginTree\"><AlwaysSuccess/></BehaviorTree></root>");
  }
}
