// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What the nodes of one tree share: the wake-up signal of the tick loop,
// the clock and the timer thread. Tree::initialize() installs it in every
// node; nodes used outside a tree get a process-wide standalone context.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>

#include "behaviortree_cpp/tree_node.h"
#include "behaviortree_cpp/utils/wakeup_signal.hpp"
#include "node/transition_batch.h"
#include "util/clock.h"
#include "util/tick_time.h"
#include "util/timer_service.h"

namespace BT {
class TreeNode;
}

namespace BT::detail {

class TreeContext {
 public:
  explicit TreeContext(std::shared_ptr<TreeClock> clock = SteadyClock::shared(),
                       std::shared_ptr<WakeUpSignal> wake_up = nullptr);
  ~TreeContext();

  TreeContext(const TreeContext&) = delete;
  TreeContext& operator=(const TreeContext&) = delete;

  const std::shared_ptr<WakeUpSignal>& wakeUp() const { return wake_up_; }
  const TreeClock& clock() const { return *clock_; }
  /// The clock is exactly a SteadyClock (fixed for the context's lifetime).
  bool clockIsSteady() const { return clock_is_steady_; }
  const std::shared_ptr<TreeClock>& clockPtr() const { return clock_; }
  /// The time stamp of this tree's tick in progress (see TickTimeScope).
  TickTime& tickTime() { return tick_time_; }

  /// Runs `handler(false)` on the tree's timer thread after `delay` of the
  /// tree clock (the thread starts on first use). Returns the timer id
  /// (unique in the process), or 0 while the timers are stopped. Thread-safe.
  uint64_t addTimer(std::chrono::milliseconds delay, TimerService::Handler handler);

  /// Cancels a timer; when this returns its handler is not running. Thread-safe.
  void cancelTimer(uint64_t id);

  /// Stops the timer thread (pending timers are dropped) and refuses new
  /// timers. Called by ~Tree before the nodes are destroyed.
  void stopTimers();

  /// Accepts timers again (a new thread on first use). Called by ~Tree once
  /// the nodes it owned alone are gone: a node kept past its tree (a Sleep,
  /// a Delay) still has this context, and must still be able to wait.
  void resumeTimers();

  /// What the tick loop must look at before a tick, in one byte so that a
  /// tick with nothing to look at tests it once: a halt asked by
  /// Tree::requestHalt() from any thread (kHaltRequested, consumed by the
  /// tick loop), observers taking this tree's batches (kBatchObservers, set
  /// and cleared by TransitionBatch after each edit of its list: a tick that
  /// starts between the edit and the bit's update notifies that pass's
  /// changes live, one by one, instead of batched; none is lost).
  /// kObserversAttached: a node became observed (TreeNode::markObserved);
  /// the tick loop then tells the observers what changed since then that no
  /// notification told them (a completion its parent stored unnotified, the
  /// observer having been attached during that node's tick), before the
  /// next tick (Tree::tickPassRecording).
  static constexpr uint8_t kHaltRequested = 1;
  static constexpr uint8_t kBatchObservers = 2;
  static constexpr uint8_t kObserversAttached = 4;
  std::atomic<uint8_t> tick_attention{0};

  void requestHalt() noexcept {
    tick_attention.fetch_or(kHaltRequested, std::memory_order_release);
  }
  /// A halt was requested and not yet taken.
  bool haltRequested() const noexcept {
    return (tick_attention.load(std::memory_order_acquire) & kHaltRequested) != 0;
  }
  /// True once per requestHalt() (the halt is then the caller's to make).
  bool takeHaltRequest() noexcept {
    return (tick_attention.fetch_and(static_cast<uint8_t>(~kHaltRequested),
                                     std::memory_order_acq_rel) &
            kHaltRequested) != 0;
  }

  /// ThreadedAction workers of this tree's nodes running now: a ManualClock's
  /// Tree::sleep waits in real time while one runs (its work takes real
  /// time), instead of letting virtual time run ahead of it.
  std::atomic<uint32_t> workers_running{0};

  /// Status notifications of this tree's nodes running now (a grace period
  /// for detaching observers, see src/node/status_observers.cpp).
  std::atomic<uint32_t> notifications_running{0};
  /// A notification reads this context now: it must not be freed.
  bool notifying() const noexcept {
    return notifications_running.load(std::memory_order_seq_cst) != 0;
  }

  /// Nodes whose context this is now, and how many times a node was given
  /// it (TreeNode::setTreeContext, ~TreeNode). A logger that knew every
  /// member when it was built knows the nodes of this context's batches for
  /// as long as `joins` has not moved (FileLogger2 then skips its per-change
  /// check). Relaxed: nodes join and leave while no tick runs.
  std::atomic<size_t> members{0};
  std::atomic<uint64_t> joins{0};

  /// Status changes recorded during the tick in progress (tick thread only).
  TransitionBatch batch{*this};

  /// Context of nodes that are not part of a tree.
  static const std::shared_ptr<TreeContext>& standalone();

 private:
  std::shared_ptr<TreeClock> clock_;
  bool clock_is_steady_;
  TickTime tick_time_;
  std::shared_ptr<WakeUpSignal> wake_up_;
  std::mutex timers_mutex_;
  std::shared_ptr<TimerService> timers_;
  bool timers_stopped_ = false;
};

/// The context of `node`: its tree's, or the standalone one.
inline TreeContext& contextOf(const TreeNode& node) {
  const auto& context = node.treeContext();
  return context ? *context : *TreeContext::standalone();
}

/// Arms `timer` for `node` in the node's context: `handler(false)` runs on
/// that context's timer thread after `delay`. A context whose timers are
/// stopped arms nothing. REQUIRES: `timer` is not armed (the nodes cancel
/// their previous timer before they reset the flag its handler sets).
void armNodeTimer(NodeTimer& timer, const TreeNode& node, std::chrono::milliseconds delay,
                  TimerService::Handler handler);

/// Cancels `timer` in the context that armed it; when this returns, its
/// handler is not running.
void cancelNodeTimer(NodeTimer& timer);

/// While alive, the tick thread records the changes of `context`'s nodes
/// that only batching observers watch, and delivers them when it ends (see
/// node/transition_batch.h). Costs one load when no such observer exists.
/// Nests: a node may tick another tree; the scopes of a thread form a chain.
class RecordingScope {
 public:
  explicit RecordingScope(TreeContext& context)
      : context_(context.batch.hasObservers() ? &context : nullptr) {
    if (context_ != nullptr) {
      previous_context_ = t_recording_context;
      previous_scope_ = t_recording_scope;
      t_recording_context = context_;
      t_recording_scope = this;
      context_->batch.beginRecording();
    }
  }
  ~RecordingScope() {
    if (context_ != nullptr) {
      t_recording_context = previous_context_;
      t_recording_scope = previous_scope_;
      if (!context_->batch.empty()) {
        context_->batch.deliver();
      }
    }
  }
  RecordingScope(const RecordingScope&) = delete;
  RecordingScope& operator=(const RecordingScope&) = delete;

  /// Whether a tick of `context` is recording on this thread (innermost or
  /// an outer tree whose node ticks the current one).
  static bool recording(const TreeContext* context) noexcept {
    for (const RecordingScope* scope = t_recording_scope; scope != nullptr;
         scope = scope->previous_scope_) {
      if (scope->context_ == context) {
        return true;
      }
    }
    return false;
  }

 private:
  TreeContext* context_;
  TreeContext* previous_context_ = nullptr;
  const RecordingScope* previous_scope_ = nullptr;
};

/// Delivers the changes `context` recorded so far when one of its ticks
/// runs on this thread: what an observer calls before answering a question
/// about them, or before it goes.
inline void deliverRecordedTransitions(TreeContext* context) noexcept {
  // No batching observer, nobody to deliver to (what a detached one left is
  // dropped when its tick pass ends). Then the thread test: only the
  // recording thread may read the batch.
  if (context != nullptr && context->batch.hasObservers() && RecordingScope::recording(context) &&
      !context->batch.empty()) {
    context->batch.deliver();
  }
}

}  // namespace BT::detail
