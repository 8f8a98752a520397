// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// SetBlackboard and UnsetBlackboard.
#include "behaviortree_cpp/actions/set_blackboard_node.h"
#include "behaviortree_cpp/actions/unset_blackboard_node.h"
#include "node/building_node.h"
#include "types/entry_read.h"
#include "util/strings.h"

namespace BT {

SetBlackboardNode::SetBlackboardNode(const std::string& name, const NodeConfig& config)
    : SyncActionNode(name, config) {
  setRegistrationID("SetBlackboard");
}

PortsList SetBlackboardNode::providedPorts() {
  return {InputPort("value", "Value to be written into the output_key"),
          BidirectionalPort("output_key", "Name of the blackboard entry where the value "
                                          "should be written")};
}

namespace {
// A literal written into an entry that holds text and is declared as text or
// not declared at all: what Blackboard::set would store, assigned in place so
// that the entry's capacity is reused (a long literal allocated twice a tick).
// Any other entry (typed, empty, holding another type) takes the general path.
bool assignTextInPlace(Blackboard::Entry& entry, StringView text) {
  std::unique_lock<EntryMutex> lock(entry.entry_mutex);
  if (!entry.value.isString()) {
    return false;
  }
  if (entry.info.isStronglyTyped() && !detail::sameType(entry.info.type(), typeid(std::string))) {
    return false;
  }
  entry.value.rawString().assign(text.data(), text.size());
  entry.sequence_id++;
  entry.stamp = detail::writeStamp();
  return true;
}
}  // namespace

NodeStatus SetBlackboardNode::tick() {
  std::string& output_key = output_key_;
  if (!getInput("output_key", output_key)) {
    throw RuntimeError("missing port [output_key]");
  }
  StringView value_text;
  if (!detail::NodeConfigAccess::portText(*this, "value", true, value_text)) {
    throw RuntimeError("missing port [value]");
  }
  const auto& bb = detail::NodeConfigAccess::blackboard(*this);

  Any out_value;
  std::shared_ptr<Blackboard::Entry> dst_entry = bb->getEntry(output_key);
  StringView stripped_key;
  if (isBlackboardPointer(value_text, &stripped_key)) {
    source_key_.assign(stripped_key.data(), stripped_key.size());
    const auto src_entry = bb->getEntry(source_key_);
    if (!src_entry) {
      throw RuntimeError("Can't find the port referred by [value]");
    }
    if (!dst_entry) {
      dst_entry = bb->createEntryImpl(output_key, detail::entryInfoSnapshot(*src_entry));
    }
    std::unique_lock<EntryMutex> lock(src_entry->entry_mutex);
    out_value = src_entry->value;
  } else {
    if (dst_entry && assignTextInPlace(*dst_entry, value_text)) {
      return NodeStatus::SUCCESS;
    }
    out_value = Any(std::string(value_text));
  }
  if (out_value.empty()) {
    return NodeStatus::FAILURE;
  }
  // Text written into a typed entry is converted with the entry's converter;
  // an entry without converter (untyped port) keeps the text (4.x emptied it).
  // The entry's type is read under its lock (a first typed write by another
  // thread may be replacing it).
  if (dst_entry && out_value.isString()) {
    detail::EntryReadLock entry_lock(*dst_entry);
    const TypeInfo& dst_info = dst_entry->info;
    if (dst_info.type() != typeid(std::string) && dst_info.converter()) {
      const std::string text = out_value.rawString();
      try {
        out_value = dst_info.parseString(text);
      } catch (const std::exception& err) {
        throw LogicError("Can't convert string [", detail::shownInMessage(text), "] to type [",
                         dst_info.typeName(),
                         "]: ", err.what());
      }
    }
  }
  bb->set(output_key, out_value);
  return NodeStatus::SUCCESS;
}

UnsetBlackboardNode::UnsetBlackboardNode(const std::string& name, const NodeConfig& config)
    : SyncActionNode(name, config) {
  setRegistrationID("UnsetBlackboard");
}

PortsList UnsetBlackboardNode::providedPorts() {
  return {InputPort<std::string>("key", "Key of the entry to remove")};
}

NodeStatus UnsetBlackboardNode::tick() {
  if (!getInput("key", key_)) {
    throw RuntimeError("missing input port [key]");
  }
  detail::NodeConfigAccess::blackboard(*this)->unset(key_);
  return NodeStatus::SUCCESS;
}

}  // namespace BT
