// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// TreeNode: the tick algorithm, halting, status notification and callbacks.
// Ports live in port_access.cpp.
#include "behaviortree_cpp/tree_node.h"

#include <condition_variable>
#include <optional>

#include "node/node_extras.h"
#include "node/tree_context.h"

namespace BT {

namespace {
// waitValidStatus() is rare: every waiter shares one condition variable, and
// a node notifies it only while it has waiters (waiters_ > 0). The bounded
// wait covers the window in which a change and a new waiter cross.
std::mutex g_wait_mutex;
std::condition_variable g_wait_cv;
std::mutex g_hooks_creation_mutex;
}  // namespace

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

TreeNode::TreeNode(std::string name, NodeConfig config)
    : name_(std::move(name)), config_(std::move(config)) {}

TreeNode::~TreeNode() = default;

void TreeNode::throwSetIdle() const {
  throw RuntimeError("Node [", name_,
                     "]: you are not allowed to set manually the status to IDLE. If you know "
                     "what you are doing (?) use resetStatus() instead.");
}

std::shared_ptr<const detail::TickCallbacks> TreeNode::currentCallbacks() const {
  if (!hooks_) {
    return nullptr;
  }
  std::lock_guard<std::mutex> lock(hooks_->mutex);
  return hooks_->callbacks;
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
  if (scripts_ && isStatusCompleted(result)) {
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

NodeStatus TreeNode::tickWithHooks() {
  const auto callbacks = currentCallbacks();
  if (auto decided = checkBeforeTick(callbacks.get())) {
    return finishAfterTick(callbacks.get(), *decided);
  }
  NodeStatus result;
  if (callbacks && callbacks->monitor) {
    const auto start = std::chrono::steady_clock::now();
    result = tickAndWrap();
    const auto elapsed = std::chrono::duration_cast<std::chrono::microseconds>(
        std::chrono::steady_clock::now() - start);
    callbacks->monitor(*this, result, elapsed);
  } else {
    result = tickAndWrap();
  }
  return finishAfterTick(callbacks.get(), result);
}

void TreeNode::haltNode() {
  halt();
  if (scripts_) {
    scripts_->runOnHalted(*this);
  }
}

TreeNode::PreScripts& TreeNode::preConditionsScripts() {
  if (!scripts_) {
    scripts_ = std::make_unique<detail::NodeScripts>(config_);
  }
  flags_.fetch_or(kHasScripts);
  return scripts_->pre;
}

TreeNode::PostScripts& TreeNode::postConditionsScripts() {
  if (!scripts_) {
    scripts_ = std::make_unique<detail::NodeScripts>(config_);
  }
  flags_.fetch_or(kHasScripts);
  return scripts_->post;
}

void TreeNode::refreshTickFlags() {
  if (scripts_ && scripts_->any()) {
    scripts_->refreshEnvironment(config_);
    flags_.fetch_or(kHasScripts);
  } else {
    flags_.fetch_and(static_cast<uint8_t>(~kHasScripts));
  }
}

//---------------------------------------------------------------- observers

void TreeNode::notifyStatusChange(NodeStatus prev, NodeStatus status) {
  if (waiters_.load(std::memory_order_acquire) > 0) {
    std::lock_guard<std::mutex> lock(g_wait_mutex);
    g_wait_cv.notify_all();
  }
  if (state_change_signal_.hasSubscribers()) {
    const TimePoint now = context_ ? context_->clock().toTimePoint(context_->clock().now())
                                   : std::chrono::high_resolution_clock::now();
    state_change_signal_.notify(now, *this, prev, status);
  }
  if (!state_change_signal_.hasSubscribers() &&
      waiters_.load(std::memory_order_acquire) == 0) {
    flags_.fetch_and(static_cast<uint8_t>(~kObserved));
  }
}

TreeNode::StatusChangeSubscriber TreeNode::subscribeToStatusChange(
    StatusChangeCallback callback) {
  auto subscriber = state_change_signal_.subscribe(std::move(callback));
  flags_.fetch_or(kObserved);
  return subscriber;
}

NodeStatus TreeNode::waitValidStatus() {
  waiters_.fetch_add(1);
  flags_.fetch_or(kObserved);
  std::unique_lock<std::mutex> lock(g_wait_mutex);
  while (status() == NodeStatus::IDLE) {
    g_wait_cv.wait_for(lock, std::chrono::milliseconds(5));
  }
  waiters_.fetch_sub(1);
  return status();
}

void TreeNode::setPreTickFunction(PreTickCallback callback) {
  detail::updateCallbacks(*this, hooks_, g_hooks_creation_mutex,
                          [&](detail::TickCallbacks& cbs) { cbs.pre_tick = std::move(callback); });
  flags_.fetch_or(kHasCallbacks);
}

void TreeNode::setPostTickFunction(PostTickCallback callback) {
  detail::updateCallbacks(*this, hooks_, g_hooks_creation_mutex,
                          [&](detail::TickCallbacks& cbs) { cbs.post_tick = std::move(callback); });
  flags_.fetch_or(kHasCallbacks);
}

void TreeNode::setTickMonitorCallback(TickMonitorCallback callback) {
  detail::updateCallbacks(*this, hooks_, g_hooks_creation_mutex,
                          [&](detail::TickCallbacks& cbs) { cbs.monitor = std::move(callback); });
  flags_.fetch_or(kHasCallbacks);
}

//---------------------------------------------------------------- tree context

void TreeNode::emitWakeUpSignal() {
  if (context_) {
    context_->wakeUp()->emitSignal();
  }
}

bool TreeNode::requiresWakeUp() const { return context_ != nullptr; }

void TreeNode::setTreeContext(std::shared_ptr<detail::TreeContext> context) {
  context_ = std::move(context);
}

void TreeNode::setWakeUpInstance(std::shared_ptr<WakeUpSignal> instance) {
  context_ = std::make_shared<detail::TreeContext>(detail::SteadyClock::shared(),
                                                   std::move(instance));
}

void TreeNode::setRegistrationID(StringView ID) { registration_ID_ = std::string(ID); }

}  // namespace BT
