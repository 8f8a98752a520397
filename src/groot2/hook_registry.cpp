// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "groot2/hook_registry.h"

#include <chrono>
#include <stdexcept>

#include "json/json_text.h"
#include "node/node_extras.h"
#include "node/tree_context.h"

namespace BT::detail {

namespace {

// A JSON integer, or a number with no fraction (2.0), within [low, high].
// nlohmann's own get<int64_t>() casts a double unchecked: 1e30 would be
// undefined behaviour, and 2.5 would silently become 2.
int64_t integerFrom(const nlohmann::json& object, const char* key, int64_t low,
                    int64_t high, const char* meaning) {
  const nlohmann::json& value = object.at(key);
  const auto refuse = [&] {
    throw std::out_of_range(std::string("hook ") + key + " must be " + meaning +
                            ", not " + detail::shownJson(value));
  };
  if (value.is_number_unsigned()) {
    const auto number = value.get<uint64_t>();
    if (number > static_cast<uint64_t>(high) || static_cast<int64_t>(number) < low) {
      refuse();
    }
    return static_cast<int64_t>(number);
  }
  if (value.is_number_integer()) {
    const auto number = value.get<int64_t>();
    if (number < low || number > high) {
      refuse();
    }
    return number;
  }
  if (value.is_number_float()) {
    const double number = value.get<double>();
    // The range test comes first: it is false for NaN, and it keeps the
    // cast below defined.
    if (!(number >= static_cast<double>(low) && number <= static_cast<double>(high)) ||
        number != static_cast<double>(static_cast<int64_t>(number))) {
      refuse();
    }
    return static_cast<int64_t>(number);
  }
  value.get<int64_t>();  // nlohmann's type_error, as 4.x reports a string or a bool
  refuse();
  return 0;
}

uint16_t uidFrom(const nlohmann::json& object) {
  return static_cast<uint16_t>(
      integerFrom(object, "uid", 0, 0xFFFF, "an integer from 0 to 65535"));
}

HookPosition positionFrom(const nlohmann::json& object) {
  return static_cast<HookPosition>(
      integerFrom(object, "position", 0, 1, "0 (pre) or 1 (post)"));
}

HookMode modeFrom(const nlohmann::json& object) {
  return static_cast<HookMode>(
      integerFrom(object, "mode", 0, 1, "0 (breakpoint) or 1 (replace)"));
}

// Everything of one hook object, read before anything changes.
Groot2Hook hookFrom(const nlohmann::json& object) {
  Groot2Hook parsed;
  parsed.uid = uidFrom(object);
  parsed.position = positionFrom(object);
  parsed.mode = modeFrom(object);
  parsed.enabled = object.at("enabled").get<bool>();
  parsed.once = object.at("once").get<bool>();
  parsed.desired_status =
      hookStatusFromText(object.at("desired_status").get<std::string>());
  return parsed;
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
  // Every object is read before any is applied: a bad element of an array
  // changes nothing (4.x applied the elements before it).
  std::vector<Groot2Hook> parsed;
  if (request.is_array()) {
    parsed.reserve(request.size());
    for (const auto& object : request) {
      parsed.push_back(hookFrom(object));
    }
  } else {
    parsed.push_back(hookFrom(request));
  }
  for (const Groot2Hook& hook : parsed) {
    insertOne(hook);
  }
}

void HookRegistry::insertOne(const Groot2Hook& parsed) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_) {
    return;
  }
  const Key key{parsed.position, parsed.uid};
  if (auto it = hooks_.find(key); it != hooks_.end()) {
    Groot2Hook& hook = *it->second;
    // Only a breakpoint a tick thread is stopped at is released (12 §9.4): a
    // release kept for later let the next stop at the hook pass.
    const bool released = hook.mode == HookMode::BREAKPOINT &&
                          parsed.mode == HookMode::REPLACE && hook.stopped > 0;
    hook.mode = parsed.mode;
    hook.enabled = parsed.enabled;
    hook.once = parsed.once;
    hook.desired_status = parsed.desired_status;
    hook.disabled_by_heartbeat = false;
    if (released) {
      hook.ready = true;
    }
    if (hook.stopped > 0) {
      // A tick thread waiting here re-reads the hook: released, or disabled
      // (12 §9.6 step 4), or still a breakpoint and waiting on.
      changed_.notify_all();
    }
    // The node's slot may have been taken since (another publisher, the
    // program): the latest to set it wins, and that is this `I` now.
    with_node_(parsed.uid, [&](TreeNode& node) {
      if (!TickCallbacksAccess::holds(node, [&](const TickCallbacks& callbacks) {
            return holdsOwnHook(callbacks, parsed.position, parsed.uid);
          })) {
        install(node, parsed.position, parsed.uid);
      }
    });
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

// The callbacks a registry installs are these named types, not lambdas, so
// that it can recognise its own in a node's slot: a node has one pre and one
// post slot, and another publisher (or the user) may have replaced ours.
struct HookRegistry::PreTickHook {
  std::shared_ptr<HookRegistry> registry;
  uint16_t uid;
  NodeStatus operator()(TreeNode& node) const {
    return registry->run(HookPosition::PRE, uid, node);
  }
};

struct HookRegistry::PostTickHook {
  std::shared_ptr<HookRegistry> registry;
  uint16_t uid;
  NodeStatus operator()(TreeNode& node, NodeStatus /*status*/) const {
    return registry->run(HookPosition::POST, uid, node);
  }
};

void HookRegistry::install(TreeNode& node, HookPosition position, uint16_t uid) {
  // The callbacks keep the registry alive (a tick may run one after the
  // publisher is gone; it then sees `closing_` and does nothing).
  if (position == HookPosition::PRE) {
    node.setPreTickFunction(PreTickHook{shared_from_this(), uid});
  } else {
    node.setPostTickFunction(PostTickHook{shared_from_this(), uid});
  }
}

bool HookRegistry::holdsOwnHook(const TickCallbacks& callbacks, HookPosition position,
                                uint16_t uid) const {
  if (position == HookPosition::PRE) {
    const auto* ours = callbacks.pre_tick.target<PreTickHook>();
    return ours != nullptr && ours->registry.get() == this && ours->uid == uid;
  }
  const auto* ours = callbacks.post_tick.target<PostTickHook>();
  return ours != nullptr && ours->registry.get() == this && ours->uid == uid;
}

void HookRegistry::uninstall(TreeNode& node, HookPosition position) const {
  // Only our own callback is cleared: clearing the slot whatever it held
  // removed the hook of a second publisher on the same tree.
  TickCallbacksAccess::updateIf(
      node,
      [&](const TickCallbacks& callbacks) {
        return holdsOwnHook(callbacks, position, node.UID());
      },
      [&](TickCallbacks& callbacks) {
        if (position == HookPosition::PRE) {
          callbacks.pre_tick = nullptr;
        } else {
          callbacks.post_tick = nullptr;
        }
      });
}

void HookRegistry::removeLocked(std::map<Key, std::shared_ptr<Groot2Hook>>::iterator it) {
  const auto [position, uid] = it->first;
  it->second->enabled = false;
  hooks_.erase(it);
  with_node_(uid,
             [this, position = position](TreeNode& node) { uninstall(node, position); });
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

bool HookRegistry::setClientAlive(const std::function<bool()>& client_alive) {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool alive = client_alive();
  bool changed = false;  // called every 10 ms while the client is gone
  for (auto& [key, hook] : hooks_) {
    if (!alive && hook->enabled) {
      hook->enabled = false;
      hook->disabled_by_heartbeat = true;
      changed = true;
    } else if (alive && hook->disabled_by_heartbeat) {
      hook->enabled = true;
      hook->disabled_by_heartbeat = false;
      changed = true;
    }
  }
  if (changed) {
    changed_.notify_all();
  }
  return alive;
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
  hook->stopped++;
  // Under the lock, also when announce_ throws while it is released.
  struct Finish {
    HookRegistry& registry;
    Groot2Hook& hook;
    std::unique_lock<std::mutex>& lock;
    ~Finish() {
      if (!lock.owns_lock()) {
        lock.lock();
      }
      hook.stopped--;
      registry.running_--;
      registry.changed_.notify_all();
    }
  } finish{*this, *hook, lock};

  // Tree::requestHalt() from another thread releases a stop (the tree is
  // to be halted before its next root tick, which a tick stopped here never
  // reached), and lets every later breakpoint of this tick pass unannounced
  // (a client shown a stop that is not there would answer it): the request
  // stays pending until that next root tick takes it. Polled below: the
  // tree does not know its publishers, and a stop lasts as long as a person
  // takes to look at it.
  const TreeContext& context = contextOf(node);
  if (hook->mode == HookMode::BREAKPOINT && context.haltRequested()) {
    return NodeStatus::SKIPPED;  // the node ticks as without the hook
  }
  lock.unlock();
  const bool announced = announce_(uid);
  lock.lock();
  if (!announced) {
    return NodeStatus::SKIPPED;
  }
  bool halting = false;
  if (hook->mode == HookMode::BREAKPOINT) {
    while (!(hook->ready || !hook->enabled || closing_) &&
           !(halting = context.haltRequested())) {
      changed_.wait_for(lock, std::chrono::milliseconds(10));
    }
  }
  // This stop uses up any release, also one an `I` gave while the stop was
  // being announced by turning the hook into a replace hook: kept, it let
  // the next stop pass once the hook was a breakpoint again.
  hook->ready = false;
  if (!hook->enabled || closing_ || halting) {
    return NodeStatus::SKIPPED;  // the node ticks as without the hook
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
