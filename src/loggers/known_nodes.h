// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Whether a logger's table of its tree's nodes covers every node a batch of
// that tree can hold. A batch (node/transition_batch.h) holds the changes of
// the nodes of one tree context whose observers all batch; a logger checks
// each change against its table, because another batching observer may
// watch a node the logger does not know (one given the context by hand, or
// added to the tree after the logger). When the logger indexed every member
// of the context (TreeContext::members) and no node has joined it since
// (TreeContext::joins), that check cannot fail, and the logger skips it:
// about 5 instructions per change, a third of FileLogger2's work on the
// tick thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "behaviortree_cpp/bt_factory.h"
#include "node/tree_context.h"

namespace BT::detail {

// indexed() and settle() read the tree's and the nodes' contexts, which
// Tree::setClock replaces on the tick thread under the link lock: call them
// under a detail::LinkScope (node/observer_list.h) held until the logger is
// subscribed, so that what they saw is what the subscription sees.
class KnownNodes {
 public:
  /// Adds a node the logger indexed (call once per distinct node).
  void indexed(const Tree& tree, const TreeNode& node) noexcept {
    if (tree.context() && node.treeContext() == tree.context()) {
      members_indexed_++;
    }
  }
  /// Two nodes had one UID: the table cannot tell them apart.
  void sharedUID() noexcept { unique_uids_ = false; }

  /// Called once every node of `tree` was indexed.
  void settle(const Tree& tree) {
    if (const auto& context = tree.context()) {
      context_ = context.get();
      alive_ = context;
      joins_ = context->joins.load(std::memory_order_relaxed);
      complete_ = unique_uids_ &&
                  members_indexed_ == context->members.load(std::memory_order_relaxed);
    }
  }

  /// Every change of the batch read with `stamps` is of an indexed node.
  /// A batch names its context by address: the weak_ptr tells that the
  /// address is still that context's (a batch of a context made at the same
  /// address after it was freed, by Tree::setClock, is not taken for it).
  bool coverBatch(const TransitionStamps& stamps) const noexcept {
    return complete_ && stamps.context == context_ && !alive_.expired() &&
           context_->joins.load(std::memory_order_relaxed) == joins_;
  }

 private:
  TreeContext* context_ = nullptr;
  std::weak_ptr<TreeContext> alive_;
  uint64_t joins_ = 0;
  size_t members_indexed_ = 0;
  bool unique_uids_ = true;
  bool complete_ = false;
};

}  // namespace BT::detail
