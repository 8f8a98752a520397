// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "behaviortree_cpp/action_node.h"

namespace BT {

/// How a TestNode (a mock created by a substitution rule) behaves.
struct TestNodeConfig {
  /// Result when no return_status_script / complete_func is given.
  NodeStatus return_status = NodeStatus::SUCCESS;
  /// Script run when the mock returns SUCCESS.
  std::string success_script;
  /// Script run when the mock returns FAILURE.
  std::string failure_script;
  /// Script run whenever the mock completes.
  std::string post_script;
  /// Time the mock stays RUNNING (0: completes at once).
  std::chrono::milliseconds async_delay = std::chrono::milliseconds(0);
  /// Overrides the returned status when set.
  std::function<NodeStatus()> complete_func;
  /// Script whose value is the returned status.
  std::string return_status_script;
};

/// A mock action created by substitution rules: waits `async_delay` (tree
/// clock) if set, then completes with the configured status and runs the
/// configured scripts. All scripts are compiled at construction.
class TestNode : public StatefulActionNode {
 public:
  TestNode(const std::string& name, const NodeConfig& config,
           std::shared_ptr<TestNodeConfig> test_config);
  [[deprecated("pass the TestNodeConfig as a shared_ptr")]] TestNode(
      const std::string& name, const NodeConfig& config, TestNodeConfig test_config);
  ~TestNode() override;

  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;
  NodeStatus onCompleted();

  std::shared_ptr<TestNodeConfig> _config;
  ScriptFunction _success_executor;
  ScriptFunction _failure_executor;
  ScriptFunction _post_executor;
  ScriptFunction _status_executor;

 private:
  void cancelTimer();
  const std::shared_ptr<EnumsTable>& statusEnums();

  std::atomic<bool> completed_{false};
  detail::NodeTimer timer_;
  // The node's enums plus the status names, for return_status_script; made
  // at the first completion, again only if the node's table changed since.
  std::shared_ptr<EnumsTable> status_enums_;
  const EnumsTable* status_enums_source_ = nullptr;
  size_t status_enums_source_size_ = 0;
};

}  // namespace BT
