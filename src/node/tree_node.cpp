// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// TreeNode: the tick algorithm, halting, status notification and callbacks.
// Ports live in port_access.cpp.
#include "behaviortree_cpp/tree_node.h"

#include <algorithm>
#include <condition_variable>
#include <optional>

#include "node/inline_tick.h"
#include "node/node_extras.h"
#include "node/observer_list.h"
#include "node/tree_context.h"
#include "script/compiled_script.h"
#include "util/interned_names.h"
#include "util/spin_guard.h"

namespace BT {

namespace detail {
std::mutex& hooksCreationMutex() {
  static std::mutex creation;
  return creation;
}
}  // namespace detail

template <>
std::string toStr<PreCond>(const PreCond& cond) {
  const auto index = static_cast<size_t>(cond);
  return index < PreCondNames.size() ? PreCondNames[index] : "Undefined";
}

template <>
std::string toStr<PostCond>(const PostCond& cond) {
  const auto index = static_cast<size_t>(cond);
  return index < PostCondNames.size() ? PostCondNames[index] : "Undefined";
}

namespace {
const std::string* noRegistrationID() {
  static const std::string* const none = &detail::internName({});
  return none;
}
}  // namespace

TreeNode::TreeNode(std::string name, const NodeConfig& config)
    : name_(std::move(name)), registration_ID_(noRegistrationID()) {
  keepConfig(config);
}

TreeNode::TreeNode(std::string name, NodeConfig&& config)
    : uid_(config.uid), name_(std::move(name)), registration_ID_(noRegistrationID()) {
  NodeConfig* kept = new NodeConfig(std::move(config));
  config_.store(kept, std::memory_order_relaxed);
  path_.store(&kept->path, std::memory_order_relaxed);
}

TreeNode::~TreeNode() {
  // The observers first: onNodeDestroyed() may still read the node's path
  // and config.
  forgetObservers();
  delete hooks_.exchange(nullptr, std::memory_order_acq_rel);
  forgetPath();
  delete config_.exchange(nullptr, std::memory_order_acq_rel);
  releaseSharedFields();
  if (context_) {
    context_->members.fetch_sub(1, std::memory_order_relaxed);
  }
}

void TreeNode::throwSetIdle() const {
  throw RuntimeError("Node [", name_,
                     "]: you are not allowed to set manually the status to IDLE. If you know "
                     "what you are doing (?) use resetStatus() instead.");
}

std::shared_ptr<const detail::TickCallbacks> TreeNode::currentCallbacks() const {
  detail::NodeHooks* hooks = hooks_.load(std::memory_order_acquire);
  if (hooks == nullptr) {
    return nullptr;
  }
  std::lock_guard<std::mutex> lock(hooks->mutex);
  return hooks->callbacks;
}

std::optional<NodeStatus> TreeNode::checkBeforeTick(const detail::TickCallbacks* callbacks) {
  std::optional<NodeStatus> decided;
  if (scripts_) {
    decided = scripts_->checkPreConditions(*this);
  }
  if (!decided && callbacks != nullptr && callbacks->pre_tick) {
    if (!isStatusCompleted(status())) {
      const NodeStatus substitute = callbacks->pre_tick(*this);
      if (isStatusCompleted(substitute)) {
        decided = substitute;
      }
    }
  }
  return decided;
}

NodeStatus TreeNode::finishAfterTick(const detail::TickCallbacks* callbacks, NodeStatus result) {
  if (scripts_ && isStatusCompleted(result) && scripts_->hasPostConditionsFor(result)) {
    scripts_->runPostConditions(*this, result);
  }
  if (callbacks != nullptr && callbacks->post_tick) {
    const NodeStatus substitute = callbacks->post_tick(*this, result);
    if (isStatusCompleted(substitute)) {
      result = substitute;
    }
  }
  return result;
}

std::optional<NodeStatus> TreeNode::decideWhileRunning() {
  const auto callbacks = currentCallbacks();
  const std::optional<NodeStatus> decided = checkBeforeTick(callbacks.get());
  if (!decided) {
    return std::nullopt;
  }
  if (status() == NodeStatus::RUNNING) {
    halt();  // a hook substituted the result: the work must stop
  }
  const NodeStatus result = finishAfterTick(callbacks.get(), *decided);
  if (result == NodeStatus::SKIPPED) {
    resetStatus();
  } else {
    setStatus(result);
  }
  return result;
}

std::optional<NodeStatus> TreeNode::decideAfterRunningTick() {
  const auto callbacks = currentCallbacks();
  const NodeStatus result = finishAfterTick(callbacks.get(), NodeStatus::RUNNING);
  if (!isStatusCompleted(result)) {
    return std::nullopt;
  }
  halt();
  if (result == NodeStatus::SKIPPED) {
    resetStatus();
  } else {
    setStatus(result);
  }
  return result;
}

NodeStatus TreeNode::tickWithHooks() {
  const auto callbacks = currentCallbacks();
  if (auto decided = checkBeforeTick(callbacks.get())) {
    return finishAfterTick(callbacks.get(), *decided);
  }
  NodeStatus result;
  if (callbacks && callbacks->monitor) {
    const TreeClock& clock = detail::contextOf(*this).clock();
    const auto start = clock.now();
    result = tickAndWrap();
    const auto elapsed = std::chrono::duration_cast<std::chrono::microseconds>(
        clock.now() - start);
    callbacks->monitor(*this, result, elapsed);
  } else {
    result = tickAndWrap();
  }
  return finishAfterTick(callbacks.get(), result);
}

void TreeNode::haltNode() {
  // As 4.x's: halt() and `_onHalted`, whatever the status; a ThreadedAction
  // whose worker finished is halted too (its result dropped), as 4.x's
  // halt() joined the worker and reset the status it had stored.
  try {
    halt();
  } catch (...) {
    // A halt that throws still ends the node's run: left RUNNING, every
    // later halt (and every tick of a reactive parent) would throw again.
    detail::InlineTick::resetAfterError(*this);
    throw;
  }
  if (scripts_) {
    scripts_->runOnHalted(*this);
  }
}

void TreeNode::haltFromParent() {
  if ((flags_.load(std::memory_order_relaxed) & kOffThreadWork) != 0 &&
      detail::InlineTick::publishFinishedWork(*this)) {
    return;
  }
  haltNode();
}

TreeNode::PreScripts& TreeNode::preConditionsScripts() {
  if (!scripts_) {
    scripts_ = std::make_unique<detail::NodeScripts>(configBlackboard(), configEnums());
  }
  flags_.fetch_or(kHasScripts);
  scripts_->handOut();
  return scripts_->pre;
}

TreeNode::PostScripts& TreeNode::postConditionsScripts() {
  if (!scripts_) {
    scripts_ = std::make_unique<detail::NodeScripts>(configBlackboard(), configEnums());
  }
  flags_.fetch_or(kHasScripts);
  scripts_->handOut();
  return scripts_->post;
}

void TreeNode::installConditionScript(bool pre_condition, size_t index, ScriptFunction script) {
  if (!scripts_) {
    scripts_ = std::make_unique<detail::NodeScripts>(configBlackboard(), configEnums());
  }
  flags_.fetch_or(kHasScripts);
  ScriptFunction& slot = pre_condition ? scripts_->pre.at(index) : scripts_->post.at(index);
  slot = std::move(script);
  const auto* compiled = slot.target<script::CompiledScript>();
  const auto bit = static_cast<uint8_t>(1u << index);
  if (pre_condition) {
    scripts_->pre_compiled.at(index) = compiled;
    scripts_->pre_evaluators.at(index) = compiled != nullptr ? &compiled->evaluator() : nullptr;
    scripts_->pre_installed = slot ? scripts_->pre_installed | bit : scripts_->pre_installed & ~bit;
    scripts_->updatePreMode();
  } else {
    scripts_->post_compiled.at(index) = compiled;
    scripts_->post_installed =
        slot ? scripts_->post_installed | bit : scripts_->post_installed & ~bit;
  }
}

void TreeNode::refreshTickFlags() {
  if (scripts_ && scripts_->any()) {
    scripts_->refreshEnvironment(configBlackboard(), configEnums());
    flags_.fetch_or(kHasScripts);
  } else {
    flags_.fetch_and(static_cast<uint8_t>(~kHasScripts));
  }
}

void TreeNode::setPreTickFunction(PreTickCallback callback) {
  detail::updateCallbacks(hooks_, detail::hooksCreationMutex(),
                          [&](detail::TickCallbacks& cbs) { cbs.pre_tick = std::move(callback); });
  flags_.fetch_or(kHasCallbacks);
}

void TreeNode::setPostTickFunction(PostTickCallback callback) {
  detail::updateCallbacks(hooks_, detail::hooksCreationMutex(),
                          [&](detail::TickCallbacks& cbs) { cbs.post_tick = std::move(callback); });
  flags_.fetch_or(kHasCallbacks);
}

void TreeNode::setTickMonitorCallback(TickMonitorCallback callback) {
  detail::updateCallbacks(hooks_, detail::hooksCreationMutex(),
                          [&](detail::TickCallbacks& cbs) { cbs.monitor = std::move(callback); });
  flags_.fetch_or(kHasCallbacks);
}

//---------------------------------------------------------------- tree context

void TreeNode::emitWakeUpSignal() {
  // Called from timer and worker threads too, while the tick thread may give
  // the node another context (setWakeUpInstance): the copy keeps the context
  // it names alive.
  std::shared_ptr<detail::TreeContext> context;
  {
    const detail::SpinGuard guard(context_guard_);
    context = context_;
  }
  if (context) {
    context->wakeUp()->emitSignal();
  }
}

bool TreeNode::requiresWakeUp() const { return context_ != nullptr; }

void TreeNode::setTreeContext(std::shared_ptr<detail::TreeContext> context) {
  if (context == context_) {
    return;  // Tree::initialize() again: not a new member
  }
  if (context_) {
    context_->members.fetch_sub(1, std::memory_order_relaxed);
  }
  if (context) {
    context->members.fetch_add(1, std::memory_order_relaxed);
    context->joins.fetch_add(1, std::memory_order_relaxed);
  }
  {
    const detail::SpinGuard guard(context_guard_);  // see emitWakeUpSignal
    context_.swap(context);
  }
  // The old context, in `context`, goes outside the guard.
  // Batched notifications go to the batch of the context the mode was
  // decided with: decide again (node/notify_transition.h relies on it).
  notify_mode_.store(kNotifyUndecided, std::memory_order_seq_cst);
}

void TreeNode::setWakeUpInstance(std::shared_ptr<WakeUpSignal> instance) {
  // A notification of this node (a status callback calling this) reads the
  // context until it returns; the swap below frees a context that only
  // this node holds (its own, from an earlier call: a tree, a timer or a
  // logger holding it keeps it alive).
  if (context_ && context_.use_count() == 1 && context_->notifying()) {
    throw LogicError("setWakeUpInstance: called while a status change of node '",
                     fullPath(),
                     "' is being notified (from a status callback or a logger)");
  }
  // Kept until after the link lock: the lists retired under it name it.
  const std::shared_ptr<detail::TreeContext> previous = context_;
  // Under the link lock, as Tree::setClock replaces contexts: a logger
  // attached or detached on another thread reads the node's context there.
  const detail::LinkScope link;
  // The node keeps the clock of the tree it is in: its Sleep or Timeout
  // still reads the tree's ManualClock.
  std::shared_ptr<TreeClock> clock =
      context_ ? context_->clockPtr() : detail::SteadyClock::shared();
  setTreeContext(
      std::make_shared<detail::TreeContext>(std::move(clock), std::move(instance)));
}

void TreeNode::setRegistrationID(StringView ID) {
  registration_ID_ = &detail::internName(std::string_view(ID.data(), ID.size()));
}

}  // namespace BT
