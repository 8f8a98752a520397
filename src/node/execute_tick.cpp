// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The tick algorithm of spec 02 §3, and the three executeTick overrides of
// the base classes, in one file so that the common path is inlined into
// each of them: on the fast path (no scripts, no hooks) a node tick is a
// flags load, the virtual tick() and one status store.
#include <exception>

#include "behaviortree_cpp/action_node.h"
#include "behaviortree_cpp/control_node.h"
#include "behaviortree_cpp/decorator_node.h"
#include "behaviortree_cpp/decorators/force_failure_node.h"
#include "behaviortree_cpp/decorators/force_success_node.h"
#include "behaviortree_cpp/decorators/inverter_node.h"
#include "behaviortree_cpp/decorators/keep_running_until_failure_node.h"
#include "behaviortree_cpp/decorators/repeat_node.h"
#include "behaviortree_cpp/decorators/retry_node.h"
#include "behaviortree_cpp/decorators/subtree_node.h"

#include <cstdint>
#include <cstring>

#include "node/inline_tick.h"
#include "node/notify_transition.h"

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

// Whether `node`'s executeTick() is SyncActionNode's (defined below).
bool hasSyncActionTick(const TreeNode& node);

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
  } else if ((flags & kHasCallbacks) == 0) {
    result = tickWithScripts();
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
        detail::InlineTick::hasRunningChild(*this)) {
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

//---------------------------------------------------------------- inline ticks

[[noreturn]] void detail::InlineTick::rethrowTickError(const TreeNode& node) {
  rethrowWrapped(node);
}

NodeStatus detail::InlineTick::runObserved(TreeNode& child) {
  const NodeStatus result = tickCaught(child);
  if (static_cast<unsigned>(result) - 2u >= 2u) {
    return unusualResult(child, result);
  }
  return storeObserved(child, result);
}

NodeStatus detail::InlineTick::unusualResult(TreeNode& child, NodeStatus result) {
  // The tail of tickAndStore() (and of the executeTick override) for the
  // results the inline path leaves out; the node has no hooks, or it would
  // not be here.
  if (result == NodeStatus::RUNNING) {
    if (child.flags_.load(std::memory_order_relaxed) & TreeNode::kObserved) {
      storeObserved(child, result);
    } else {
      child.status_.store(result, std::memory_order_release);
    }
    // A node on the inline path has TreeNode's, SyncActionNode's or (the
    // built-in decorators that reset their child) DecoratorNode's
    // executeTick(), and classify() put it there by comparing that vtable
    // slot: only SyncActionNode's means a SyncActionNode. (A dynamic_cast on
    // every RUNNING tick cost more than the rest of the tick.)
    if (hasSyncActionTick(child)) {
      throw LogicError("SyncActionNode MUST never return RUNNING (node '", child.fullPath(),
                       "')");
    }
  } else if (result == NodeStatus::IDLE) {
    child.throwSetIdle();
  } else {  // SKIPPED
    if (child.status_.load(std::memory_order_relaxed) == NodeStatus::RUNNING &&
        hasRunningChild(child)) {
      child.halt();
    }
    child.resetStatus();
  }
  return result;
}

namespace {
// The three executeTick() algorithms a parent may run inline are recognised
// by the address in the node's vtable: an object whose dynamic type does not
// override executeTick() has exactly our function there. (Itanium C++ ABI,
// used by GCC and Clang: a pointer to a virtual member function holds 1 +
// the byte offset of its vtable slot.) A mismatch, e.g. a user override or
// a thunk for a secondary base, only means the ordinary virtual call.
size_t executeTickSlot() {
  NodeStatus (TreeNode::*member)() = &TreeNode::executeTick;
  struct Representation {
    uintptr_t pointer;
    ptrdiff_t adjustment;
  } representation{};
  static_assert(sizeof(member) == sizeof(representation), "Itanium ABI expected");
  std::memcpy(&representation, &member, sizeof(member));
  return (representation.pointer - 1) / sizeof(void*);
}

const void* executeTickOf(const TreeNode& node) {
  static const size_t slot = executeTickSlot();
  const void* const* vtable = nullptr;
  std::memcpy(&vtable, static_cast<const void*>(&node), sizeof(vtable));
  return vtable[slot];
}

class TreeNodeProbe final : public TreeNode {
 public:
  TreeNodeProbe() : TreeNode("probe", {}) {}
  NodeType type() const override { return NodeType::ACTION; }

 private:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
  void halt() override {}
};

class SyncActionProbe final : public SyncActionNode {
 public:
  SyncActionProbe() : SyncActionNode("probe", {}) {}

 private:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

class DecoratorProbe final : public DecoratorNode {
 public:
  DecoratorProbe() : DecoratorNode("probe", {}) {}

 private:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

struct KnownExecuteTicks {
  const void* tree_node;
  const void* sync_action;
  const void* decorator;
};

const KnownExecuteTicks& knownExecuteTicks() {
  static const KnownExecuteTicks known = [] {
    const TreeNodeProbe tree_node;
    const SyncActionProbe sync_action;
    const DecoratorProbe decorator;
    return KnownExecuteTicks{executeTickOf(tree_node), executeTickOf(sync_action),
                             executeTickOf(decorator)};
  }();
  return known;
}

bool hasSyncActionTick(const TreeNode& node) {
  return executeTickOf(node) == knownExecuteTicks().sync_action;
}
}  // namespace

detail::InlineTick::Family detail::InlineTick::familyOf(const TreeNode& node) {
  uint8_t flags = node.flags_.load(std::memory_order_relaxed);
  if ((flags & TreeNode::kKindKnown) == 0) {
    // ControlNode's and DecoratorNode's constructors set it; a node without
    // it is neither, unless it was built in an unusual way: checked once.
    uint8_t kind = TreeNode::kKindKnown;
    if (dynamic_cast<const ControlNode*>(&node) != nullptr) {
      kind |= TreeNode::kIsControl;
    } else if (dynamic_cast<const DecoratorNode*>(&node) != nullptr) {
      kind |= TreeNode::kIsDecorator;
    }
    flags = const_cast<TreeNode&>(node).flags_.fetch_or(kind) | kind;
  }
  if (flags & TreeNode::kIsControl) {
    return Family::CONTROL;
  }
  return (flags & TreeNode::kIsDecorator) ? Family::DECORATOR : Family::OTHER;
}

bool detail::InlineTick::hasRunningChild(const TreeNode& node) {
  const Family family = familyOf(node);
  if (family == Family::CONTROL) {
    for (const TreeNode* child : static_cast<const ControlNode&>(node).children()) {
      if (child->status() == NodeStatus::RUNNING) {
        return true;
      }
    }
    return false;
  }
  if (family == Family::DECORATOR) {
    const TreeNode* child = static_cast<const DecoratorNode&>(node).child();
    return child != nullptr && child->status() == NodeStatus::RUNNING;
  }
  return false;
}

void detail::InlineTick::resetChildrenFromHalt(TreeNode* const* first, TreeNode* const* last) {
  std::exception_ptr first_error;
  for (TreeNode* const* it = first; it != last; ++it) {
    TreeNode& child = **it;
    try {
      if (child.status_.load(std::memory_order_relaxed) == NodeStatus::RUNNING) {
        child.haltFromParent();  // sets the child IDLE also when its halt throws
      }
      child.resetStatus();
    } catch (...) {
      if (!first_error) {
        first_error = std::current_exception();
      }
    }
  }
  if (first_error) {
    std::rethrow_exception(first_error);
  }
}

void detail::InlineTick::classify(TreeNode& node) {
  const KnownExecuteTicks& known = knownExecuteTicks();
  const void* execute_tick = executeTickOf(node);
  if (execute_tick == known.tree_node || execute_tick == known.sync_action) {
    node.flags_.fetch_and(static_cast<uint8_t>(~TreeNode::kVirtualTick));
  } else if (execute_tick == known.decorator) {
    // These reset a completed child themselves (src/nodes/decorators): the
    // safety net of DecoratorNode::executeTick is not needed.
    // These classes are this library's: their type_info objects are unique,
    // so comparing addresses is exact (operator== may compare the names).
    const std::type_info* type = &typeid(node);
    const bool resets_child =
        type == &typeid(InverterNode) || type == &typeid(ForceSuccessNode) ||
        type == &typeid(ForceFailureNode) || type == &typeid(SubTreeNode) ||
        type == &typeid(RepeatNode) || type == &typeid(RetryNode) ||
        type == &typeid(KeepRunningUntilFailureNode);
    // The others keep the virtual call: DecoratorNode::executeTick resets
    // their completed child.
    if (resets_child) {
      node.flags_.fetch_and(static_cast<uint8_t>(~TreeNode::kVirtualTick));
    }
  }
}

}  // namespace BT
