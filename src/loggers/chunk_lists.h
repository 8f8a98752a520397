// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The step the writer-side queues (RecordQueue, ChunkQueue) share when they
// take the full chunks: it keeps their order across a take that failed.
#pragma once

#include <utility>
#include <vector>

namespace BT::detail {

/// Under the queue's lock: the full chunks join what the writer takes, after
/// those a failed take left there (out of memory), in order. Moved one by
/// one: a failure here leaves moved-from shells in `full`, before the chunks
/// not moved, and the next call goes on from there.
template <typename Chunk>
void takeFullChunks(std::vector<Chunk>& taken, std::vector<Chunk>& full) {
  if (taken.empty()) {
    taken.swap(full);
    return;
  }
  for (auto& chunk : full) {
    taken.push_back(std::move(chunk));
  }
  full.clear();
}

}  // namespace BT::detail
