// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// FileLogger2's queue holds changes as the tick recorded them, not as
// .btlog records: the tick thread checks the node and packs its UID, status
// and the raw stamp's offset from its group's base into 8 bytes, and the
// writer thread turns the stamp into the record's µs offset and writes the
// 9-byte record. The conversion and the packing of a record cost as much as
// the rest of the logging on the tick thread, and the writer thread is there
// to take work off the tick. 8 bytes, not a copy of the whole change: a
// 24-byte copy took fewer instructions but streamed 2.7 times the bytes of
// the records through the cache, and the tick came out slower.
//
// A push is a group: a StagedGroup followed by its `count` StagedChanges
// (ChunkQueue::push never splits a push across chunks). A new push starts
// when a stamp does not fit 32 bits from the group's base (a tick of more
// than a second, or a ManualClock moved by more than 4 s within one).
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

struct StagedGroup {
  uint32_t count;       // StagedChanges that follow
  uint32_t tsc_counts;  // 1: stamps are TSC counts, read with the scale below
  uint64_t base_tsc;    // the batch's TransitionStamps
  int64_t base_ns;
  uint64_t mult;
  int64_t base_stamp;   // a TSC count or a Duration count since the clock's epoch
};

// A change: its stamp's offset from the group's base_stamp (bits 0-31), UID
// (32-47) and status (48-55), packed by hand so that the tick thread makes
// it in a register and stores it once.
using StagedChange = uint64_t;

inline StagedChange stagedChange(uint32_t stamp_offset, uint16_t uid, NodeStatus status) {
  return uint64_t(stamp_offset) | (uint64_t(uid) << 32) |
         (uint64_t(static_cast<uint8_t>(status)) << 48);
}
inline uint32_t stampOffsetOf(StagedChange change) { return static_cast<uint32_t>(change); }
inline uint16_t uidOf(StagedChange change) { return static_cast<uint16_t>(change >> 32); }
inline NodeStatus statusOf(StagedChange change) {
  return static_cast<NodeStatus>(static_cast<uint8_t>(change >> 48));
}

static_assert(std::is_same_v<TimePoint::duration, Duration>,
              "a stamp is a Duration count when it is not a TSC count");

/// A group header for `stamps`, based at `base_stamp`, with no change yet.
inline StagedGroup stagedGroupOf(const TransitionStamps& stamps, int64_t base_stamp) {
  return {0, stamps.tsc_counts ? 1u : 0u, stamps.base_tsc, stamps.base_ns, stamps.mult,
          base_stamp};
}

inline TransitionStamps stampsOf(const StagedGroup& group) {
  TransitionStamps stamps;
  stamps.tsc_counts = group.tsc_counts != 0;
  stamps.base_tsc = group.base_tsc;
  stamps.base_ns = group.base_ns;
  stamps.mult = group.mult;
  return stamps;
}

/// `stamp - base` when it fits a StagedChange, else false.
inline bool stampOffset(int64_t stamp, int64_t base, uint32_t& offset) {
  const uint64_t difference = static_cast<uint64_t>(stamp) - static_cast<uint64_t>(base);
  if ((difference >> 32) != 0) {
    return false;  // too far, or before the base
  }
  offset = static_cast<uint32_t>(difference);
  return true;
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
