// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What the tree builder already knows of a node's ports when it asks the
// node to resolve them: the declared port of each attribute and, for a
// "{key}" text, the blackboard entry it looked up to check the types. The
// node would otherwise hash each name into its manifest and walk the
// blackboards (and their remappings) a second time.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "behaviortree_cpp/blackboard.h"

namespace BT::detail {

class NodeBlockArena;

struct KnownPort {
  std::string_view name;  // the manifest's port name
  std::string_view text;  // the attribute's text in the document
  const PortInfo* info = nullptr;
  // Set when the builder found the entry; moved into the node's slot.
  std::shared_ptr<Blackboard::Entry> entry;
  std::shared_ptr<Blackboard> owner;
  uint64_t epoch = 0;  // owner's structureEpoch() when the entry was found
};

struct KnownPorts {
  NodeBlockArena* arena = nullptr;  // where the node's slots go
  // What `ports` were found with: a node whose builder changed its config
  // (another manifest, another blackboard) resolves everything itself.
  const TreeNodeManifest* manifest = nullptr;
  const Blackboard* blackboard = nullptr;
  std::vector<KnownPort>* ports = nullptr;

  /// The known port named `name` whose text is still `text`, or nullptr.
  KnownPort* find(std::string_view name, std::string_view text) const noexcept {
    if (ports == nullptr) {
      return nullptr;
    }
    for (KnownPort& port : *ports) {
      if (port.name == name) {
        return port.text == text ? &port : nullptr;
      }
    }
    return nullptr;
  }
};

}  // namespace BT::detail
