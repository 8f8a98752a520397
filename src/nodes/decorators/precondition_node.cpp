// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/decorators/script_precondition.h"
#include "script/script_errors.h"
#include "node/inline_tick.h"
#include "node/building_node.h"

namespace BT {

PreconditionNode::PreconditionNode(const std::string& name, const NodeConfig& config)
    : DecoratorNode(name, config) {
  loadExecutor();
}

PortsList PreconditionNode::providedPorts() {
  return {InputPort<std::string>("if"),
          InputPort<NodeStatus>("else", NodeStatus::FAILURE,
                                "Return status if condition is false")};
}

void PreconditionNode::loadExecutor() {
  // The usual literal `if` is compared where it lies, without a copy per
  // tick (a script longer than the short-string buffer allocated).
  StringView literal;
  if (executor_ && detail::NodeConfigAccess::portText(*this, "if", true, literal) &&
      !isBlackboardPointer(literal) && literal == script_) {
    return;
  }
  std::string script;
  if (!getInput("if", script)) {
    throw RuntimeError("Missing parameter [if] in Precondition");
  }
  if (script == script_ && executor_) {
    return;
  }
  auto executor = detail::compileScript(script);
  if (!executor) {
    throw RuntimeError(detail::scriptErrorText(script, executor.error()));
  }
  executor_ = std::move(executor.value());
  script_ = std::move(script);
}

void PreconditionNode::halt() {
  children_running_ = false;
  DecoratorNode::halt();
}

NodeStatus PreconditionNode::tick() {
  loadExecutor();
  NodeStatus else_return = NodeStatus::FAILURE;
  if (auto read = getInput("else", else_return); !read) {
    // The 4.10 text, then why (a text that is not a status, as the other
    // decorators tell their reasons).
    throw RuntimeError("Missing parameter [else] in Precondition: ", read.error());
  }
  if (!children_running_) {
    Ast::Environment env = {detail::NodeConfigAccess::blackboard(*this),
                            detail::NodeConfigAccess::enums(*this)};
    children_running_ = executor_(env).cast<bool>();
  }
  if (!children_running_) {
    return else_return;
  }
  const NodeStatus child_status = detail::InlineTick::run(tickedChild());
  // SKIPPED ends the run too (this node is then left IDLE, not halted): the
  // next run tests `if` again.
  if (child_status != NodeStatus::RUNNING) {
    resetChild();
    children_running_ = false;
  }
  return child_status;
}

}  // namespace BT
