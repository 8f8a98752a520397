// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Leaf node types the benchmark trees are made of, written the way a 4.x
// user writes them (public API only):
//   Noop          SyncActionNode, SUCCESS
//   IsOk / IsNotOk ConditionNode, SUCCESS / FAILURE
//   KeepRunning   StatefulActionNode that never finishes
//   IncrementInt  getInput<int>("in"), setOutput<int>("out", in + 1)
//   ReadString    getInput<std::string>("in")
//   ReadDouble    getInput<double>("in") (a literal or an entry)
#pragma once

namespace BT {
class BehaviorTreeFactory;
}

namespace canopy_bench {

/// Registers the node types above under those IDs. Throws BT::BehaviorTreeException
/// if an ID is already registered (call once per factory). Not thread-safe.
void registerBenchNodes(BT::BehaviorTreeFactory& factory);

/// Values read by the leaves end up here, so the reads cannot be optimised away.
long benchSink();

}  // namespace canopy_bench
