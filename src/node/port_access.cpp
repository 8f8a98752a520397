// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Ports of a node: resolution when the tree is built, and the general
// (unresolved) paths of getInput / setOutput.
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "behaviortree_cpp/tree_node.h"
#include "node/building_node.h"
#include "node/known_ports.h"
#include "util/node_block_arena.h"
#include "util/strings.h"
#include "types/entry_read.h"

namespace BT {

namespace detail {
bool parseWholeInt(StringView text, int64_t& out) noexcept {
  if (text.empty()) {
    return false;
  }
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

void throwEnumOutOfRange(const std::string& text, int64_t number, const std::type_info& type) {
  throw RuntimeError(StrCat("Can't convert string [", shownInMessage(text), "] to enum [",
                            demangle(type), "]: ", std::to_string(number),
                            " is outside the range of its underlying type"));
}
}  // namespace detail

namespace {
// "{key}" -> "key", for text already trimmed. Shared by isBlackboardPointer
// and remappedKey; the latter runs twice per port of every node built and
// would otherwise call the former through the library's exported symbol.
inline bool insideBraces(StringView trimmed, StringView* inside) noexcept {
  if (trimmed.size() < 3 || trimmed.front() != '{' || trimmed.back() != '}') {
    return false;
  }
  if (inside != nullptr) {
    *inside = trimmed.substr(1, trimmed.size() - 2);
  }
  return true;
}
}  // namespace

bool TreeNode::isBlackboardPointer(StringView str, StringView* stripped_pointer) {
  return insideBraces(detail::trim(str), stripped_pointer);
}

StringView TreeNode::stripBlackboardPointer(StringView str) {
  StringView out;
  return isBlackboardPointer(str, &out) ? out : StringView();
}

bool detail::remappedKey(StringView port_name, StringView raw, StringView& key) noexcept {
  // (A length-and-byte test: comparing with a literal calls memcmp.)
  const auto is_equals_sign = [](StringView text) { return text.size() == 1 && text[0] == '='; };
  const StringView trimmed = detail::trim(raw);
  if (insideBraces(trimmed, &key)) {
    if (is_equals_sign(key)) {  // "{=}": the port's own name
      key = port_name;
    }
    return true;
  }
  if (is_equals_sign(trimmed)) {
    key = port_name;
    return true;
  }
  return false;
}

void TreeNode::checkSetOutputOfAny(StringView key) const {
  const TreeNodeManifest* manifest = configManifest();
  if (manifest == nullptr) {
    return;
  }
  auto it = manifest->ports.find(std::string(key));
  if (it == manifest->ports.end() || it->second.type() == typeid(Any) ||
      it->second.type() == typeid(AnyTypeAllowed)) {
    return;
  }
  // The steps before this check decide first (04 §4.1): no blackboard, a key
  // that is not an output port and a literal are errors setOutput returns,
  // and "{=}" (or "=") is written as given.
  StringView text;
  if (!configBlackboard() || !portText(key, false, text)) {
    return;
  }
  const StringView trimmed = detail::trim(text);
  if (trimmed == "=" || trimmed == "{=}" || !insideBraces(trimmed, nullptr)) {
    return;
  }
  throw LogicError(
      "setOutput<Any> is not allowed, unless the port was declared using OutputPort<Any>");
}

Expected<StringView> TreeNode::getRemappedKey(StringView port_name, StringView remapped_port) {
  StringView key;
  if (detail::remappedKey(port_name, remapped_port, key)) {
    return key;
  }
  return nonstd::make_unexpected(std::string("Not a blackboard pointer"));
}

StringView TreeNode::getRawPortValue(const std::string& key) const {
  StringView text;
  if (portText(key, true, text) || portText(key, false, text)) {
    return text;
  }
  throw std::logic_error(StrCat("[", key, "] not found"));
}

void TreeNode::modifyPortsRemapping(const PortsRemapping& new_remapping) {
  NodeConfig& config = this->config();
  for (const auto& [port, value] : new_remapping) {
    if (auto it = config.input_ports.find(port); it != config.input_ports.end()) {
      it->second = value;
    }
    if (auto it = config.output_ports.find(port); it != config.output_ports.end()) {
      it->second = value;
    }
  }
  if (!port_slots_.empty()) {
    resolvePorts();
  }
}

std::string TreeNode::portError(StringView what, StringView key) const {
  return StrCat("getInput() of node '", fullPath(), "' failed because ", what, ": [", key,
                "]");
}

Expected<StringView> TreeNode::rawInputText(StringView key, const Any** default_any) const {
  StringView text;
  if (portText(key, true, text)) {
    return text;
  }
  const TreeNodeManifest* manifest = configManifest();
  if (manifest == nullptr) {
    return nonstd::make_unexpected(
        portError("the manifest is nullptr (WTF?) and the key", key) + " is missing");
  }
  auto port = manifest->ports.find(std::string(key));
  if (port == manifest->ports.end()) {
    return nonstd::make_unexpected(portError("the manifest doesn't contain the key", key));
  }
  const Any& default_value = port->second.defaultValue();
  if (default_value.empty()) {
    return nonstd::make_unexpected(
        portError("nor the manifest or the XML contain the key", key));
  }
  if (default_value.isString()) {
    return StringView(default_value.rawString());
  }
  *default_any = &default_value;
  return StringView();
}

std::shared_ptr<Blackboard::Entry> TreeNode::lookupEntry(StringView port,
                                                         StringView bb_key) const {
  Blackboard::Ptr owner;
  uint64_t epoch = 0;
  auto entry = configBlackboard()->getEntryWithOwner(std::string(bb_key), &owner, &epoch);
  if (entry) {
    // The entry exists now: later reads and writes of this port take the
    // resolved path. Only the slots of this port that name that entry: an
    // output port read with getInput() reads its manifest default ({dflt}),
    // and caching that entry in the output slot of {real} sent every later
    // setOutput() to dflt.
    for (auto& slot : port_slots_) {
      if (slot.name == port && slot.mode == detail::PortSlot::Mode::ENTRY &&
          slot.key == bb_key) {
        slot.ref.entry = entry;
        slot.ref.owner = owner;
        slot.ref.epoch = epoch;
      }
    }
  }
  return entry;
}

char* detail::PortSlots::reset(NodeBlockArena* arena, size_t capacity, size_t text_bytes) {
  static_assert(alignof(PortSlot) <= NodeBlockArena::kAlign,
                "the arena aligns to a pointer");
  static_assert(alignof(PortSlot) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
  for (PortSlot& slot : *this) {
    slot.~PortSlot();
  }
  if (data_ != nullptr && on_heap_) {
    ::operator delete(static_cast<void*>(data_));
  }  // (arena memory goes with the arena)
  data_ = nullptr;
  size_ = 0;
  capacity_ = 0;
  on_heap_ = arena == nullptr;
  if (capacity > 0x7FFFFFFF) {
    throw LogicError("PortSlots: too many ports");
  }
  const size_t bytes = capacity * sizeof(PortSlot) + text_bytes;
  if (bytes == 0) {
    return nullptr;
  }
  // One block: the slots, then their texts.
  char* block = static_cast<char*>(arena != nullptr ? arena->allocate(bytes)
                                                    : ::operator new(bytes));
  capacity_ = static_cast<uint32_t>(capacity);
  data_ = reinterpret_cast<PortSlot*>(block);
  return text_bytes > 0 ? block + capacity * sizeof(PortSlot) : nullptr;
}

void detail::PortSlots::push_back(PortSlot&& slot) {
  if (size_ == capacity_) {  // resolvePorts() counts the slots it makes
    throw LogicError("PortSlots: more slots than reserved");
  }
  new (data_ + size_) PortSlot(std::move(slot));
  size_++;
}

void TreeNode::resolvePorts() {
  resolvePorts(detail::KnownPorts{});
}

void TreeNode::resolvePorts(const detail::KnownPorts& known_ports) {
  // Slots re-resolved after the build (modifyPortsRemapping) go to the heap
  // (known_ports.arena is null then): the tree's arena belongs to the
  // thread that built it.
  //
  // The ports come from the node's NodeConfig, or, for a node the builder is
  // building that keeps no NodeConfig (node/building_node.h), from the
  // builder's, which serves the next node. Either way the slots keep copies
  // of the texts: a node may change its own NodeConfig's port maps after it
  // was built (views into them dangled then).
  const NodeConfig* source = config_.load(std::memory_order_acquire);
  if (source == nullptr) {
    source = detail::buildingConfigOf(this);
    if (source == nullptr || known_ports.arena == nullptr) {
      source = &config();
    }
  }
  const NodeConfig& ports = *source;
  const auto needs_default_slot = [&ports](const std::string& name,
                                           const PortInfo& info) {
    return info.direction() != PortDirection::OUTPUT && !info.defaultValue().empty() &&
           !info.defaultValue().isString() && ports.input_ports.count(name) == 0;
  };
  size_t defaults = 0;
  if (ports.manifest != nullptr) {
    for (const auto& [name, info] : ports.manifest->ports) {
      defaults += needs_default_slot(name, info) ? 1 : 0;
    }
  }
  size_t text_bytes = 0;
  for (const PortsRemapping* map : {&ports.input_ports, &ports.output_ports}) {
    for (const auto& [name, raw] : *map) {
      text_bytes += name.size() + raw.size();
    }
  }
  char* texts = port_slots_.reset(
      known_ports.arena, ports.input_ports.size() + ports.output_ports.size() + defaults,
      text_bytes);
  const auto keep = [&texts](const std::string& text) -> StringView {
    if (text.empty()) {
      return StringView();  // not a view into a config that may change
    }
    char* copy = texts;
    std::memcpy(copy, text.data(), text.size());
    texts += text.size();
    return StringView(copy, text.size());
  };
  // The builder's knowledge holds for the manifest and blackboard it used.
  const detail::KnownPorts* known =
      known_ports.ports != nullptr && known_ports.manifest == ports.manifest &&
              known_ports.blackboard == ports.blackboard.get()
          ? &known_ports
          : nullptr;
  const auto declared = [&ports](const std::string& name) -> const PortInfo* {
    if (ports.manifest == nullptr) {
      return nullptr;
    }
    auto it = ports.manifest->ports.find(name);
    return it == ports.manifest->ports.end() ? nullptr : &it->second;
  };
  const auto add = [&](const std::string& name, const std::string& raw, bool is_input) {
    // An in/out port appears in both maps: its output finds the slot its
    // input made. The inputs' names are the keys of one map, so only an
    // output looks (a SubTree has as many inputs as its element has
    // remapping attributes, and a search for each made 80,000 of them take
    // seconds; its outputs are none). An output remapped elsewhere than its
    // input (a node's constructor or builder edited output_ports) gets a
    // slot of its own: findSlot() finds the input's, so its writes take the
    // slow path, which writes the output's entry (it wrote the input's).
    if (!is_input) {
      for (auto& slot : port_slots_) {
        if (slot.name == name) {
          if (slot.raw != StringView(raw)) {
            break;
          }
          slot.is_output = true;
          slot.updateEntryAccess();
          return;
        }
      }
    }
    detail::KnownPort* hint = known != nullptr ? known->find(name, raw) : nullptr;
    const StringView kept_name = keep(name);
    const StringView kept_raw = keep(raw);
    StringView key;
    const bool is_entry = detail::remappedKey(kept_name, kept_raw, key);
    detail::PortSlot slot(is_entry ? detail::PortSlot::Mode::ENTRY
                                   : detail::PortSlot::Mode::LITERAL);
    slot.name = kept_name;
    slot.raw = kept_raw;
    slot.key = key;
    slot.is_input = is_input;
    slot.is_output = !is_input;
    slot.updateEntryAccess();
    slot.info = hint != nullptr ? hint->info : declared(name);
    if (is_entry) {
      if (hint != nullptr && hint->entry) {
        slot.ref.entry = std::move(hint->entry);
        slot.ref.owner = std::move(hint->owner);
        // The epoch of the lookup: a change since then re-resolves the
        // slot on its first use, as for any change after the build.
        slot.ref.epoch = hint->epoch;
      } else if (ports.blackboard) {
        Blackboard::Ptr owner;
        uint64_t epoch = 0;
        slot.ref.entry =
            ports.blackboard->getEntryWithOwner(std::string(slot.key), &owner, &epoch);
        if (slot.ref.entry) {
          slot.ref.owner = owner;
          slot.ref.epoch = epoch;
        }
      }
    } else if (slot.info != nullptr && slot.info->isStronglyTyped() &&
               slot.info->converter()) {
      // A literal of a typed port is converted once, here.
      try {
        slot.literal.cache = slot.info->converter()(raw);
        slot.literal.cache_type = slot.info->type();
      } catch (std::exception& err) {
        // Only the XML's own text is checked (05 §6): the port's default text
        // may be one its converter cannot read (a "json:..." default of a
        // type whose convertFromString splits fields), and the tree is built
        // all the same; the default value itself is used.
        // (The builder copies only a non-empty default text.)
        if (raw.empty() || raw != slot.info->defaultValueString()) {
          throw LogicError("The port with name \"", name, "\" and value \"", detail::shownInMessage(raw),
                           "\" can not be converted to ", slot.info->typeName(), ": ",
                           err.what());
        }
        const Any& fallback = slot.info->defaultValue();
        if (!fallback.empty() && fallback.type() == slot.info->type()) {
          slot.literal.cache = fallback;
          slot.literal.cache_type = slot.info->type();
        }
      }
    } else if (slot.info != nullptr && !raw.empty() &&
               raw == slot.info->defaultValueString()) {
      // A port with no converter (an enum, 04 §1.1) left out of the XML:
      // its default text is the value's JSON ("json:2" for Color::Green),
      // which nothing reads back; the default value itself is used, as for
      // the typed ports above.
      const Any& fallback = slot.info->defaultValue();
      if (!fallback.empty() && !fallback.isString() &&
          fallback.type() == slot.info->type()) {
        slot.literal.cache = fallback;
        slot.literal.cache_type = slot.info->type();
      }
    }
    port_slots_.push_back(std::move(slot));
  };
  for (const auto& [name, raw] : ports.input_ports) {
    add(name, raw, true);
  }
  for (const auto& [name, raw] : ports.output_ports) {
    add(name, raw, false);
  }
  if (defaults > 0) {
    for (const auto& [name, info] : ports.manifest->ports) {
      if (!needs_default_slot(name, info)) {
        continue;
      }
      detail::PortSlot slot(detail::PortSlot::Mode::DEFAULT_VALUE);
      slot.name = name;
      slot.is_input = true;
      slot.info = &info;
      slot.literal.cache = info.defaultValue();
      port_slots_.push_back(std::move(slot));
    }
  }
}

Result TreeNode::writeOutputSlow(StringView key, Any&& value, const std::type_index& type,
                                 detail::WriteOrigin origin, TypeInfo (*make_info)(),
                                 bool /*is_any*/) {
  const Blackboard::Ptr& blackboard = configBlackboard();
  if (!blackboard) {
    return nonstd::make_unexpected(std::string(
        "setOutput() failed: trying to access a Blackboard(BB) entry, but BB is invalid"));
  }
  StringView text;
  if (!portText(key, false, text)) {
    return nonstd::make_unexpected(StrCat(
        "setOutput() failed: NodeConfig::output_ports does not contain the key: [", key, "]"));
  }
  auto remapped = getRemappedKey(key, text);
  if (!remapped) {
    return nonstd::make_unexpected(std::string("setOutput requires a blackboard pointer. Use {}"));
  }
  blackboard->setValue(std::string(*remapped), std::move(value), type, origin,
                               make_info);
  lookupEntry(key, *remapped);  // resolve the port for the next writes
  return {};
}

AnyPtrLocked TreeNode::getLockedPortContent(const std::string& key) {
  const StringView raw = getRawPortValue(key);
  auto remapped = getRemappedKey(key, raw);
  const Blackboard::Ptr& blackboard = configBlackboard();
  if (!remapped || !blackboard) {
    return {};
  }
  const std::string bb_key(*remapped);
  auto entry = blackboard->getEntry(bb_key);
  if (!entry) {
    TypeInfo info;
    if (const TreeNodeManifest* manifest = configManifest()) {
      if (auto port = manifest->ports.find(key); port != manifest->ports.end()) {
        info = port->second;
      }
    }
    entry = blackboard->createEntryImpl(bb_key, info);
  }
  return detail::lockedValue(std::move(entry));
}

}  // namespace BT
