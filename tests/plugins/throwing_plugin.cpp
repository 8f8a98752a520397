// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A plugin whose code throws something that is not a std::exception, so the
// tools' tests can check they report it instead of terminating. With
// CANOPY_THROW_AT=registration its registration throws; otherwise it registers
// ThrowsWhenCreated, whose constructor throws.
#include <cstdlib>
#include <cstring>
#include <string>

#include "behaviortree_cpp/bt_factory.h"

namespace {

class ThrowsWhenCreated : public BT::SyncActionNode {
 public:
  ThrowsWhenCreated(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {
    throw 42;
  }
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

}  // namespace

BT_REGISTER_NODES(factory) {
  factory.registerNodeType<ThrowsWhenCreated>("ThrowsWhenCreated");
  const char* at = std::getenv("CANOPY_THROW_AT");
  if (at != nullptr && std::strcmp(at, "registration") == 0) {
    throw 42;
  }
}
