// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A shared library that forgot BT_PLUGIN_EXPORT: its registration function
// is static, so the library has no BT_RegisterNodesFromPlugin symbol.
#include "behaviortree_cpp/bt_factory.h"

BT_REGISTER_NODES(factory) { factory.registerSimpleAction("Never", [](BT::TreeNode&) {
  return BT::NodeStatus::SUCCESS;
}); }

// Keeps the static function referenced (no unused-function warning).
void (*canopy_keep_registration)(BT::BehaviorTreeFactory&) = &BT_RegisterNodesFromPlugin;
