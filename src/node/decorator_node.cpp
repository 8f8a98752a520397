// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/decorator_node.h"
#include "node/inline_tick.h"

namespace BT {

DecoratorNode::DecoratorNode(const std::string& name, const NodeConfig& config)
    : TreeNode(name, config) {
  // The family is known here for free; found later it costs a dynamic_cast.
  flags_.fetch_or(kKindKnown | kIsDecorator, std::memory_order_relaxed);
}

void DecoratorNode::setChild(TreeNode* child) {
  if (child == nullptr) {
    throw LogicError("Decorator [", name(), "]: setChild(nullptr)");
  }
  if (child_node_ != nullptr) {
    throw BehaviorTreeException("Decorator [", name(), "] has already a child assigned");
  }
  child_node_ = child;
}

void DecoratorNode::throwNoChild() const {
  throw LogicError("Decorator [", name(), "] has no child to tick");
}

void DecoratorNode::halt() {
  resetChild();
  resetStatus();
}

SimpleDecoratorNode::SimpleDecoratorNode(const std::string& name, TickFunctor tick_functor,
                                         const NodeConfig& config)
    : DecoratorNode(name, config), tick_functor_(std::move(tick_functor)) {}

NodeStatus SimpleDecoratorNode::tick() {
  return tick_functor_(detail::InlineTick::run(tickedChild()), *this);
}

}  // namespace BT
