// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Evaluation of the pre- and post-condition scripts of a node.
#include "node/inline_tick.h"
#include "node/node_extras.h"
#include "node/notify_transition.h"
#include "script/compiled_script.h"

namespace BT::detail {

namespace {
// Errors of a node's own condition scripts name that node (4.x let the
// parent's wrapper report the parent instead; see docs/compat.md).
// Called from a catch block. Out of line: the tick path keeps no registers
// for it.
[[noreturn]] __attribute__((noinline)) void rethrowNamingNode(const TreeNode& node) {
  try {
    throw;
  } catch (NodeExecutionError&) {
    throw;
  } catch (std::exception& err) {
    throw NodeExecutionError({node.name(), node.fullPath(), node.registrationName()},
                             err.what(), std::current_exception());
  }
}

template <typename Fn>
auto runScriptOf(TreeNode& node, Fn&& fn) {
  try {
    return fn();
  } catch (...) {
    rethrowNamingNode(node);
  }
}
}  // namespace

std::optional<NodeStatus> NodeScripts::checkPreConditions(TreeNode& node) {
  const NodeStatus decided = decideByPreConditions(node);
  if (decided == NodeStatus::IDLE) {
    return std::nullopt;
  }
  return decided;
}

__attribute__((always_inline)) inline NodeStatus NodeScripts::decideByPreConditions(TreeNode& node) {
  const NodeStatus status = node.status();
  const bool starting = status == NodeStatus::IDLE || status == NodeStatus::SKIPPED;
  if (!starting && status != NodeStatus::RUNNING) {
    return NodeStatus::IDLE;  // completed, not yet reset: nothing is evaluated
  }
  if (single_pre != nullptr) {
    // One compiled pre-condition: the loop below for one bit, unrolled.
    try {
      if (starting) {
        const bool value = single_pre->truth(env);
        switch (single_kind) {
          case PreCond::FAILURE_IF:
            return value ? NodeStatus::FAILURE : NodeStatus::IDLE;
          case PreCond::SUCCESS_IF:
            return value ? NodeStatus::SUCCESS : NodeStatus::IDLE;
          case PreCond::SKIP_IF:
            return value ? NodeStatus::SKIPPED : NodeStatus::IDLE;
          default:  // WHILE_TRUE
            return value ? NodeStatus::IDLE : NodeStatus::SKIPPED;
        }
      }
      if (single_kind == PreCond::WHILE_TRUE && !single_pre->truth(env)) {
        node.haltNode();  // finished work too, as 4.x's `_while` halted it
        return NodeStatus::SKIPPED;
      }
    } catch (...) {
      rethrowNamingNode(node);
    }
    return NodeStatus::IDLE;
  }
  if (pre_general) {
    return checkPreConditionsGeneral(node, starting).value_or(NodeStatus::IDLE);
  }
  // The factory's scripts: visit only the installed ones, call their
  // evaluators directly (same order and results as the general loop). No
  // lambda and no std::optional here: the tick path of a `_skipIf` node
  // returns in a register and keeps a small frame.
  try {
    for (unsigned bits = pre_installed; bits != 0; bits &= bits - 1) {
      const auto i = static_cast<size_t>(__builtin_ctz(bits));
      const auto kind = static_cast<PreCond>(i);
      if (starting) {
        const bool value = pre_evaluators[i]->truth(env);
        if (kind == PreCond::WHILE_TRUE ? !value : value) {
          return kind == PreCond::FAILURE_IF   ? NodeStatus::FAILURE
                 : kind == PreCond::SUCCESS_IF ? NodeStatus::SUCCESS
                                               : NodeStatus::SKIPPED;
        }
      } else if (kind == PreCond::WHILE_TRUE && !pre_evaluators[i]->truth(env)) {
        node.haltNode();  // finished work too, as 4.x's `_while` halted it
        return NodeStatus::SKIPPED;
      }
    }
  } catch (...) {
    rethrowNamingNode(node);
  }
  return NodeStatus::IDLE;
}

// Scripts installed or replaced through preConditionsScripts(): whatever
// the std::function holds. Out of line, so that the compiled path above
// keeps a small frame.
std::optional<NodeStatus> NodeScripts::checkPreConditionsGeneral(TreeNode& node, bool starting) {
  return runScriptOf(node, [&]() -> std::optional<NodeStatus> {
    for (size_t i = 0; i < pre.size(); i++) {
      const ScriptFunction& script = pre[i];
      if (!script) {
        continue;
      }
      const auto kind = static_cast<PreCond>(i);
      if (starting) {
        const bool value = script::truthOf(compiledPre(i), script, env);
        if (kind == PreCond::FAILURE_IF && value) {
          return NodeStatus::FAILURE;
        }
        if (kind == PreCond::SUCCESS_IF && value) {
          return NodeStatus::SUCCESS;
        }
        if (kind == PreCond::SKIP_IF && value) {
          return NodeStatus::SKIPPED;
        }
        if (kind == PreCond::WHILE_TRUE && !value) {
          return NodeStatus::SKIPPED;
        }
      } else if (kind == PreCond::WHILE_TRUE && !script::truthOf(compiledPre(i), script, env)) {
        node.haltNode();  // finished work too, as 4.x's `_while` halted it
        return NodeStatus::SKIPPED;
      }
    }
    return std::nullopt;
  });
}

void NodeScripts::runPostConditions(TreeNode& node, NodeStatus result) {
  runScriptOf(node, [&] {
    const size_t on_result = result == NodeStatus::SUCCESS ? size_t(PostCond::ON_SUCCESS)
                                                           : size_t(PostCond::ON_FAILURE);
    if (post[on_result]) {
      script::runForEffects(compiledPost(on_result), post[on_result], env);
    }
    constexpr size_t kAlways = size_t(PostCond::ALWAYS);
    if (post[kAlways]) {
      script::runForEffects(compiledPost(kAlways), post[kAlways], env);
    }
    return 0;
  });
}

void NodeScripts::runOnHalted(TreeNode& node) {
  if (const auto& on_halted = post[size_t(PostCond::ON_HALTED)]) {
    runScriptOf(node, [&] {
      script::runForEffects(compiledPost(size_t(PostCond::ON_HALTED)), on_halted, env);
      return 0;
    });
  }
}

}  // namespace BT::detail

namespace BT {

// Here rather than in tree_node.cpp so that the pre-conditions are inlined
// into it: a `_skipIf` on a leaf is then one call from its parent's loop
// (runWithScripts), or from executeTick().
inline __attribute__((always_inline)) NodeStatus detail::InlineTick::scriptedTick(
    TreeNode& node) {
  if (!node.scripts_) {
    return tickCaught(node);
  }
  detail::NodeScripts& scripts = *node.scripts_;
  NodeStatus result = scripts.decideByPreConditions(node);
  if (result == NodeStatus::IDLE) {
    result = tickCaught(node);
  }
  if (isStatusCompleted(result) && scripts.hasPostConditionsFor(result)) {
    scripts.runPostConditions(node, result);
  }
  return result;
}

NodeStatus TreeNode::tickWithScripts() { return detail::InlineTick::scriptedTick(*this); }

NodeStatus detail::InlineTick::runWithScripts(TreeNode& child) {
  if (child.scripts_ == nullptr) {
    __builtin_unreachable();  // kHasScripts, the parent's reason to call this, says so
  }
  const NodeStatus result = scriptedTick(child);
  // SUCCESS or FAILURE; the rest as on the plain inline path.
  if (static_cast<unsigned>(result) - 2u >= 2u) {
    return unusualResult(child, result);
  }
  // As executeTick() does: a script or the node's tick may have attached an
  // observer (subscribeToStatusChange) during this tick.
  if (child.flags_.load(std::memory_order_relaxed) & TreeNode::kObserved) {
    return storeObserved(child, result);
  }
  child.status_.store(result, std::memory_order_release);
  return result;
}

}  // namespace BT
