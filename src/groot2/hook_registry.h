// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The hooks Groot2 installs on nodes: breakpoints that pause the tick thread
// and fault injections that replace a node's result (docs/formats/groot2.md).
// The server thread edits them; the tick thread runs them. One mutex guards
// the whole registry; a blocked breakpoint waits on its condition variable.
#pragma once

#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

enum class HookPosition : uint8_t { PRE = 0, POST = 1 };
enum class HookMode : uint8_t { BREAKPOINT = 0, REPLACE = 1 };

struct Groot2Hook {
  uint16_t uid = 0;
  HookPosition position = HookPosition::PRE;
  HookMode mode = HookMode::BREAKPOINT;
  bool enabled = true;
  bool once = false;
  NodeStatus desired_status = NodeStatus::SKIPPED;
  bool ready = false;                  // a breakpoint was released
  int stopped = 0;  // tick threads at this hook (announced or waiting): "currently blocked"
  bool disabled_by_heartbeat = false;  // re-enabled when the client is back
};

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED"; std::runtime_error
/// "Cannot convert this to NodeStatus: <text>" otherwise.
NodeStatus hookStatusFromText(const std::string& text);

class HookRegistry : public std::enable_shared_from_this<HookRegistry> {
 public:
  /// Runs `action` on the live node with `uid` (under the publisher's node
  /// table lock); returns false when there is no such node.
  using WithNode =
      std::function<bool(uint16_t uid, const std::function<void(TreeNode&)>&)>;
  /// Announces that the tick thread reached the hook of `uid`; false if the
  /// announcement could not be sent.
  using Announce = std::function<bool(uint16_t uid)>;

  HookRegistry(WithNode with_node, Announce announce);

  /// `I`: one hook object or an array of them, all read before any is
  /// applied (one bad object: an exception and nothing changed). Unknown
  /// nodes are ignored.
  void insert(const nlohmann::json& request);
  /// `R`: {"uid","position"}. std::runtime_error("Node ID not found").
  void remove(const nlohmann::json& request);
  /// `U`: {"uid","desired_status","position","remove_when_done"}.
  void unlock(const nlohmann::json& request);
  /// `A`.
  void removeAll();
  /// `X`.
  void disableAll();
  /// `D`: PRE hooks then POST hooks.
  nlohmann::json dump() const;

  /// Heartbeat: `client_alive()` is asked under the registry's lock, so an
  /// `I` that lands after the heartbeat's own check, whose request time is
  /// stored before its insert takes the lock, is seen. False disables every
  /// enabled hook (releasing breakpoints), true re-enables only the hooks
  /// that the loss disabled. Returns what `client_alive()` said.
  bool setClientAlive(const std::function<bool()>& client_alive);

  /// Shutdown: new hook runs return SKIPPED, blocked ones are released,
  /// waits until running ones return, then removes every hook.
  void close();

  /// What a node's pre/post-tick callback calls (tick thread).
  NodeStatus run(HookPosition position, uint16_t uid, TreeNode& node);

 private:
  using Key = std::pair<HookPosition, uint16_t>;
  void insertOne(const Groot2Hook& parsed);
  void removeLocked(std::map<Key, std::shared_ptr<Groot2Hook>>::iterator it);
  void install(TreeNode& node, HookPosition position, uint16_t uid);
  void uninstall(TreeNode& node, HookPosition position) const;
  bool holdsOwnHook(const TickCallbacks& callbacks, HookPosition position,
                    uint16_t uid) const;
  struct PreTickHook;
  struct PostTickHook;

  WithNode with_node_;
  Announce announce_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;  // hooks released, disabled, or runs finished
  std::map<Key, std::shared_ptr<Groot2Hook>> hooks_;
  bool closing_ = false;
  int running_ = 0;
};

}  // namespace BT::detail
