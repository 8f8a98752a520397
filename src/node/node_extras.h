// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The parts of a node that most nodes do not have, allocated only when used:
// tick callbacks (Groot2 hooks, monitors) and pre/post condition scripts.
// A node without them keeps two null pointers and the fast tick path.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

#include "behaviortree_cpp/tree_node.h"

namespace BT::script {
class CompiledScript;
class Evaluator;
}

namespace BT::detail {

struct TickCallbacks {
  TreeNode::PreTickCallback pre_tick;
  TreeNode::PostTickCallback post_tick;
  TreeNode::TickMonitorCallback monitor;
};

/// Callbacks are replaced as a whole (copy on write), so a tick takes a
/// consistent snapshot with one shared_ptr copy under the mutex.
struct NodeHooks {
  std::mutex mutex;
  std::shared_ptr<const TickCallbacks> callbacks = std::make_shared<TickCallbacks>();
  // The 4.x status-change subscribers (subscribeToStatusChange): here, not
  // in every node, since few nodes have any.
  TreeNode::StatusChangeSignal signal;
};

/// A node's callbacks tested, and replaced only where a test says so, under
/// the callbacks' lock: an owner that removes its callback tests that the
/// slot still holds it, so a callback someone else set since is kept.
struct TickCallbacksAccess {
  /// Whether `test(callbacks)` holds; false for a node that has none.
  template <typename Test>
  static bool holds(const TreeNode& node, Test&& test) {
    NodeHooks* hooks = node.hooks_.load(std::memory_order_acquire);
    if (hooks == nullptr) {
      return false;
    }
    std::lock_guard<std::mutex> lock(hooks->mutex);
    return test(*hooks->callbacks);
  }
  /// Applies `change` to a copy of the callbacks if `test` holds for them.
  template <typename Test, typename Change>
  static void updateIf(TreeNode& node, Test&& test, Change&& change) {
    NodeHooks* hooks = node.hooks_.load(std::memory_order_acquire);
    if (hooks == nullptr) {
      return;
    }
    std::shared_ptr<const TickCallbacks> replaced;  // freed after the unlock
    std::lock_guard<std::mutex> lock(hooks->mutex);
    if (!test(*hooks->callbacks)) {
      return;
    }
    auto updated = std::make_shared<TickCallbacks>(*hooks->callbacks);
    change(*updated);
    replaced = std::exchange(hooks->callbacks, std::move(updated));
  }
};

/// Serialises the creation of every node's hooks (rare: once per node).
std::mutex& hooksCreationMutex();

/// The node's hooks, made by the first caller (any thread).
inline NodeHooks& ensureHooks(std::atomic<NodeHooks*>& hooks,
                              std::mutex& creation_mutex) {
  NodeHooks* current = hooks.load(std::memory_order_acquire);
  if (current == nullptr) {
    std::lock_guard<std::mutex> lock(creation_mutex);
    current = hooks.load(std::memory_order_acquire);
    if (current == nullptr) {
      current = new NodeHooks;
      hooks.store(current, std::memory_order_release);
    }
  }
  return *current;
}

template <typename Change>
void updateCallbacks(std::atomic<NodeHooks*>& hooks, std::mutex& creation_mutex,
                     Change&& change) {
  NodeHooks* current = &ensureHooks(hooks, creation_mutex);
  std::lock_guard<std::mutex> lock(current->mutex);
  auto updated = std::make_shared<TickCallbacks>(*current->callbacks);
  change(*updated);
  current->callbacks = std::move(updated);
}

/// The compiled `_failureIf` ... `_post` scripts of a node and the
/// environment they run in (built once, not per tick).
struct NodeScripts {
  NodeScripts(const Blackboard::Ptr& blackboard,
              const std::shared_ptr<ScriptingEnumsRegistry>& enums) {
    refreshEnvironment(blackboard, enums);
  }
  // pre_compiled, pre_evaluators and single_pre point into the scripts that
  // `pre` and `post` hold: a copy would point into the original's.
  NodeScripts(const NodeScripts&) = delete;
  NodeScripts& operator=(const NodeScripts&) = delete;

  TreeNode::PreScripts pre;
  TreeNode::PostScripts post;
  Ast::Environment env;
  // What the factory put in pre[i] / post[i], so that a tick calls the
  // evaluator without looking it up in the std::function. Not used once
  // the arrays were handed out (preConditionsScripts() and
  // postConditionsScripts() return them for writing).
  std::array<const script::CompiledScript*, size_t(PreCond::COUNT_)> pre_compiled{};
  std::array<const script::CompiledScript*, size_t(PostCond::COUNT_)> post_compiled{};
  bool handed_out = false;
  // Which pre[i] / post[i] the factory installed (bit i), while not handed
  // out: the tick tests these instead of each std::function, and visits only
  // the installed pre-conditions.
  uint8_t pre_installed = 0;
  uint8_t post_installed = 0;
  // The evaluators of pre_compiled (one load fewer per pre-condition on the
  // tick path), and whether the tick must take the general loop instead:
  // the arrays were handed out, or an installed pre-condition is not a
  // compiled script.
  std::array<script::Evaluator*, size_t(PreCond::COUNT_)> pre_evaluators{};
  bool pre_general = false;
  // The commonest case, one compiled pre-condition (a `_skipIf`, say): its
  // evaluator and kind, so that the tick tests it without the loop over the
  // installed ones. Null otherwise (none, several, or pre_general).
  script::Evaluator* single_pre = nullptr;
  PreCond single_kind = PreCond::SKIP_IF;

  /// The arrays go to the caller for writing: the tick takes the general
  /// loop from now on.
  void handOut() {
    handed_out = true;
    updatePreMode();
  }
  /// pre_general and single_pre, after handed_out or a pre-condition changed.
  void updatePreMode() {
    bool all_compiled = true;
    for (size_t i = 0; i < pre.size(); i++) {
      if (pre[i] && pre_compiled[i] == nullptr) {
        all_compiled = false;
      }
    }
    pre_general = handed_out || !all_compiled;
    const unsigned bits = pre_installed;
    const bool single = !pre_general && bits != 0 && (bits & (bits - 1)) == 0;
    const auto index = single ? static_cast<size_t>(__builtin_ctz(bits)) : 0;
    single_pre = single ? pre_evaluators[index] : nullptr;
    single_kind = static_cast<PreCond>(index);
  }

  void refreshEnvironment(const Blackboard::Ptr& blackboard,
                          const std::shared_ptr<ScriptingEnumsRegistry>& enums) {
    env.vars = blackboard;
    env.enums = enums;
  }

  bool any() const {
    for (const auto& script : pre) {
      if (script) {
        return true;
      }
    }
    for (const auto& script : post) {
      if (script) {
        return true;
      }
    }
    return false;
  }

  const script::CompiledScript* compiledPre(size_t index) const {
    return handed_out ? nullptr : pre_compiled[index];
  }
  const script::CompiledScript* compiledPost(size_t index) const {
    return handed_out ? nullptr : post_compiled[index];
  }

  /// The result decided by the pre-conditions, if any (see 11 §3).
  std::optional<NodeStatus> checkPreConditions(TreeNode& node);
  /// checkPreConditions(), with IDLE for "not decided" (returned in a register).
  NodeStatus decideByPreConditions(TreeNode& node);
  __attribute__((noinline)) std::optional<NodeStatus> checkPreConditionsGeneral(TreeNode& node,
                                                                                bool starting);
  /// `_onSuccess`/`_onFailure` then `_post`.
  void runPostConditions(TreeNode& node, NodeStatus result);
  /// Whether runPostConditions(result) has anything to run (checked inline:
  /// most nodes with scripts have only pre-conditions).
  bool hasPostConditionsFor(NodeStatus result) const {
    if (!handed_out) {
      const unsigned on_result = result == NodeStatus::SUCCESS
                                     ? 1u << size_t(PostCond::ON_SUCCESS)
                                     : 1u << size_t(PostCond::ON_FAILURE);
      return (post_installed & (on_result | 1u << size_t(PostCond::ALWAYS))) != 0;
    }
    const auto& on_result = result == NodeStatus::SUCCESS ? post[size_t(PostCond::ON_SUCCESS)]
                                                          : post[size_t(PostCond::ON_FAILURE)];
    return static_cast<bool>(on_result) || static_cast<bool>(post[size_t(PostCond::ALWAYS)]);
  }
  /// `_onHalted`.
  void runOnHalted(TreeNode& node);
};

}  // namespace BT::detail
