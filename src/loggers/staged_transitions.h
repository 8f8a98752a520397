// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// FileLogger2's queue holds changes as the tick recorded them, not as
// .btlog records: the tick thread copies each change (node, raw stamp, UID,
// status), and the writer thread checks the node, converts the stamp to the
// record's µs offset and packs the 9-byte record. Turning a TSC count into
// µs and packing cost twice what the copy does, and the writer thread is
// there to take work off the tick.
//
// A push is one StagedBatch followed by its `count` StagedTransitions (in
// one chunk of the queue: ChunkQueue::push never splits a push).
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

struct StagedBatch {
  uint32_t count;       // StagedTransitions that follow
  uint32_t tsc_counts;  // 1: `time` is a TSC count, read with the scale below
  uint64_t base_tsc;    // the batch's TransitionStamps
  int64_t base_ns;
  uint64_t mult;
};

struct StagedTransition {
  const TreeNode* node;  // compared with the logger's table, never dereferenced
  int64_t time;          // a TSC count, or the Duration since the clock's epoch
  uint16_t uid;
  uint8_t status;
};

static_assert(sizeof(StagedBatch) % alignof(StagedTransition) == 0,
              "transitions follow their batch header");
static_assert(std::is_same_v<TimePoint::duration, Duration>,
              "a staged time is a Duration count");

inline StagedBatch stagedBatchOf(const TransitionStamps& stamps) {
  return {0, stamps.tsc_counts ? 1u : 0u, stamps.base_tsc, stamps.base_ns, stamps.mult};
}

inline TransitionStamps stampsOf(const StagedBatch& batch) {
  TransitionStamps stamps;
  stamps.tsc_counts = batch.tsc_counts != 0;
  stamps.base_tsc = batch.base_tsc;
  stamps.base_ns = batch.base_ns;
  stamps.mult = batch.mult;
  return stamps;
}

// The queue's bytes are only ever copied in and out (memcpy), so they need
// no particular alignment and no object lives in them.
template <typename T>
inline unsigned char* putStaged(unsigned char* out, const T& value) {
  std::memcpy(out, &value, sizeof value);
  return out + sizeof value;
}

template <typename T>
inline const unsigned char* takeStaged(const unsigned char* in, T& value) {
  std::memcpy(&value, in, sizeof value);
  return in + sizeof value;
}

}  // namespace BT::detail
