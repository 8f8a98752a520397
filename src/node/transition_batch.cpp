// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "node/transition_batch.h"

#include <algorithm>

#include "node/observer_list.h"
#include "node/transition_stamps.h"
#include "node/tree_context.h"
#include "util/tick_time.h"

namespace BT::detail {

__thread TreeContext* t_recording_context __attribute__((tls_model("initial-exec"))) =
    nullptr;
__thread const RecordingScope* t_recording_scope
    __attribute__((tls_model("initial-exec"))) = nullptr;

TransitionBatch::~TransitionBatch() { delete observers_.exchange(nullptr); }

void TransitionBatch::addObserver(StatusObserver* observer) {
  {
    // The buffer exists before any node can record into it: a node records
    // only after its own list (stored after this) shows the observer.
    std::lock_guard<std::mutex> lock(g_observer_edit_mutex);
    if (!slots_) {
      slots_ = std::make_unique<Transition[]>(kCapacity);
    }
  }
  editObserverList(observers_, owner_, [observer](auto& list) {
    if (std::find(list.begin(), list.end(), observer) == list.end()) {
      list.push_back(observer);
    }
  });
  publishObserverPresence();
}

void TransitionBatch::publishObserverPresence() {
  // Under the edit lock, from the list as it is now: of two edits racing,
  // the last to get here writes the final state (not a stale one).
  std::lock_guard<std::mutex> lock(g_observer_edit_mutex);
  if (observers_.load(std::memory_order_acquire) != nullptr) {
    owner_.tick_attention.fetch_or(TreeContext::kBatchObservers, std::memory_order_release);
  } else {
    owner_.tick_attention.fetch_and(static_cast<uint8_t>(~TreeContext::kBatchObservers),
                                    std::memory_order_release);
  }
}

std::vector<StatusObserver*> TransitionBatch::observers() const {
  std::lock_guard<std::mutex> lock(g_observer_edit_mutex);
  const ObserverList* list = observers_.load(std::memory_order_acquire);
  return list != nullptr ? list->snapshot() : std::vector<StatusObserver*>{};
}

bool TransitionBatch::contains(const StatusObserver* observer) const {
  const ObserverList* list = observers_.load(std::memory_order_seq_cst);
  return list != nullptr && list->contains(observer);
}

void TransitionBatch::removeObserver(StatusObserver* observer) {
  removeFromObserverList(observers_, owner_, observer);  // never throws
  publishObserverPresence();
}

void TransitionBatch::beginRecording() noexcept {
  if (next_ != first_) {
    return;  // a nested tick of the same tree: keep the current stamps
  }
  // hasObservers() (acquire) was true: slots_ is allocated and visible.
  first_ = slots_.get();
  next_ = first_;
  raw_tsc_ = owner_.clockIsSteady() && tscReady();
  fast_end_ = raw_tsc_ ? first_ + kCapacity : first_;
  if (raw_tsc_) {
    wall_offset_ns_ = static_cast<const SteadyClock&>(owner_.clock()).wallOffset().count();
  }
}

void TransitionBatch::recordSlow(const TreeNode& node, NodeStatus prev,
                                 NodeStatus status) noexcept {
  if (next_ == first_ + kCapacity) {
    deliver();
  }
  const TimePoint timestamp =
      raw_tsc_ ? TimePoint(TimePoint::duration(static_cast<int64_t>(readTsc())))
               : observerTimePoint(owner_.clock());
  *next_++ = Transition{&node, timestamp, prev, status};
}

TimePoint transitionTime(const TransitionStamps& stamps,
                         const Transition& transition) noexcept {
  return TimePoint(timeOf(stamps, transition));
}

void TransitionBatch::deliver() noexcept {
  // Reset first: an observer that asks for a delivery from inside its own
  // onTransitions() (a getStatistics() call) finds nothing left to deliver.
  const auto count = static_cast<size_t>(next_ - first_);
  next_ = first_;
  // The observers convert the raw counts they use (node/transition_stamps.h).
  TransitionStamps stamps;
  stamps.context = &owner_;
  if (raw_tsc_) {
    const TscScale& scale = g_tsc_scale;
    stamps.tsc_counts = true;
    stamps.base_tsc = scale.base_tsc;
    stamps.base_ns = scale.base_ns + wall_offset_ns_;
    stamps.mult = scale.mult;
  }
  NotificationScope scope(owner_);
  const ObserverList* list = observers_.load(std::memory_order_seq_cst);
  if (list == nullptr) {
    return;
  }
  callEachObserver(*list, observers_, [&](StatusObserver* observer) {
    try {
      observer->onTransitions(first_, count, stamps);
    } catch (...) {  // NOLINT(bugprone-empty-catch): see deliver()'s contract
    }
  });
}

}  // namespace BT::detail
