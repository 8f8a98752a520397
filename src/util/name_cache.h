// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A small map from a name to what was worked out about it, for the
// per-element lookups of loading and building a tree: the same dozen node
// type names come back thousands of times. std::unordered_map<std::string>
// costs a std::string per query and libstdc++'s byte-wise hash (about 45
// instructions for a ten-letter name); this reads a name eight bytes at a
// time and compares bytes only on a hash match.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace BT::detail {

/// Every byte of the name counts: families of long generated names
/// ("Subtree_0001_Behavior", ...) differ only in their middle.
struct NameHash {
  uint64_t operator()(std::string_view name) const noexcept {
    const size_t size = name.size();
    const char* bytes = name.data();
    uint64_t hash = size * 0x9E3779B97F4A7C15ULL;
    const auto mix = [&hash](uint64_t word) {
      hash = (hash ^ word) * 0xBF58476D1CE4E5B9ULL;
      hash ^= hash >> 31;
    };
    if (size < 8) {
      uint64_t word = 0;
      for (size_t i = 0; i < size; i++) {
        word = (word << 8) | static_cast<unsigned char>(bytes[i]);
      }
      mix(word);
    } else {
      uint64_t word;
      size_t at = 0;
      for (; at + 8 < size; at += 8) {
        std::memcpy(&word, bytes + at, 8);
        mix(word);
      }
      std::memcpy(&word, bytes + size - 8, 8);  // the last eight (may overlap)
      mix(word);
    }
    hash *= 0x94D049BB133111EBULL;
    return hash ^ (hash >> 29);
  }
};

/// Keys are views: the caller keeps the text they view alive as long as
/// the cache (a document's names, or strings the value owns at a stable
/// address).
template <typename Value, typename Hash = NameHash>
class NameCache {
 public:
  /// The value stored for `name`, or nullptr.
  Value* find(std::string_view name) noexcept {
    if (slots_.empty()) {
      return nullptr;
    }
    const uint64_t hash = hashOf(name);
    for (size_t i = hash & mask_;; i = (i + 1) & mask_) {
      Slot& slot = slots_[i];
      if (!slot.used) {
        return nullptr;
      }
      if (slot.hash == hash && slot.name == name) {
        return &slot.value;
      }
    }
  }

  /// Stores `value` for `name` (not present yet); returns the stored value.
  Value& insert(std::string_view name, Value value) {
    if ((count_ + 1) * 2 > slots_.size()) {
      grow();
    }
    count_++;
    return place(name, hashOf(name), std::move(value))->value;
  }

  static uint64_t hashOf(std::string_view name) noexcept { return Hash()(name); }

 private:
  struct Slot {
    std::string_view name;
    uint64_t hash = 0;
    bool used = false;
    Value value{};
  };

  Slot* place(std::string_view name, uint64_t hash, Value value) {
    size_t i = hash & mask_;
    while (slots_[i].used) {
      i = (i + 1) & mask_;
    }
    Slot& slot = slots_[i];
    slot.name = name;
    slot.hash = hash;
    slot.used = true;
    slot.value = std::move(value);
    return &slot;
  }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 32 : old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    for (Slot& slot : old) {
      if (slot.used) {
        place(slot.name, slot.hash, std::move(slot.value));
      }
    }
  }

  std::vector<Slot> slots_;  // open addressing, at most half full
  size_t mask_ = 0;
  size_t count_ = 0;
};

}  // namespace BT::detail
