// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Lets a node the tree builder creates keep its config's fields instead of
// a copy of the builder's NodeConfig.
//
// The 4.x constructor passes the config by const reference and config()
// returns a reference, so every node would hold a NodeConfig: 344 bytes of
// maps, strings and shared pointers, plus the maps' entries, about half of
// what a node costs. Most nodes never call config(). While the builder
// creates a node it marks its config as "being built" (BuildingNode); the
// first TreeNode constructed from that very object claims it and keeps the
// manifest, the uid, the path and a pointer to the blackboard and enum table
// of its (sub)tree, which the tree's arena keeps once for all; its port
// slots (made next, by resolvePorts) keep the ports' texts in the tree's
// arena. config() then makes the NodeConfig of those fields on its first
// call (TreeNode::makeConfig). Until the builder is done with the node, that
// is from inside its constructor too, the builder's config is the source.
//
// The builder marks only configs that the slots describe whole: a node with
// pre/post conditions or other attributes gets a copy, as before.
#pragma once

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

struct BuildingState {
  const NodeConfig* config = nullptr;  // the builder's config of the node being built
  // Its blackboard and enum table, in the tree's arena.
  SharedConfigFields* shared = nullptr;
  const TreeNode* node = nullptr;  // the node that claimed it
};

// Plain data, initial-exec: one fs-relative load.
extern __thread BuildingState t_building __attribute__((tls_model("initial-exec")));

/// Marks `config` as the one of the node being built for its lifetime;
/// nests (a node's constructor may build another tree).
class BuildingNode {
 public:
  /// `shared` holds config's blackboard and enum table.
  BuildingNode(const NodeConfig& config, SharedConfigFields& shared)
      : saved_(t_building) {
    t_building = BuildingState{&config, &shared, nullptr};
  }
  ~BuildingNode() { t_building = saved_; }
  BuildingNode(const BuildingNode&) = delete;
  BuildingNode& operator=(const BuildingNode&) = delete;

 private:
  BuildingState saved_;
};

/// The builder's config while `node` is being built from it, else nullptr.
inline const NodeConfig* buildingConfigOf(const TreeNode* node) noexcept {
  return t_building.node == node ? t_building.config : nullptr;
}

/// Read access to a node's config fields for the built-in nodes, which
/// must not make a NodeConfig to find their blackboard.
struct NodeConfigAccess {
  static const Blackboard::Ptr& blackboard(const TreeNode& node) noexcept {
    return node.configBlackboard();
  }
  static const std::shared_ptr<ScriptingEnumsRegistry>& enums(
      const TreeNode& node) noexcept {
    return node.configEnums();
  }
  /// Both, with one look at whether config() made a NodeConfig (a
  /// script's tick asks for them every time).
  struct Environment {
    const Blackboard::Ptr& blackboard;
    const std::shared_ptr<ScriptingEnumsRegistry>& enums;
  };
  static Environment environment(const TreeNode& node) noexcept {
    const NodeConfig* made = node.config_.load(std::memory_order_acquire);
    return made != nullptr ? Environment{made->blackboard, made->enums}
                           : Environment{node.shared_->blackboard, node.shared_->enums};
  }
  /// Whether config() has made the node's NodeConfig.
  static bool madeConfig(const TreeNode& node) noexcept {
    return node.config_.load(std::memory_order_acquire) != nullptr;
  }
  static bool portText(const TreeNode& node, StringView key, bool input,
                       StringView& text) {
    return node.portText(key, input, text);
  }
  /// The node that claimed the builder's config, if it is not `built`
  /// (the builder calls this before closing the BuildingNode scope).
  static void settleClaim(const TreeNode* built) {
    if (t_building.node != nullptr && t_building.node != built) {
      const_cast<TreeNode*>(t_building.node)->keepWholeBuildingConfig();
    }
  }
};

}  // namespace BT::detail
