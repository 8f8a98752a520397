// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "common/bench_nodes.h"

#include <behaviortree_cpp/bt_factory.h>

#include <string>

namespace canopy_bench {

namespace {
volatile long g_sink = 0;

// A failed port access is a broken benchmark, not a result: stop loudly.
template <typename T>
T valueOrThrow(BT::Expected<T> value, const BT::TreeNode& node) {
  if (!value) {
    throw BT::RuntimeError(node.fullPath(), ": ", value.error());
  }
  return std::move(value.value());
}

class Noop final : public BT::SyncActionNode {
 public:
  using BT::SyncActionNode::SyncActionNode;
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class IsOk final : public BT::ConditionNode {
 public:
  using BT::ConditionNode::ConditionNode;
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class IsNotOk final : public BT::ConditionNode {
 public:
  using BT::ConditionNode::ConditionNode;
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::FAILURE; }
};

class KeepRunning final : public BT::StatefulActionNode {
 public:
  using BT::StatefulActionNode::StatefulActionNode;
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus onStart() override { return BT::NodeStatus::RUNNING; }
  BT::NodeStatus onRunning() override { return BT::NodeStatus::RUNNING; }
  void onHalted() override {}
};

class IncrementInt final : public BT::SyncActionNode {
 public:
  using BT::SyncActionNode::SyncActionNode;
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("in"), BT::OutputPort<int>("out")};
  }
  BT::NodeStatus tick() override {
    const int in = valueOrThrow(getInput<int>("in"), *this);
    auto written = setOutput("out", in + 1);
    if (!written) {
      throw BT::RuntimeError(fullPath(), ": ", written.error());
    }
    return BT::NodeStatus::SUCCESS;
  }
};

class ReadString final : public BT::SyncActionNode {
 public:
  using BT::SyncActionNode::SyncActionNode;
  static BT::PortsList providedPorts() { return {BT::InputPort<std::string>("in")}; }
  BT::NodeStatus tick() override {
    g_sink = g_sink +
             static_cast<long>(valueOrThrow(getInput<std::string>("in"), *this).size());
    return BT::NodeStatus::SUCCESS;
  }
};

class ReadDouble final : public BT::SyncActionNode {
 public:
  using BT::SyncActionNode::SyncActionNode;
  static BT::PortsList providedPorts() { return {BT::InputPort<double>("in")}; }
  BT::NodeStatus tick() override {
    g_sink = g_sink + static_cast<long>(valueOrThrow(getInput<double>("in"), *this));
    return BT::NodeStatus::SUCCESS;
  }
};
}  // namespace

void registerBenchNodes(BT::BehaviorTreeFactory& factory) {
  factory.registerNodeType<Noop>("Noop");
  factory.registerNodeType<IsOk>("IsOk");
  factory.registerNodeType<IsNotOk>("IsNotOk");
  factory.registerNodeType<KeepRunning>("KeepRunning");
  factory.registerNodeType<IncrementInt>("IncrementInt");
  factory.registerNodeType<ReadString>("ReadString");
  factory.registerNodeType<ReadDouble>("ReadDouble");
}

long benchSink() { return g_sink; }

}  // namespace canopy_bench
