// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Bytes from the tick thread to a writer thread, in fixed-size chunks.
//
// A single vector is copied whenever it grows: if the writer falls behind
// (a slow disk, or a scheduler that starves it, as valgrind's does), every
// growth copies the whole backlog on the tick thread. Here a full chunk is
// only linked into a list (RecordQueue does so for typed records); the writer hands
// written chunks back for reuse, so a steady state allocates nothing and a deeper backlog
// than ever before costs one allocation per chunk, never a copy. A 64 KiB chunk
// holds about 8,000 of FileLogger2's staged changes (loggers/staged_transitions.h).
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <vector>

#include "behaviortree_cpp/utils/entry_mutex.h"
#include "loggers/chunk_lists.h"

namespace BT::detail {

class ChunkQueue {
 public:
  static constexpr size_t kChunkBytes = 64 * 1024;

  // Two chunks ready, and room in the lists: a writer that keeps up (drains
  // before 128 KiB pile up) never makes the tick thread allocate.
  ChunkQueue() {
    full_.reserve(kListRoom);
    taken_.reserve(kListRoom);
    spare_.reserve(kListRoom);
    for (int i = 0; i < 2; i++) {
      spare_.emplace_back(new Chunk);
    }
  }

  /// Appends up to `max_bytes` (at most kChunkBytes) in one critical
  /// section: `fill(out)` writes them at `out` and returns how many it wrote.
  template <typename Fill>
  void push(size_t max_bytes, Fill&& fill) {
    if (max_bytes > kChunkBytes) {
      throw std::length_error("ChunkQueue::push: more than one chunk at once");
    }
    std::lock_guard<EntryMutex> lock(mutex_);
    if (!current_ || current_->size + max_bytes > kChunkBytes) {
      startChunk();
    }
    current_->size += fill(current_->bytes + current_->size);
  }

  /// Writer side: calls `write(bytes, size)` for everything queued, in
  /// order, outside the lock. One drain at a time. A drain that throws (out
  /// of memory; or `write`) leaves what it did not write queued, in order,
  /// for the next one: a chunk once written is emptied, so none is written
  /// twice.
  template <typename Write>
  void drain(Write&& write) {
    {
      std::lock_guard<EntryMutex> lock(mutex_);
      takeFullChunks(taken_, full_);  // shells left by a failure are null, skipped below
      if (current_ && current_->size > 0) {
        taken_.push_back(std::move(current_));
      }
    }
    for (const auto& chunk : taken_) {
      if (chunk && chunk->size > 0) {
        write(chunk->bytes, chunk->size);
        chunk->size = 0;
      }
    }
    // Every chunk is kept for reuse: the queue holds on to its largest
    // backlog, as a vector keeps its capacity, so a writer that is always
    // the same distance behind makes the tick thread allocate nothing.
    std::lock_guard<EntryMutex> lock(mutex_);
    for (auto& chunk : taken_) {
      if (chunk) {
        try {
          spare_.push_back(std::move(chunk));
        } catch (const std::bad_alloc&) {  // NOLINT(bugprone-empty-catch): freed below
        }
      }
    }
    taken_.clear();
  }

 private:
  struct Chunk {
    size_t size = 0;
    unsigned char bytes[kChunkBytes];  // left uninitialised: written before read
  };
  static constexpr size_t kListRoom = 16;

  void startChunk() {
    if (current_) {
      full_.push_back(std::move(current_));
    }
    if (!spare_.empty()) {
      current_ = std::move(spare_.back());
      spare_.pop_back();
    } else {
      current_.reset(new Chunk);  // default-initialised: no 64 KiB memset
    }
  }

  EntryMutex mutex_;
  std::unique_ptr<Chunk> current_;
  std::vector<std::unique_ptr<Chunk>> full_;
  std::vector<std::unique_ptr<Chunk>> spare_;
  std::vector<std::unique_ptr<Chunk>> taken_;  // drain() only
};

}  // namespace BT::detail
