// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What a node keeps of its NodeConfig, and the NodeConfig config() makes
// from it (node/building_node.h says why a built node keeps no copy).
#include "node/building_node.h"

#include <charconv>

namespace BT {

namespace detail {
__thread BuildingState t_building __attribute__((tls_model("initial-exec"))) = {};
}  // namespace detail

namespace {
// Which form `path` has for a node named `name` with `uid` under `prefix`:
// the builder's paths are prefix + name, with "::" + uid when the name is
// the node's ID; anything else is held as given.
uint8_t pathForm(std::string_view path, std::string_view prefix, std::string_view name,
                 uint16_t uid, uint8_t of_name, uint8_t of_name_and_uid, uint8_t held) {
  const size_t base = prefix.size() + name.size();
  if (path.size() < base || path.substr(0, prefix.size()) != prefix ||
      path.substr(prefix.size(), name.size()) != name) {
    return held;
  }
  if (path.size() == base) {
    return of_name;
  }
  char digits[8];  // a uint16_t, without a std::string per node
  const char* end = std::to_chars(digits, digits + sizeof digits, uid).ptr;
  const auto count = static_cast<size_t>(end - digits);
  return path.size() == base + 2 + count && path.substr(base, 2) == "::" &&
                 path.substr(base + 2) == std::string_view(digits, count)
             ? of_name_and_uid
             : held;
}
}  // namespace

void TreeNode::keepConfig(const NodeConfig& config) {
  uid_ = config.uid;
  detail::BuildingState& building = detail::t_building;
  if (&config == building.config && building.node == nullptr &&
      building.shared->blackboard == config.blackboard &&
      building.shared->enums == config.enums) {
    building.node = this;
    shared_ = building.shared;
    shared_->users.fetch_add(1, std::memory_order_relaxed);
    manifest_ = config.manifest;
    path_form_ = pathForm(config.path, shared_->path_prefix, name_, uid_, kPathOfName,
                          kPathOfNameAndUID, kPathHeld);
    if (path_form_ == kPathHeld) {
      path_.store(new std::string(config.path), std::memory_order_release);
    }
    return;
  }
  NodeConfig* kept = new NodeConfig(config);
  config_.store(kept, std::memory_order_release);
  path_form_ = kPathInConfig;
  path_.store(&kept->path, std::memory_order_release);
}

const std::string& TreeNode::makePath() const {
  if (path_form_ == kPathInConfig) {  // a node without a config (not built yet)
    static const std::string none;
    return none;
  }
  auto made = std::make_unique<std::string>(shared_->path_prefix);
  made->append(name_);
  if (path_form_ == kPathOfNameAndUID) {
    made->append("::").append(std::to_string(uid_));
  }
  // Two threads may get here at once: the first one's string stays.
  const std::string* current = nullptr;
  if (path_.compare_exchange_strong(current, made.get(), std::memory_order_acq_rel,
                                    std::memory_order_acquire)) {
    return *made.release();
  }
  return *current;
}

void TreeNode::releaseSharedFields() noexcept {
  if (detail::t_building.node == this) {
    detail::t_building.node = nullptr;  // destroyed while being built
  }
  if (shared_ != nullptr) {
    shared_->release();
  }
  shared_ = nullptr;
}

void TreeNode::keepWholeBuildingConfig() {
  const NodeConfig& made = config();  // a copy of the builder's, being built
  // Its path, from the copy; then nothing of the build is needed any more.
  forgetPath();
  path_.store(&made.path, std::memory_order_release);
  releaseSharedFields();  // (and gives up the claim)
}

void TreeNode::forgetPath() noexcept {
  const std::string* path = path_.exchange(nullptr, std::memory_order_acq_rel);
  if (path_form_ != kPathInConfig) {
    delete path;
  }
  path_form_ = kPathInConfig;
}

void TreeNode::assignConfig(const NodeConfig& config) {
  // The node is not shared yet: its constructor made the config replaced here.
  forgetPath();
  delete config_.exchange(nullptr, std::memory_order_acq_rel);
  releaseSharedFields();  // (and gives up a claim on the builder's config)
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
    made->path = fullPath();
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
