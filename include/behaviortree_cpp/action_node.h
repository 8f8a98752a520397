// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "behaviortree_cpp/leaf_node.h"

namespace BT {

/// Base of every action.
class ActionNodeBase : public LeafNode {
 public:
  ActionNodeBase(const std::string& name, const NodeConfig& config);
  ~ActionNodeBase() override = default;

  NodeType type() const override final { return NodeType::ACTION; }
};

/// An action that completes within its tick: SUCCESS, FAILURE or SKIPPED.
/// Returning RUNNING throws LogicError("SyncActionNode MUST never return RUNNING").
class SyncActionNode : public ActionNodeBase {
 public:
  SyncActionNode(const std::string& name, const NodeConfig& config);
  ~SyncActionNode() override = default;

  NodeStatus executeTick() override;

  /// Nothing to stop: resets the status.
  void halt() override final { resetStatus(); }
};

/// A synchronous action whose tick is a function (registerSimpleAction).
/// Observers see IDLE -> RUNNING -> result, as in BehaviorTree.CPP.
class SimpleActionNode : public SyncActionNode {
 public:
  using TickFunctor = std::function<NodeStatus(TreeNode&)>;

  SimpleActionNode(const std::string& name, TickFunctor tick_functor,
                   const NodeConfig& config);
  ~SimpleActionNode() override = default;

 protected:
  NodeStatus tick() override final;

  TickFunctor tick_functor_;
};

/// An asynchronous action written as three callbacks: onStart() when ticked
/// from IDLE, onRunning() on the following ticks while it returns RUNNING,
/// onHalted() when a parent interrupts it. None of them may return IDLE.
class StatefulActionNode : public ActionNodeBase {
 public:
  StatefulActionNode(const std::string& name, const NodeConfig& config);
  ~StatefulActionNode() override = default;

  /// True while a halt is being processed (and until the next start).
  bool isHaltRequested() const { return halt_requested_.load(); }

  virtual NodeStatus onStart() = 0;
  virtual NodeStatus onRunning() = 0;
  virtual void onHalted() = 0;

 protected:
  NodeStatus tick() override final;

  /// Calls onHalted() if RUNNING, then resets the status.
  void halt() override final;

 private:
  std::atomic_bool halt_requested_{false};
};

/// An action whose tick() runs on a worker thread: ticking it from IDLE
/// starts the thread and returns RUNNING at once; the result is collected on
/// a later tick. tick() must poll isHaltRequested() and return when it is true.
class ThreadedAction : public ActionNodeBase {
 public:
  ThreadedAction(const std::string& name, const NodeConfig& config);
  ~ThreadedAction() override;

  bool isHaltRequested() const { return halt_requested_.load(); }

  /// Starts the worker when IDLE; re-throws (wrapped with this node's path) an
  /// exception the worker caught; returns the current status.
  NodeStatus executeTick() override final;

  /// Requests a stop and waits for the worker to finish. Overrides must call it.
  void halt() override;

 private:
  friend struct detail::InlineTick;
  void joinWorker();
  void startWorker();
  NodeStatus publish(NodeStatus result);
  // The worker's result, published on the tick thread with the post-checks
  // (executeTick, or a halt that finds the work done).
  NodeStatus publishWorkerResult(NodeStatus result,
                                 const detail::TickCallbacks* callbacks);

  std::atomic_bool halt_requested_{false};
  std::thread worker_;
  // Held to join or replace worker_: a haltTree() from another thread (not
  // thread-safe in 4.x either) and the tick collecting the result may both
  // reach the join, and two joins of one std::thread hang.
  std::mutex join_mutex_;
  std::mutex mutex_;
  std::exception_ptr exception_;
  std::atomic<NodeStatus> worker_result_{NodeStatus::IDLE};
};

using AsyncActionNode = ThreadedAction;

/// An action written as a coroutine: its tick() calls
/// setStatusRunningAndYield() to give control back to the tree (the node is
/// RUNNING), and continues from there on the next tick. Runs on the tick
/// thread, on its own 128 KiB stack (Boost.Context), with its own exception
/// state. Halting it unwinds that stack (destructors of its locals run).
/// Destroyed on its own while suspended (a tree halts its nodes first), it
/// drops the stack without unwinding it, as the subclass is gone by then: a
/// subclass whose locals must be destroyed calls halt() in its destructor.
class CoroActionNode : public ActionNodeBase {
 public:
  CoroActionNode(const std::string& name, const NodeConfig& config);
  ~CoroActionNode() override;

  /// Sets RUNNING and suspends tick() until the next tick of this node.
  /// REQUIRES: called from inside tick().
  void setStatusRunningAndYield();

  /// Resumes (or starts) the coroutine. An exception escaping its tick()
  /// (or the node's own condition scripts) is re-thrown here wrapped with
  /// this node's path; one from outside tick() (a tick hook, the tick
  /// monitor, an observer of its change, an IDLE result) is re-thrown as
  /// thrown, for the parent to wrap, as for any other node.
  NodeStatus executeTick() override final;

  /// Unwinds the suspended coroutine and resets the status. Overrides must
  /// call CoroActionNode::halt().
  void halt() override;

 private:
  struct Pimpl;
  std::unique_ptr<Pimpl> _p;
};

}  // namespace BT
