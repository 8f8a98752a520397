// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "groot2/hook_registry.h"

#include <stdexcept>

namespace BT::detail {

namespace {

uint16_t uidFrom(const nlohmann::json& object) {
  const auto uid = object.at("uid").get<int64_t>();
  if (uid < 0 || uid > 0xFFFF) {
    throw std::out_of_range("hook uid out of range: " + std::to_string(uid));
  }
  return static_cast<uint16_t>(uid);
}

HookPosition positionFrom(const nlohmann::json& object) {
  const auto position = object.at("position").get<int64_t>();
  if (position != 0 && position != 1) {
    throw std::out_of_range("hook position must be 0 (pre) or 1 (post), not " +
                            std::to_string(position));
  }
  return static_cast<HookPosition>(position);
}

HookMode modeFrom(const nlohmann::json& object) {
  const auto mode = object.at("mode").get<int64_t>();
  if (mode != 0 && mode != 1) {
    throw std::out_of_range("hook mode must be 0 (breakpoint) or 1 (replace), not " +
                            std::to_string(mode));
  }
  return static_cast<HookMode>(mode);
}

nlohmann::json toJson(const Groot2Hook& hook) {
  nlohmann::json out;
  out["uid"] = hook.uid;
  out["position"] = static_cast<int>(hook.position);
  out["mode"] = static_cast<int>(hook.mode);
  out["enabled"] = hook.enabled;
  out["once"] = hook.once;
  out["desired_status"] = toStr(hook.desired_status, false);
  return out;
}

}  // namespace

NodeStatus hookStatusFromText(const std::string& text) {
  for (NodeStatus status : {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS,
                            NodeStatus::FAILURE, NodeStatus::SKIPPED}) {
    if (text == toStr(status, false)) {
      return status;
    }
  }
  throw std::runtime_error("Cannot convert this to NodeStatus: " + text);
}

HookRegistry::HookRegistry(WithNode with_node, Announce announce)
    : with_node_(std::move(with_node)), announce_(std::move(announce)) {}

void HookRegistry::insert(const nlohmann::json& request) {
  if (request.is_array()) {
    for (const auto& object : request) {
      insertOne(object);
    }
  } else {
    insertOne(request);
  }
}

void HookRegistry::insertOne(const nlohmann::json& object) {
  // Parse everything before changing anything: a bad object changes nothing.
  Groot2Hook parsed;
  parsed.uid = uidFrom(object);
  parsed.position = positionFrom(object);
  parsed.mode = modeFrom(object);
  parsed.enabled = object.at("enabled").get<bool>();
  parsed.once = object.at("once").get<bool>();
  parsed.desired_status =
      hookStatusFromText(object.at("desired_status").get<std::string>());

  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_) {
    return;
  }
  const Key key{parsed.position, parsed.uid};
  if (auto it = hooks_.find(key); it != hooks_.end()) {
    Groot2Hook& hook = *it->second;
    const bool released =
        hook.mode == HookMode::BREAKPOINT && parsed.mode == HookMode::REPLACE;
    hook.mode = parsed.mode;
    hook.enabled = parsed.enabled;
    hook.once = parsed.once;
    hook.desired_status = parsed.desired_status;
    hook.disabled_by_heartbeat = false;
    if (released) {
      hook.ready = true;
      changed_.notify_all();
    }
    return;
  }
  // A hook for a node that does not exist is dropped, and the reply is still
  // a success: Groot2 does not expect an error here.
  const bool installed = with_node_(
      parsed.uid, [&](TreeNode& node) { install(node, parsed.position, parsed.uid); });
  if (installed) {
    hooks_.emplace(key, std::make_shared<Groot2Hook>(parsed));
  }
}

void HookRegistry::install(TreeNode& node, HookPosition position, uint16_t uid) {
  // The callbacks keep the registry alive (a tick may run one after the
  // publisher is gone; it then sees `closing_` and does nothing).
  auto self = shared_from_this();
  if (position == HookPosition::PRE) {
    node.setPreTickFunction(
        [self, uid](TreeNode& n) { return self->run(HookPosition::PRE, uid, n); });
  } else {
    node.setPostTickFunction([self, uid](TreeNode& n, NodeStatus) {
      return self->run(HookPosition::POST, uid, n);
    });
  }
}

void HookRegistry::uninstall(TreeNode& node, HookPosition position) {
  if (position == HookPosition::PRE) {
    node.setPreTickFunction({});
  } else {
    node.setPostTickFunction({});
  }
}

void HookRegistry::removeLocked(std::map<Key, std::shared_ptr<Groot2Hook>>::iterator it) {
  const auto [position, uid] = it->first;
  it->second->enabled = false;
  hooks_.erase(it);
  with_node_(uid, [position = position](TreeNode& node) { uninstall(node, position); });
  changed_.notify_all();
}

void HookRegistry::remove(const nlohmann::json& request) {
  const uint16_t uid = uidFrom(request);
  const HookPosition position = positionFrom(request);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = hooks_.find({position, uid});
  if (it == hooks_.end()) {
    throw std::runtime_error("Node ID not found");
  }
  removeLocked(it);
}

void HookRegistry::unlock(const nlohmann::json& request) {
  const uint16_t uid = uidFrom(request);
  const std::string desired = request.at("desired_status").get<std::string>();
  const HookPosition position = positionFrom(request);
  const bool remove_when_done = request.at("remove_when_done").get<bool>();
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = hooks_.find({position, uid});
  if (it == hooks_.end()) {
    throw std::runtime_error("Node ID not found");
  }
  Groot2Hook& hook = *it->second;
  hook.desired_status = desired == "SUCCESS"   ? NodeStatus::SUCCESS
                        : desired == "FAILURE" ? NodeStatus::FAILURE
                                               : NodeStatus::SKIPPED;
  hook.once = hook.once || remove_when_done;
  if (hook.mode == HookMode::BREAKPOINT) {
    hook.ready = true;
    changed_.notify_all();
  }
}

void HookRegistry::removeAll() {
  std::lock_guard<std::mutex> lock(mutex_);
  while (!hooks_.empty()) {
    removeLocked(hooks_.begin());  // PRE sorts before POST
  }
}

void HookRegistry::disableAll() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [key, hook] : hooks_) {
    hook->enabled = false;
    hook->disabled_by_heartbeat = false;
  }
  changed_.notify_all();
}

nlohmann::json HookRegistry::dump() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [key, hook] : hooks_) {
    out.push_back(toJson(*hook));
  }
  return out;
}

void HookRegistry::setClientAlive(bool alive) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [key, hook] : hooks_) {
    if (!alive && hook->enabled) {
      hook->enabled = false;
      hook->disabled_by_heartbeat = true;
    } else if (alive && hook->disabled_by_heartbeat) {
      hook->enabled = true;
      hook->disabled_by_heartbeat = false;
    }
  }
  changed_.notify_all();
}

void HookRegistry::close() {
  std::unique_lock<std::mutex> lock(mutex_);
  closing_ = true;
  changed_.notify_all();
  changed_.wait(lock, [this] { return running_ == 0; });
  while (!hooks_.empty()) {
    removeLocked(hooks_.begin());
  }
}

NodeStatus HookRegistry::run(HookPosition position, uint16_t uid, TreeNode& node) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto it = hooks_.find({position, uid});
  if (closing_ || it == hooks_.end() || !it->second->enabled) {
    return NodeStatus::SKIPPED;  // "no substitution"
  }
  const std::shared_ptr<Groot2Hook> hook = it->second;
  running_++;
  struct Finish {
    HookRegistry& registry;
    ~Finish() {
      registry.running_--;
      registry.changed_.notify_all();
    }
  } finish{*this};

  lock.unlock();
  const bool announced = announce_(uid);
  lock.lock();
  if (!announced) {
    return NodeStatus::SKIPPED;
  }
  if (hook->mode == HookMode::BREAKPOINT) {
    changed_.wait(lock, [&] { return hook->ready || !hook->enabled || closing_; });
    hook->ready = false;
  }
  if (!hook->enabled || closing_) {
    return NodeStatus::SKIPPED;
  }
  if (hook->once) {
    hook->enabled = false;
    auto current = hooks_.find({position, uid});
    if (current != hooks_.end() && current->second == hook) {
      hooks_.erase(current);
    }
    uninstall(node, position);
  }
  return hook->desired_status;
}

}  // namespace BT::detail
