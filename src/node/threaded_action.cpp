// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// ThreadedAction: tick() runs on a worker thread. The worker only stores its
// result and wakes the tree; the tick thread publishes the status, so
// observers are always called on the tree's thread.
#include "behaviortree_cpp/action_node.h"
#include "node/inline_tick.h"
#include "node/tree_context.h"
#include "util/start_thread.h"

namespace BT {

namespace {
// Marks "the worker has not finished yet" in worker_result_.
constexpr NodeStatus kWorkerBusy = NodeStatus::IDLE;

// What escaped the worker's tick(), thrown on the tick thread with the
// node's path.
[[noreturn]] void throwWorkerError(const ThreadedAction& node,
                                   const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (NodeExecutionError&) {
    throw;
  } catch (std::exception& err) {
    throw NodeExecutionError({node.name(), node.fullPath(), node.registrationName()},
                             err.what(), error);
  }
}
}  // namespace

ThreadedAction::ThreadedAction(const std::string& name, const NodeConfig& config)
    : ActionNodeBase(name, config) {
  flags_.fetch_or(kOffThreadWork, std::memory_order_relaxed);
}

ThreadedAction::~ThreadedAction() {
  halt_requested_.store(true);
  joinWorker();
}

void ThreadedAction::joinWorker() {
  std::lock_guard<std::mutex> lock(join_mutex_);
  if (worker_.joinable()) {
    worker_.join();
  }
}

NodeStatus ThreadedAction::executeTick() {
  // Pre/post conditions and tick hooks apply around the worker: checked on
  // the tick thread before it starts (and `_while` while it runs), and when
  // its result is collected (4.x ignored them for this node type).
  const bool extras = hasTickExtras();
  const auto callbacks = extras ? currentCallbacks() : nullptr;
  // The post-tick hook sees every tick's result, RUNNING included (11 §2
  // step 6), as a StatefulActionNode's does; a completed substitute ends the
  // run, so the worker is stopped first (as when a pre-tick hook decides).
  const auto running_tick = [&]() {
    if (extras) {
      if (const auto decided = decideAfterRunningTick()) {
        return *decided;
      }
    }
    return NodeStatus::RUNNING;
  };
  const NodeStatus current = status();
  if (current == NodeStatus::IDLE) {
    // The error of work halted after it failed, before a tick collected it
    // (a reactive parent, a Parallel's threshold, a Timeout stopped the
    // node): thrown now, before anything new starts, as 4.x threw it at the
    // node's next tick.
    std::exception_ptr error;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      std::swap(error, exception_);
    }
    if (error) {
      throwWorkerError(*this, error);
    }
    if (extras) {
      if (auto decided = checkBeforeTick(callbacks.get())) {
        return publish(finishAfterTick(callbacks.get(), *decided));
      }
    }
    try {
      startWorker();
    } catch (...) {
      // A thread that could not start: the node is still IDLE, and the
      // error names it as one its tick() threw would be.
      throwWorkerError(*this, std::current_exception());
    }
    return running_tick();
  }
  if (current != NodeStatus::RUNNING) {
    return current;  // completed, not yet reset by the parent
  }
  if (extras) {
    if (const auto decided = decideWhileRunning()) {
      return *decided;
    }
  }
  const NodeStatus result = worker_result_.load();
  if (result == kWorkerBusy) {
    return running_tick();
  }
  joinWorker();
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(error, exception_);
  }
  if (error) {
    detail::InlineTick::resetAfterError(*this);
    throwWorkerError(*this, error);
  }
  if (result == NodeStatus::RUNNING) {
    detail::InlineTick::resetAfterError(*this);
    throw NodeExecutionError({name(), fullPath(), registrationName()},
                             "ThreadedAction::tick() must not return RUNNING");
  }
  return publishWorkerResult(result, callbacks.get());
}

NodeStatus ThreadedAction::publishWorkerResult(NodeStatus result,
                                               const detail::TickCallbacks* callbacks) {
  return publish(hasTickExtras() ? finishAfterTick(callbacks, result) : result);
}

bool detail::InlineTick::finishedOffThread(const TreeNode& node) {
  if ((node.flags_.load(std::memory_order_relaxed) & TreeNode::kOffThreadWork) == 0) {
    return false;
  }
  const auto& action = static_cast<const ThreadedAction&>(node);
  return action.status() == NodeStatus::RUNNING &&
         action.worker_result_.load() != kWorkerBusy;
}

bool detail::InlineTick::publishFinishedWork(TreeNode& node) {
  auto& action = static_cast<ThreadedAction&>(node);
  if (!finishedOffThread(node)) {
    return false;
  }
  const NodeStatus result = action.worker_result_.load();
  {
    std::lock_guard<std::mutex> lock(action.mutex_);
    if (action.exception_ || result == NodeStatus::RUNNING) {
      return false;  // an error, which a tick would throw: halted instead
    }
  }
  action.joinWorker();
  try {
    // Post-conditions only: the post-tick hook (a Groot2 POST breakpoint)
    // would pause a halt, and its substitute is reset by the caller anyway.
    action.publishWorkerResult(result, nullptr);
  } catch (...) {
    resetAfterError(action);  // a halt ends the run, as haltNode() does
    throw;
  }
  return true;
}

NodeStatus ThreadedAction::publish(NodeStatus result) {
  if (result == NodeStatus::SKIPPED) {
    resetStatus();
  } else {
    setStatus(result);
  }
  return result;
}

void ThreadedAction::startWorker() {
  joinWorker();
  halt_requested_.store(false);
  worker_result_.store(kWorkerBusy);
  // Counted from before the thread exists until its result is stored, so a
  // ManualClock's sleep that follows this tick sees it (src/tree/tree.cpp).
  // The worker holds the context it counted in, and counts down in that one.
  std::shared_ptr<detail::TreeContext> context =
      treeContext() ? treeContext() : detail::TreeContext::standalone();
  context->workers_running.fetch_add(1, std::memory_order_relaxed);
  try {
    std::lock_guard<std::mutex> lock(join_mutex_);
    worker_ = detail::startThread("ThreadedAction", "worker", [this, context] {
      NodeStatus result = NodeStatus::FAILURE;
      try {
        result = tick();
        if (result == NodeStatus::IDLE) {
          // Also the "not finished" mark: reported as the error it is (4.x
          // threw from setStatus(IDLE)), never taken for FAILURE.
          throw RuntimeError("ThreadedAction::tick() must not return IDLE");
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        exception_ = std::current_exception();
        result = NodeStatus::FAILURE;
      }
      worker_result_.store(result);
      // The signal first: a sleep that still counts this worker then finds
      // it pending, and one that counts none (acquire) sees it sent. Counted
      // down first, a sleep in between found neither and moved the clock.
      emitWakeUpSignal();
      context->workers_running.fetch_sub(1, std::memory_order_release);
    });
  } catch (...) {
    context->workers_running.fetch_sub(1, std::memory_order_relaxed);
    throw;
  }
  // After the worker exists: an observer of this change may throw, and the
  // next tick then collects the result of a worker that runs (with RUNNING
  // stored first, the node waited for a worker never started).
  setStatus(NodeStatus::RUNNING);
}

void ThreadedAction::halt() {
  // An error the work ended with before the halt was asked for stays for the
  // next tick (executeTick); one thrown by work that was still running is
  // how that work answered the halt (a tick() that throws when it sees
  // isHaltRequested()), and is dropped with it.
  const bool finished_before_halt = worker_result_.load() != kWorkerBusy;
  halt_requested_.store(true);
  joinWorker();
  if (!finished_before_halt) {
    std::lock_guard<std::mutex> lock(mutex_);
    exception_ = nullptr;
  }
  resetStatus();
}

}  // namespace BT
