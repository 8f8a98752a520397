// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What BehaviorTreeFactory::instantiateTreeNode does after a node's builder
// returned, for the tree builder too: it finds each node type's builder once
// per tree and calls it directly, instead of looking the ID up per node.
#pragma once

#include <memory>
#include <string>

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

/// Registration ID, the factory's enum table, the tick path and the
/// pre/post-condition scripts of a node its builder just made, the scripts
/// from `conditions`: the config given to the builder (a builder need not
/// pass it on to the node), or the node's own when the node took it over.
/// Throws RuntimeError when the builder returned no node.
void finishInstantiation(const std::unique_ptr<TreeNode>& node, const std::string& ID,
                         const std::shared_ptr<ScriptingEnumsRegistry>& enums,
                         const NodeConfig& conditions);

}  // namespace BT::detail
