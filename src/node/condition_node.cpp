// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/condition_node.h"

namespace BT {

ConditionNode::ConditionNode(const std::string& name, const NodeConfig& config)
    : LeafNode(name, config) {}

SimpleConditionNode::SimpleConditionNode(const std::string& name, TickFunctor tick_functor,
                                         const NodeConfig& config)
    : ConditionNode(name, config), tick_functor_(std::move(tick_functor)) {}

NodeStatus SimpleConditionNode::tick() { return tick_functor_(*this); }

}  // namespace BT
