// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Storage for many small objects that live exactly as long as their owner
// (the strings, attributes and elements of an XML document): one allocation
// per chunk instead of one per object, and addresses that never change.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace BT::detail {

template <typename T, size_t kChunk>
class ChunkArena {
 public:
  /// `count` contiguous objects (default-initialised: no zeroing of chars),
  /// valid until clear() or the arena's end.
  T* allocate(size_t count) {
    if (chunks_.empty() || used_ + count > size_) {
      const size_t size = count > kChunk ? count : kChunk;
      // Nothing changes if either allocation throws.
      std::unique_ptr<T[]> chunk(new T[size]);
      chunks_.push_back(std::move(chunk));
      size_ = size;
      used_ = 0;
    }
    T* out = chunks_.back().get() + used_;
    used_ += count;
    return out;
  }

  void clear() {
    chunks_.clear();
    used_ = 0;
    size_ = 0;
  }

 private:
  std::vector<std::unique_ptr<T[]>> chunks_;
  size_t used_ = 0;  // in the last chunk
  size_t size_ = 0;  // of the last chunk
};

}  // namespace BT::detail
