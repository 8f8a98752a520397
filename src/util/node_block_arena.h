// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Where the control blocks of a built tree's shared_ptr<TreeNode>s live.
//
// Tree::Subtree::nodes holds shared_ptrs (the 4.x type), and a builder
// returns a unique_ptr, so every node needs a control block: one malloc per
// node, a tenth of the cost of creating a trivial node. The builder gives
// those shared_ptrs an allocator that carves the blocks out of one arena
// per tree. Each block keeps the arena alive through the allocator copy it
// stores, so a node a user still holds after the tree is gone stays valid;
// the arena is freed with the last block. Nothing else changes: as with the
// unique_ptr<TreeNode> conversion (and in 4.x), the pointer is a TreeNode*
// when the shared_ptr is made, so a derived class's enable_shared_from_this
// is not set up either way.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "util/chunk_arena.h"

namespace BT::detail {

class NodeBlockArena {
 public:
  /// Alignment of every block: what a pointer needs. What lives here (control
  /// blocks, port slots, texts) needs no more, and 16-byte units (max_align_t)
  /// would round a 40-byte control block up to 48.
  static constexpr size_t kAlign = alignof(void*);

  /// `bytes` aligned to kAlign. Builder thread only; never freed one by one.
  void* allocate(size_t bytes) {
    return units_.allocate((bytes + sizeof(Unit) - 1) / sizeof(Unit));
  }

  /// Keeps `object` until the arena goes: what the nodes share and point to
  /// (their (sub)tree's config fields). Builder thread only.
  template <typename T>
  const T& keep(std::shared_ptr<const T> object) {
    const T& kept = *object;
    kept_.push_back(std::move(object));
    return kept;
  }

 private:
  struct alignas(kAlign) Unit {
    unsigned char bytes[kAlign];
  };
  ChunkArena<Unit, 16384 / sizeof(Unit)> units_;
  std::vector<std::shared_ptr<const void>> kept_;
};

template <typename T>
class NodeBlockAllocator {
 public:
  using value_type = T;

  explicit NodeBlockAllocator(std::shared_ptr<NodeBlockArena> arena) noexcept
      : arena_(std::move(arena)) {}
  template <typename U>
  NodeBlockAllocator(const NodeBlockAllocator<U>& other) noexcept  // NOLINT: rebinding
      : arena_(other.arena()) {}

  T* allocate(size_t count) {
    static_assert(alignof(T) <= NodeBlockArena::kAlign, "the arena aligns to a pointer");
    return static_cast<T*>(arena_->allocate(count * sizeof(T)));
  }
  void deallocate(T* /*block*/, size_t /*count*/) noexcept {}  // freed with the arena

  const std::shared_ptr<NodeBlockArena>& arena() const noexcept { return arena_; }

  template <typename U>
  bool operator==(const NodeBlockAllocator<U>& other) const noexcept {
    return arena_ == other.arena();
  }
  template <typename U>
  bool operator!=(const NodeBlockAllocator<U>& other) const noexcept {
    return arena_ != other.arena();
  }

 private:
  std::shared_ptr<NodeBlockArena> arena_;
};

}  // namespace BT::detail
