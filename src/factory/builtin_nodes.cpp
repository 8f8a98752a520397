// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "factory/builtin_nodes.h"

#include "behaviortree_cpp/bt_factory.h"

namespace BT::detail {

void registerBuiltinNodes(BehaviorTreeFactory& factory) {
  factory.registerNodeType<FallbackNode>("Fallback");
  factory.registerNodeType<FallbackNode>("AsyncFallback", true);
  factory.registerNodeType<SequenceNode>("Sequence");
  factory.registerNodeType<SequenceNode>("AsyncSequence", true);
  factory.registerNodeType<SequenceWithMemory>("SequenceWithMemory");
  factory.registerNodeType<ParallelNode>("Parallel");
  factory.registerNodeType<ParallelAllNode>("ParallelAll");
  factory.registerNodeType<ReactiveSequence>("ReactiveSequence");
  factory.registerNodeType<ReactiveFallback>("ReactiveFallback");
  factory.registerNodeType<IfThenElseNode>("IfThenElse");
  factory.registerNodeType<WhileDoElseNode>("WhileDoElse");
  factory.registerNodeType<TryCatchNode>("TryCatch");

  factory.registerNodeType<InverterNode>("Inverter");
  factory.registerNodeType<RetryNode>("RetryUntilSuccessful");
  factory.registerNodeType<KeepRunningUntilFailureNode>("KeepRunningUntilFailure");
  factory.registerNodeType<RepeatNode>("Repeat");
  factory.registerNodeType<TimeoutNode<>>("Timeout");
  factory.registerNodeType<DelayNode>("Delay");
  factory.registerNodeType<RunOnceNode>("RunOnce");
  factory.registerNodeType<ForceSuccessNode>("ForceSuccess");
  factory.registerNodeType<ForceFailureNode>("ForceFailure");
  factory.registerNodeType<PreconditionNode>("Precondition");

  factory.registerNodeType<AlwaysSuccessNode>("AlwaysSuccess");
  factory.registerNodeType<AlwaysFailureNode>("AlwaysFailure");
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
