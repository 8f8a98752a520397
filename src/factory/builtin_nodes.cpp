// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "factory/builtin_nodes.h"

#include "behaviortree_cpp/bt_factory.h"

namespace BT::detail {

namespace {
// A built-in that 4.x builds from a name only: registered with the builder
// of its FactoryBuilt constructor, so that it receives its config, and with
// the manifest registerNodeType<T>(ID) gives it (no ports).
template <typename T, typename... Args>
void registerWithConfig(BehaviorTreeFactory& factory, const std::string& ID, Args... args) {
  factory.registerBuilder(CreateManifest<T>(ID),
                          [=](const std::string& name, const NodeConfig& config) {
                            return std::make_unique<T>(name, config, FactoryBuilt(), args...);
                          });
}
}  // namespace

void registerBuiltinNodes(BehaviorTreeFactory& factory) {
  registerWithConfig<FallbackNode>(factory, "Fallback");
  registerWithConfig<FallbackNode>(factory, "AsyncFallback", true);
  registerWithConfig<SequenceNode>(factory, "Sequence");
  registerWithConfig<SequenceNode>(factory, "AsyncSequence", true);
  registerWithConfig<SequenceWithMemory>(factory, "SequenceWithMemory");
  factory.registerNodeType<ParallelNode>("Parallel");
  factory.registerNodeType<ParallelAllNode>("ParallelAll");
  registerWithConfig<ReactiveSequence>(factory, "ReactiveSequence");
  registerWithConfig<ReactiveFallback>(factory, "ReactiveFallback");
  registerWithConfig<IfThenElseNode>(factory, "IfThenElse");
  registerWithConfig<WhileDoElseNode>(factory, "WhileDoElse");
  factory.registerNodeType<TryCatchNode>("TryCatch");

  registerWithConfig<InverterNode>(factory, "Inverter");
  factory.registerNodeType<RetryNode>("RetryUntilSuccessful");
  registerWithConfig<KeepRunningUntilFailureNode>(factory, "KeepRunningUntilFailure");
  factory.registerNodeType<RepeatNode>("Repeat");
  factory.registerNodeType<TimeoutNode>("Timeout");
  factory.registerNodeType<DelayNode>("Delay");
  factory.registerNodeType<RunOnceNode>("RunOnce");
  registerWithConfig<ForceSuccessNode>(factory, "ForceSuccess");
  registerWithConfig<ForceFailureNode>(factory, "ForceFailure");
  factory.registerNodeType<PreconditionNode>("Precondition");

  registerWithConfig<AlwaysSuccessNode>(factory, "AlwaysSuccess");
  registerWithConfig<AlwaysFailureNode>(factory, "AlwaysFailure");
  factory.registerNodeType<ScriptNode>("Script");
  factory.registerNodeType<ScriptCondition>("ScriptCondition");
  factory.registerNodeType<SetBlackboardNode>("SetBlackboard");
  factory.registerNodeType<SleepNode>("Sleep");
  factory.registerNodeType<UnsetBlackboardNode>("UnsetBlackboard");

  factory.registerNodeType<SubTreeNode>("SubTree");

  factory.registerNodeType<SwitchNode<2>>("Switch2");
  factory.registerNodeType<SwitchNode<3>>("Switch3");
  factory.registerNodeType<SwitchNode<4>>("Switch4");
  factory.registerNodeType<SwitchNode<5>>("Switch5");
  factory.registerNodeType<SwitchNode<6>>("Switch6");

  factory.registerNodeType<LoopNode<int>>("LoopInt");
  factory.registerNodeType<LoopNode<bool>>("LoopBool");
  factory.registerNodeType<LoopNode<double>>("LoopDouble");
  factory.registerNodeType<LoopNode<std::string>>("LoopString");

  factory.registerNodeType<EntryUpdatedAction>("WasEntryUpdated");
  factory.registerNodeType<EntryUpdatedDecorator>("SkipUnlessUpdated", NodeStatus::SKIPPED);
  factory.registerNodeType<EntryUpdatedDecorator>("WaitValueUpdate", NodeStatus::RUNNING);
}

}  // namespace BT::detail
