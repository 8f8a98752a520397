// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A generated "realistic" tree of a chosen size: nested sequences of small
// modules mixing the built-in controls and decorators, SubTrees with port
// remapping and with _autoremap, typed ports (entries and literals), Script,
// ScriptCondition and _skipIf. Every tick succeeds (synchronously) and visits most nodes,
// so the tree is usable both for creation and for steady-state ticking.
#pragma once

#include <string>

namespace BT {
class Blackboard;
}

namespace canopy_bench {

/// XML text of a mixed tree with exactly `node_count` instantiated nodes
/// (SubTree nodes and their contents included), node_count >= 1. The same
/// count always gives the same text. Needs the nodes of registerBenchNodes().
std::string mixedTreeXml(int node_count);

/// Fills the entries the mixed tree reads: call on its root blackboard
/// before the first tick (or before creation).
void seedMixedTree(BT::Blackboard& blackboard);

}  // namespace canopy_bench
