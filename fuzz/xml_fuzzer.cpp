// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Fuzz target for XML loading and tree creation: any document must be
// rejected with an exception or give a tree; a tree is ticked a few times
// with tickExactlyOnce (bounded) and destroyed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "behaviortree_cpp/bt_factory.h"

namespace {
class Leaf : public BT::SyncActionNode {
 public:
  Leaf(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("in"), BT::OutputPort<int>("out"),
            BT::InputPort<std::string>("text")};
  }
  BT::NodeStatus tick() override {
    int value = 0;
    if (getInput("in", value)) {
      static_cast<void>(setOutput("out", value + 1));
    }
    return BT::NodeStatus::SUCCESS;
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("include") != std::string::npos) {
    return 0;  // an <include> could name /dev/stdin or any file: not the parser's input
  }
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Leaf>("Leaf");
  try {
    BT::Tree tree = factory.createTreeFromText(text);
    for (int i = 0; i < 3; i++) {
      tree.tickExactlyOnce();
    }
  } catch (const std::exception&) {
    // invalid documents and run-time errors are expected
  }
  return 0;
}
