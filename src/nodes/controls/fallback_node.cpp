// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/fallback_node.h"

#include "nodes/controls/sequence_loop.h"

namespace BT {

FallbackNode::FallbackNode(const std::string& name, bool make_asynch)
    : ControlNode(name, {}), asynch_(make_asynch) {
  setRegistrationID(make_asynch ? "AsyncFallback" : "Fallback");
}

FallbackNode::FallbackNode(const std::string& name, const NodeConfig& config,
                           detail::FactoryBuilt, bool make_asynch)
    : ControlNode(name, config), asynch_(make_asynch) {
  setRegistrationID(make_asynch ? "AsyncFallback" : "Fallback");
}

void FallbackNode::halt() {
  current_child_idx_ = 0;
  skipped_count_ = 0;
  ControlNode::halt();
}

NodeStatus FallbackNode::tick() {
  return detail::tickSequenceOrFallback<NodeStatus::FAILURE>(*this, current_child_idx_,
                                                             skipped_count_, asynch_);
}

}  // namespace BT
