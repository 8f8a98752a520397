// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The tick algorithm of spec 02 §3, and the three executeTick overrides of
// the base classes, in one file so that the common path is inlined into
// each of them: on the fast path (no scripts, no hooks) a node tick is a
// flags load, the virtual tick() and one status store.
#include "behaviortree_cpp/action_node.h"
#include "behaviortree_cpp/control_node.h"
#include "behaviortree_cpp/decorator_node.h"

namespace BT {

namespace {
// Called from a catch block: wraps the exception in flight into a
// NodeExecutionError naming `node`, unless a descendant already did. Kept
// out of line so that the tick path saves no extra registers for it.
[[noreturn]] __attribute__((noinline)) void rethrowWrapped(const TreeNode& node) {
  try {
    throw;
  } catch (NodeExecutionError&) {
    throw;
  } catch (std::exception& err) {
    throw NodeExecutionError({node.name(), node.fullPath(), node.registrationName()},
                             err.what(), std::current_exception());
  }
}

// Rare path (a SKIPPED result): does the node still run a child?
__attribute__((noinline)) bool hasRunningChild(const TreeNode& node) {
  if (const auto* control = dynamic_cast<const ControlNode*>(&node)) {
    for (const TreeNode* child : control->children()) {
      if (child->status() == NodeStatus::RUNNING) {
        return true;
      }
    }
    return false;
  }
  if (const auto* decorator = dynamic_cast<const DecoratorNode*>(&node)) {
    return decorator->child() != nullptr &&
           decorator->child()->status() == NodeStatus::RUNNING;
  }
  return false;
}
}  // namespace

NodeStatus TreeNode::tickAndWrap() {
  try {
    return tick();
  } catch (...) {
    rethrowWrapped(*this);
  }
}

inline __attribute__((always_inline)) NodeStatus TreeNode::tickAndStore(uint8_t flags) {
  NodeStatus result;
  if ((flags & (kHasScripts | kHasCallbacks)) == 0) {
    try {
      result = tick();
    } catch (...) {
      rethrowWrapped(*this);
    }
  } else {
    result = tickWithHooks();
  }
  // One comparison for the common results RUNNING, SUCCESS and FAILURE.
  if (static_cast<unsigned>(result) - 1u >= 3u) {
    if (result == NodeStatus::IDLE) {
      throwSetIdle();
    }
    // SKIPPED: a skipped node is left IDLE. Control nodes set RUNNING at
    // the start of their tick, and 4.x left them RUNNING after all children
    // were skipped, to be halted later by the parent (running `_onHalted`
    // for a node that did nothing). Its memory (e.g. Repeat's count) is
    // kept; only a child still RUNNING makes it halt(), without `_onHalted`.
    // See docs/compat.md.
    if (status_.load(std::memory_order_relaxed) == NodeStatus::RUNNING &&
        hasRunningChild(*this)) {
      halt();
    }
    resetStatus();
    return result;
  }
  if ((flags_.load(std::memory_order_relaxed) & kObserved) == 0) {
    status_.store(result, std::memory_order_release);
    return result;
  }
  const NodeStatus current = status_.load(std::memory_order_relaxed);
  if (current != result) {
    status_.store(result, std::memory_order_release);
    notifyStatusChange(current, result);
  }
  return result;
}

NodeStatus TreeNode::executeTick() { return tickAndStore(flags_.load(std::memory_order_relaxed)); }

NodeStatus SyncActionNode::executeTick() {
  const NodeStatus status = tickAndStore(flags_.load(std::memory_order_relaxed));
  if (status == NodeStatus::RUNNING) {
    throw LogicError("SyncActionNode MUST never return RUNNING (node '", fullPath(), "')");
  }
  return status;
}

NodeStatus DecoratorNode::executeTick() {
  const NodeStatus status = tickAndStore(flags_.load(std::memory_order_relaxed));
  // A completed child is always left IDLE, even by decorators that forget it.
  if (child_node_ != nullptr && isStatusCompleted(child_node_->status())) {
    child_node_->resetStatus();
  }
  return status;
}

}  // namespace BT
