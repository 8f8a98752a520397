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
// the arena is freed with the last block. That copy is a counted pointer to
// the arena (8 bytes) rather than a shared_ptr (16): the block of every node
// is 8 bytes smaller. Nothing else changes: as with the
// unique_ptr<TreeNode> conversion (and in 4.x), the pointer is a TreeNode*
// when the shared_ptr is made, so a derived class's enable_shared_from_this
// is not set up either way.
#pragma once

#include <atomic>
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
  /// (their (sub)tree's config fields, the tree's manifests). By the builder,
  /// or by the tree when it is destroyed: one owner at a time, never while
  /// the arena may be freed (the caller owns it).
  template <typename T>
  T& keep(std::shared_ptr<T> object) {
    T& kept = *object;
    kept_.push_back(std::move(object));
    return kept;
  }

  /// Another owner (the Tree, beside the nodes' control blocks): the arena
  /// is freed when the last one drops it, on any thread.
  static void addOwner(NodeBlockArena* arena) noexcept { acquire(arena); }
  static void dropOwner(NodeBlockArena* arena) noexcept { release(arena); }

 private:
  struct alignas(kAlign) Unit {
    unsigned char bytes[kAlign];
  };
  template <typename T>
  friend class NodeBlockAllocator;
  friend class NodeBlockArenaRef;

  ChunkArena<Unit, 16384 / sizeof(Unit)> units_;
  std::vector<std::shared_ptr<const void>> kept_;
  // Owners: the builder's NodeBlockArenaRef and every allocator copy (each
  // control block holds one). Any thread may drop the last one.
  std::atomic<size_t> owners_{0};

  static void acquire(NodeBlockArena* arena) noexcept {
    arena->owners_.fetch_add(1, std::memory_order_relaxed);
  }
  static void release(NodeBlockArena* arena) noexcept {
    if (arena->owners_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      delete arena;
    }
  }
};

/// The builder's ownership of a new arena.
class NodeBlockArenaRef {
 public:
  NodeBlockArenaRef() : arena_(new NodeBlockArena()) { NodeBlockArena::acquire(arena_); }
  ~NodeBlockArenaRef() { NodeBlockArena::release(arena_); }
  NodeBlockArenaRef(const NodeBlockArenaRef&) = delete;
  NodeBlockArenaRef& operator=(const NodeBlockArenaRef&) = delete;
  NodeBlockArena* get() const noexcept { return arena_; }
  NodeBlockArena* operator->() const noexcept { return arena_; }

 private:
  NodeBlockArena* arena_;
};

template <typename T>
class NodeBlockAllocator {
 public:
  using value_type = T;

  explicit NodeBlockAllocator(const NodeBlockArenaRef& arena) noexcept
      : arena_(arena.get()) {
    NodeBlockArena::acquire(arena_);
  }
  NodeBlockAllocator(const NodeBlockAllocator& other) noexcept : arena_(other.arena_) {
    NodeBlockArena::acquire(arena_);
  }
  template <typename U>
  NodeBlockAllocator(const NodeBlockAllocator<U>& other) noexcept  // NOLINT: rebinding
      : arena_(other.arena()) {
    NodeBlockArena::acquire(arena_);
  }
  NodeBlockAllocator& operator=(const NodeBlockAllocator&) = delete;
  ~NodeBlockAllocator() { NodeBlockArena::release(arena_); }

  T* allocate(size_t count) {
    static_assert(alignof(T) <= NodeBlockArena::kAlign, "the arena aligns to a pointer");
    return static_cast<T*>(arena_->allocate(count * sizeof(T)));
  }
  void deallocate(T* /*block*/, size_t /*count*/) noexcept {}  // freed with the arena

  NodeBlockArena* arena() const noexcept { return arena_; }

  template <typename U>
  bool operator==(const NodeBlockAllocator<U>& other) const noexcept {
    return arena_ == other.arena();
  }
  template <typename U>
  bool operator!=(const NodeBlockAllocator<U>& other) const noexcept {
    return arena_ != other.arena();
  }

 private:
  NodeBlockArena* arena_;
};

}  // namespace BT::detail
