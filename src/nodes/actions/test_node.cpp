// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/actions/test_node.h"

#include "node/tree_context.h"
#include "script/script_errors.h"
#include "node/building_node.h"

namespace BT {

namespace {
ScriptFunction compileOrThrow(const std::string& script) {
  if (script.empty()) {
    return {};
  }
  auto executor = detail::compileScript(script);
  if (!executor) {
    throw RuntimeError(detail::scriptErrorText(script, executor.error()));
  }
  return std::move(executor.value());
}
}  // namespace

TestNode::TestNode(const std::string& name, const NodeConfig& config,
                   std::shared_ptr<TestNodeConfig> test_config)
    : StatefulActionNode(name, config), _config(std::move(test_config)) {
  setRegistrationID("TestNode");
  if (!_config) {
    throw RuntimeError("TestNode [", name, "]: the TestNodeConfig is null");
  }
  if (_config->return_status_script.empty() && _config->return_status == NodeStatus::IDLE) {
    throw RuntimeError("TestNode return_status resolved to invalid status (integer value: 0)");
  }
  // A number no status has (a cast in C++) passed for a status: the tree
  // returned 7, or a parent took it for SUCCESS. return_status_script
  // already refuses such values.
  const auto code = static_cast<int>(_config->return_status);
  if (_config->return_status_script.empty() && (code < 0 || code > 4)) {
    throw RuntimeError(
        "TestNode [", name,
        "]: return_status is not a status (integer value: ", std::to_string(code), ")");
  }
  _success_executor = compileOrThrow(_config->success_script);
  _failure_executor = compileOrThrow(_config->failure_script);
  _post_executor = compileOrThrow(_config->post_script);
  _status_executor = compileOrThrow(_config->return_status_script);
}

TestNode::TestNode(const std::string& name, const NodeConfig& config,
                   TestNodeConfig test_config)
    : TestNode(name, config, std::make_shared<TestNodeConfig>(std::move(test_config))) {}

TestNode::~TestNode() { cancelTimer(); }

void TestNode::cancelTimer() { detail::cancelNodeTimer(timer_); }

NodeStatus TestNode::onStart() {
  if (_config->async_delay <= std::chrono::milliseconds(0)) {
    return onCompleted();
  }
  cancelTimer();
  completed_ = false;
  detail::armNodeTimer(timer_, *this, _config->async_delay, [this](bool aborted) {
    if (!aborted) {
      completed_ = true;
      emitWakeUpSignal();
    }
  });
  return NodeStatus::RUNNING;
}

NodeStatus TestNode::onRunning() { return completed_ ? onCompleted() : NodeStatus::RUNNING; }

void TestNode::onHalted() {
  cancelTimer();
  completed_ = false;
}

const std::shared_ptr<EnumsTable>& TestNode::statusEnums() {
  // The script may name statuses: they are added to a copy of the enum
  // table, made once (a copy per completion grew with every registered
  // enum), and again if the node's table is another one or has grown since
  // (registerScriptingEnum never changes a registered value).
  const auto& own = detail::NodeConfigAccess::enums(*this);
  const size_t own_size = own ? own->size() : 0;
  if (!status_enums_ || own.get() != status_enums_source_ || own_size != status_enums_source_size_) {
    auto enums = std::make_shared<EnumsTable>();
    if (own) {
      *enums = *own;
    }
    for (const auto s : {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS,
                         NodeStatus::FAILURE, NodeStatus::SKIPPED}) {
      (*enums)[toStr(s)] = static_cast<int>(s);
    }
    status_enums_ = std::move(enums);
    status_enums_source_ = own.get();
    status_enums_source_size_ = own_size;
  }
  return status_enums_;
}

NodeStatus TestNode::onCompleted() {
  NodeStatus status = _config->return_status;
  if (_config->complete_func) {
    status = _config->complete_func();
  } else if (_status_executor) {
    Ast::Environment env{detail::NodeConfigAccess::blackboard(*this), statusEnums()};
    const Any result = _status_executor(env);
    if (result.empty()) {
      throw RuntimeError("TestNode [", name(), "]: return_status_script returned an empty value");
    }
    if (result.isString()) {
      status = convertFromString<NodeStatus>(result.rawString());
    } else {
      auto number = result.tryCast<int>();
      if (!number || *number < 0 || *number > 4) {
        throw RuntimeError("TestNode [", name(),
                           "]: return_status_script must evaluate to a NodeStatus-compatible "
                           "value");
      }
      status = static_cast<NodeStatus>(*number);
    }
  }
  if (status == NodeStatus::IDLE) {
    throw RuntimeError("TestNode completion resolved to invalid status (integer value: 0)");
  }
  Ast::Environment env{detail::NodeConfigAccess::blackboard(*this),
                       detail::NodeConfigAccess::enums(*this)};
  if (status == NodeStatus::SUCCESS && _success_executor) {
    _success_executor(env);
  } else if (status == NodeStatus::FAILURE && _failure_executor) {
    _failure_executor(env);
  }
  if (_post_executor) {
    _post_executor(env);
  }
  return status;
}

}  // namespace BT
