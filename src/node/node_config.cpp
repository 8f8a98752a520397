// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What a node keeps of its NodeConfig, and the NodeConfig config() makes
// from it (node/building_node.h says why a built node keeps no copy).
#include "node/building_node.h"

namespace BT {

namespace detail {
__thread BuildingState t_building __attribute__((tls_model("initial-exec"))) = {};
}  // namespace detail

void TreeNode::keepConfig(const NodeConfig& config) {
  uid_ = config.uid;
  path_ = config.path;
  detail::BuildingState& building = detail::t_building;
  if (&config == building.config && building.node == nullptr &&
      building.shared->blackboard == config.blackboard &&
      building.shared->enums == config.enums) {
    building.node = this;
    shared_ = building.shared;
    manifest_ = config.manifest;
    return;
  }
  config_.store(new NodeConfig(config), std::memory_order_release);
}

void TreeNode::assignConfig(const NodeConfig& config) {
  // The node is not shared yet: its constructor made the config replaced here.
  delete config_.exchange(nullptr, std::memory_order_acq_rel);
  if (detail::t_building.node == this) {
    detail::t_building.node = nullptr;
  }
  shared_ = nullptr;
  manifest_ = nullptr;
  keepConfig(config);
}

const NodeConfig& TreeNode::makeConfig() const {
  auto made = std::make_unique<NodeConfig>();
  if (const NodeConfig* building = detail::buildingConfigOf(this)) {
    // From inside the node's constructor: the builder's config is complete.
    *made = *building;
  } else {
    made->blackboard = shared_->blackboard;
    made->enums = shared_->enums;
    made->manifest = manifest_;
    made->uid = uid_;
    made->path = path_;
    // The slots of the ports that NodeConfig lists (not the manifest
    // defaults that are no text) hold their remapped texts.
    for (const detail::PortSlot& slot : port_slots_) {
      if (slot.mode == detail::PortSlot::Mode::DEFAULT_VALUE) {
        continue;
      }
      if (slot.is_input) {
        made->input_ports.emplace(std::string(slot.name), std::string(slot.raw));
      }
      if (slot.is_output) {
        made->output_ports.emplace(std::string(slot.name), std::string(slot.raw));
      }
    }
  }
  // Two threads may get here at once: the first one's object stays.
  NodeConfig* current = nullptr;
  if (config_.compare_exchange_strong(current, made.get(), std::memory_order_acq_rel,
                                      std::memory_order_acquire)) {
    return *made.release();
  }
  return *current;
}

bool TreeNode::portText(StringView key, bool input, StringView& text) const {
  const NodeConfig* source = config_.load(std::memory_order_acquire);
  if (source == nullptr) {
    source = detail::buildingConfigOf(this);
  }
  if (source != nullptr) {
    const PortsRemapping& ports = input ? source->input_ports : source->output_ports;
    auto it = ports.find(std::string(key));
    if (it == ports.end()) {
      return false;
    }
    text = it->second;
    return true;
  }
  for (const detail::PortSlot& slot : port_slots_) {
    if (slot.mode != detail::PortSlot::Mode::DEFAULT_VALUE &&
        (input ? slot.is_input : slot.is_output) && slot.name == key) {
      text = slot.raw;
      return true;
    }
  }
  return false;
}

}  // namespace BT
