// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Lets the tree builder hand its NodeConfig over to a built-in node instead
// of having the node copy it.
//
// The 4.x constructor signature passes the config by const reference, so a
// node copies it: three hash maps, two std::maps and their strings, the
// largest single cost of creating a node. A user's constructor may read
// its `config` parameter after the base constructor has run, so for user
// nodes the copy stays. The built-in nodes' constructors are ours and read
// only this->config() after the base constructor; for them the builder
// opens a HandOff around the call and TreeNode's constructor moves from the
// builder's config, which is not used again. (The builder's error
// locations view a path of its own, so an error thrown later from the
// node's constructor still names the node.)
#pragma once

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

// The one config the next TreeNode constructor on this thread may take
// over (nullptr: none). Plain data, initial-exec: one fs-relative load.
extern __thread const NodeConfig* t_adoptable_config __attribute__((tls_model("initial-exec")));

class ConfigHandOff {
 public:
  explicit ConfigHandOff(const NodeConfig& config) { t_adoptable_config = &config; }
  ~ConfigHandOff() { t_adoptable_config = nullptr; }
  /// Whether a node's constructor took the config (it is then moved from).
  bool taken() const noexcept { return t_adoptable_config == nullptr; }
  ConfigHandOff(const ConfigHandOff&) = delete;
  ConfigHandOff& operator=(const ConfigHandOff&) = delete;
};

// What TreeNode's constructor stores of `config`: all of it moved when it
// is the one handed over (taken at most once), a copy otherwise.
NodeConfig adoptOrCopy(const NodeConfig& config);

}  // namespace BT::detail
