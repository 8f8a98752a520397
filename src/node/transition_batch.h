// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Status changes of one tree kept during a tick and handed to the observers
// that take them in batches (StatusObserver::batchesTransitions()).
//
// A live notification costs ~140 instructions per change (grace-period
// counter, observer list, two virtual calls, the logger's filters); a
// recorded one is a time stamp and three stores, and the observer's own
// work then runs in one loop per batch. Only the tick thread records, and
// only inside Tree::tick*(): a RecordingScope (node/tree_context.h) marks
// that window, and the batch is delivered before the tick pass returns,
// before any live notification of the same tree (so every observer sees one
// order), and when an observer asks for it (TreeObserver::getStatistics(),
// FileLogger2::flush(), a detach).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "behaviortree_cpp/tree_node.h"
#include "util/clock.h"
#include "util/fast_clock.h"

namespace BT::detail {

class TreeContext;
struct ObserverList;

class TransitionBatch {
 public:
  static constexpr uint32_t kCapacity = 256;  // delivered early when full

  explicit TransitionBatch(TreeContext& owner) : owner_(owner) {}
  ~TransitionBatch();
  TransitionBatch(const TransitionBatch&) = delete;
  TransitionBatch& operator=(const TransitionBatch&) = delete;

  /// Observers that may take batches, whatever node they watch. Attach and
  /// detach are safe while another thread ticks (same grace period as the
  /// nodes' lists).
  void addObserver(StatusObserver* observer);
  void removeObserver(StatusObserver* observer);  // never throws (destructors call it)
  bool hasObservers() const noexcept {
    // Acquire: what addObserver() did before publishing (the buffer) is
    // visible to the tick that starts recording.
    return observers_.load(std::memory_order_acquire) != nullptr;
  }
  /// The observers registered now (a copy, for Tree::setClock).
  std::vector<StatusObserver*> observers() const;
  /// Whether `observer` receives this tree's batches. Call inside a
  /// NotificationScope of this tree (the list may be replaced meanwhile).
  bool contains(const StatusObserver* observer) const;

  /// Called when a tick starts recording (the batch is empty then): with
  /// the default clock, records keep the raw TSC, and the observers get the
  /// scale that turns it into time (TransitionStamps).
  void beginRecording() noexcept;

  inline __attribute__((always_inline)) void record(const TreeNode& node, NodeStatus prev, NodeStatus status) noexcept {
    static_assert(sizeof(TimePoint) == sizeof(uint64_t));
    if (!recordFast(node, prev, status, [](TimePoint& stamp) {
          storeTsc(&stamp);  // the raw count (see beginRecording)
        })) {
      recordSlow(node, prev, status);
    }
  }
  /// record() for the changes of one reset sweep (InlineTick::resetChildren),
  /// which share one time stamp: `stamp` is 0 until the sweep's first record
  /// reads the TSC. Reading it costs more than the rest of a record in wall
  /// time (≈25 cycles), and the changes of a sweep are made together. A
  /// record that cannot use the shared stamp (full batch, another clock)
  /// sets it back to 0. The caller must do the same whenever the sweep makes
  /// a change that is not recorded here (a halt, a live notification): that
  /// change is stamped later, and stamps must never go backwards.
  void recordInSweep(const TreeNode& node, NodeStatus prev, NodeStatus status,
                     uint64_t& stamp) noexcept {
    if (!recordFast(node, prev, status, [&stamp](TimePoint& slot_stamp) {
          if (stamp == 0) {
            stamp = readTsc();
          }
          slot_stamp = TimePoint(TimePoint::duration(static_cast<int64_t>(stamp)));
        })) {
      stamp = 0;
      recordSlow(node, prev, status);
    }
  }
  bool empty() const noexcept { return next_ == first_; }

  /// Hands the recorded changes to the observers and forgets them. Tick
  /// thread only. Never throws (an observer's exception is dropped: the
  /// tick that made these changes may be unwinding already).
  void deliver() noexcept;

 private:
  /// The record of the common case (raw TSC stamps, room left): a cursor
  /// rather than a count, so no index arithmetic per change. False when the
  /// slow path must record instead.
  template <typename WriteStamp>
  inline __attribute__((always_inline)) bool recordFast(const TreeNode& node,
                                                         NodeStatus prev, NodeStatus status,
                                                         WriteStamp&& write_stamp) noexcept {
    Transition* slot = next_;
    if (__builtin_expect(slot < fast_end_, 1)) {
      slot->node = &node;
      write_stamp(slot->timestamp);
      slot->prev = prev;
      slot->status = status;
      next_ = slot + 1;
      return true;
    }
    return false;
  }

  void recordSlow(const TreeNode& node, NodeStatus prev, NodeStatus status) noexcept;
  // Sets or clears the owner's TreeContext::kBatchObservers after an edit.
  void publishObserverPresence();

  TreeContext& owner_;
  std::atomic<const ObserverList*> observers_{nullptr};
  std::unique_ptr<Transition[]> slots_;  // allocated with the first observer
  // The tick thread's view of slots_ (taken by beginRecording, so it never
  // reads slots_ while another thread attaches the first observer).
  Transition* first_ = nullptr;
  Transition* next_ = nullptr;      // where the next change goes
  // first_ + kCapacity when raw_tsc_, else first_: one test in record().
  Transition* fast_end_ = nullptr;
  bool raw_tsc_ = false;           // slots hold TSC values (see beginRecording)
  int64_t wall_offset_ns_ = 0;     // SteadyClock's offset, for raw_tsc_
};

/// The tree whose tick runs on this thread and records (or null).
extern __thread TreeContext* t_recording_context __attribute__((tls_model("initial-exec")));
class RecordingScope;
/// The innermost RecordingScope of this thread (see node/tree_context.h).
extern __thread const RecordingScope* t_recording_scope
    __attribute__((tls_model("initial-exec")));

}  // namespace BT::detail
