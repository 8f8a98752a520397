// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// SkipUnlessUpdated / WaitValueUpdate and WasEntryUpdated: nodes that react
// to the sequence number of a blackboard entry.
#include "behaviortree_cpp/actions/updated_action.h"
#include "behaviortree_cpp/decorators/updated_decorator.h"
#include "node/inline_tick.h"
#include "node/building_node.h"

namespace BT {

namespace {
std::string watchedKey(const TreeNode& node, const std::string& name) {
  StringView text;
  if (!detail::NodeConfigAccess::portText(node, "entry", true, text) || text.empty()) {
    throw LogicError("Missing port 'entry' in ", name);
  }
  StringView stripped;
  if (TreeNode::isBlackboardPointer(text, &stripped)) {
    return std::string(stripped);
  }
  return std::string(text);
}

// The entry's sequence number, or nullopt when the entry does not exist.
bool readSequence(const Blackboard::Ptr& bb, const std::string& key, uint64_t& seq) {
  if (!bb) {
    return false;
  }
  auto entry = bb->getEntry(key);
  if (!entry) {
    return false;
  }
  std::unique_lock<EntryMutex> lock(entry->entry_mutex);
  seq = entry->sequence_id;
  return true;
}

PortsList entryPort() {
  return {InputPort<BT::Any>("entry", "Entry to check (the key of the blackboard entry)")};
}
}  // namespace

EntryUpdatedDecorator::EntryUpdatedDecorator(const std::string& name, const NodeConfig& config,
                                             NodeStatus if_not_updated)
    : DecoratorNode(name, config), if_not_updated_(if_not_updated) {
  entry_key_ = watchedKey(*this, name);
}

PortsList EntryUpdatedDecorator::providedPorts() { return entryPort(); }

void EntryUpdatedDecorator::halt() {
  still_executing_child_ = false;
  DecoratorNode::halt();
}

NodeStatus EntryUpdatedDecorator::tick() {
  if (still_executing_child_) {
    const NodeStatus status = detail::InlineTick::run(tickedChild());
    still_executing_child_ = (status == NodeStatus::RUNNING);
    return status;
  }
  uint64_t seq = 0;
  if (!readSequence(detail::NodeConfigAccess::blackboard(*this), entry_key_, seq)) {
    return if_not_updated_;
  }
  const bool updated = (seq != sequence_id_);
  sequence_id_ = seq;
  if (!updated) {
    return if_not_updated_;
  }
  const NodeStatus status = detail::InlineTick::run(tickedChild());
  still_executing_child_ = (status == NodeStatus::RUNNING);
  return status;
}

EntryUpdatedAction::EntryUpdatedAction(const std::string& name, const NodeConfig& config)
    : SyncActionNode(name, config) {
  entry_key_ = watchedKey(*this, name);
}

PortsList EntryUpdatedAction::providedPorts() { return entryPort(); }

NodeStatus EntryUpdatedAction::tick() {
  uint64_t seq = 0;
  if (!readSequence(detail::NodeConfigAccess::blackboard(*this), entry_key_, seq)) {
    return NodeStatus::FAILURE;
  }
  const bool updated = (seq != sequence_id_);
  sequence_id_ = seq;
  return updated ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace BT
