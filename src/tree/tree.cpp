// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include <algorithm>
#include <exception>
#include <typeinfo>
#include <unordered_set>
#include <utility>
#include <iostream>

#include "behaviortree_cpp/bt_factory.h"
#include "node/inline_tick.h"
#include "node/observer_list.h"
#include "node/tree_context.h"
#include "util/node_block_arena.h"
#include "util/spin_guard.h"
#include "util/tick_time.h"

namespace BT {

namespace {
// A longer sleep or tick period is taken as this one ("forever"): durations
// near their type's maximum overflow when converted or added to a clock.
constexpr std::chrono::hours kLongestSleep(24 * 365 * 10);
}  // namespace

Tree::Tree() = default;

Tree::Tree(Tree&& other) noexcept
    : subtrees(std::move(other.subtrees)),
      manifests(std::move(other.manifests)),
      context_(other.exchangeContext(nullptr)),
      uid_counter_(other.uid_counter_),
      node_arena_(std::exchange(other.node_arena_, nullptr)) {}

Tree& Tree::operator=(Tree&& other) noexcept {
  if (this != &other) {
    release();
    subtrees = std::move(other.subtrees);
    manifests = std::move(other.manifests);
    exchangeContext(other.exchangeContext(nullptr));
    uid_counter_ = other.uid_counter_;
    node_arena_ = std::exchange(other.node_arena_, nullptr);
  }
  return *this;
}

Tree::~Tree() { release(); }

void Tree::release() noexcept {
  try {
    haltTree();
  } catch (std::exception& err) {
    // A destructor must not throw: report and go on tearing down.
    std::cerr << "[BT::Tree] exception while halting the tree on destruction: " << err.what()
              << std::endl;
  } catch (...) {
    std::cerr << "[BT::Tree] unknown exception while halting the tree on destruction"
              << std::endl;
  }
  if (context_) {
    context_->stopTimers();  // no timer callback may run while nodes are destroyed
  }
  if (node_arena_ != nullptr && !manifests.empty()) {
    // The nodes point at these manifests (their ports' declarations); a node
    // still held elsewhere keeps the arena, and now them. Moving the map
    // keeps its elements where they are.
    try {
      node_arena_->keep(std::make_shared<std::unordered_map<std::string, TreeNodeManifest>>(
          std::move(manifests)));
    } catch (const std::bad_alloc&) {
      // Then the manifests are freed with the tree, as in 4.x: a node held
      // past its tree must not read its ports. Go on tearing down.
    }
  }
  detachChildrenOfKeptNodes();
  subtrees.clear();
  manifests.clear();
  if (context_) {
    context_->resumeTimers();  // for the nodes kept past the tree, if any
  }
  exchangeContext(nullptr);  // destroyed here, outside the guard
  if (node_arena_ != nullptr) {
    detail::NodeBlockArena::dropOwner(std::exchange(node_arena_, nullptr));
  }
}

// A node held elsewhere (a shared_ptr copied out of `subtrees`, or a held
// Subtree) survives the tree, but its children may not: its raw pointers to
// them would dangle. Those are removed, so that ticking the kept node finds
// no child (a decorator then throws, a control node has fewer children)
// instead of reading freed memory.
void Tree::detachChildrenOfKeptNodes() noexcept {
  std::unordered_set<const TreeNode*> surviving;
  try {
    for (const auto& subtree : subtrees) {
      const bool subtree_kept = subtree.use_count() > 1;
      for (const auto& node : subtree->nodes) {
        if (node != nullptr && (subtree_kept || node.use_count() > 1)) {
          surviving.insert(node.get());
        }
      }
    }
  } catch (const std::bad_alloc&) {
    return;  // as in 4.x: a kept node's children are freed with the tree
  }
  if (surviving.empty()) {
    return;
  }
  for (const TreeNode* kept : surviving) {
    auto* node = const_cast<TreeNode*>(kept);
    if (auto* control = dynamic_cast<ControlNode*>(node)) {
      auto& children = control->children_nodes_;
      children.erase(std::remove_if(children.begin(), children.end(),
                                    [&surviving](const TreeNode* child) {
                                      return surviving.count(child) == 0;
                                    }),
                     children.end());
    } else if (auto* decorator = dynamic_cast<DecoratorNode*>(node)) {
      if (surviving.count(decorator->child_node_) == 0) {
        decorator->child_node_ = nullptr;
      }
    }
  }
}

void Tree::shareNodeArena(detail::NodeBlockArena* arena) noexcept {
  if (arena == node_arena_) {
    return;
  }
  if (node_arena_ != nullptr) {
    detail::NodeBlockArena::dropOwner(node_arena_);
  }
  node_arena_ = arena;
  detail::NodeBlockArena::addOwner(arena);
}

void Tree::initialize() {
  // A node's own context (setWakeUpInstance) that this replaces is kept
  // until the link lock is released: a logger attached or detached on
  // another thread reads the nodes' contexts under it, and the observer
  // lists retired meanwhile, freed after it, name them.
  std::vector<std::shared_ptr<detail::TreeContext>> replaced;
  // A node's own context that only the node holds is freed here: refused,
  // before anything changes, while a notification reads it (a status
  // callback of that node calling this), as setWakeUpInstance refuses it.
  for (const auto& subtree : subtrees) {
    for (const auto& node : subtree->nodes) {
      const std::shared_ptr<detail::TreeContext>& own = node->treeContext();
      if (own && own != context_ && own.use_count() == 1 && own->notifying()) {
        throw LogicError("Tree::initialize: called while a status change of node '",
                         node->fullPath(),
                         "' is being notified (from a status callback or a logger)");
      }
    }
  }
  const detail::LinkScope link;
  if (!context_) {
    exchangeContext(std::make_shared<detail::TreeContext>());
  }
  for (auto& subtree : subtrees) {
    for (auto& node : subtree->nodes) {
      const std::shared_ptr<detail::TreeContext>& own = node->treeContext();
      if (own && own != context_) {
        replaced.push_back(own);
      }
      node->setTreeContext(context_);
    }
  }
}

void Tree::haltTree() {
  TreeNode* root = rootNode();
  if (root == nullptr) {
    return;
  }
  // Halting the root cascades to its running descendants. Any node still
  // RUNNING afterwards (a user control node that forgot to halt a child) is
  // halted too. Only RUNNING nodes are halted, so `_onHalted` runs only for
  // them (4.x halted every node; see docs/compat.md). Finally every node is
  // set IDLE, so the tree starts afresh on the next tick; a control node or
  // decorator that is not RUNNING gets its halt() too (no `_onHalted`), as
  // 4.x halted it: one left IDLE by a SKIPPED result keeps its memory for
  // its next run (a Repeat's count), which halt() forgets.
  // A halt that throws stops nothing else: the tree still ends IDLE, and
  // the first exception is rethrown at the end (a halt sets the node that
  // threw IDLE).
  std::exception_ptr first_error;
  const auto collect = [&first_error](const auto& step) {
    try {
      step();
    } catch (...) {
      if (!first_error) {
        first_error = std::current_exception();
      }
    }
  };
  if (root->status() == NodeStatus::RUNNING) {
    collect([root] { root->haltFromParent(); });
  }
  for (auto& subtree : subtrees) {
    for (auto& node : subtree->nodes) {
      if (node->status() == NodeStatus::RUNNING) {
        collect([&node] { node->haltFromParent(); });
      }
    }
  }
  for (auto& subtree : subtrees) {
    for (auto& node : subtree->nodes) {
      collect([&node] {
        const NodeType type = node->type();
        if (node->status() != NodeStatus::RUNNING &&
            (type == NodeType::CONTROL || type == NodeType::DECORATOR)) {
          node->halt();
        }
      });
      collect([&node] { node->resetStatus(); });
    }
  }
  if (first_error) {
    std::rethrow_exception(first_error);
  }
}

TreeNode* Tree::rootNode() const {
  if (subtrees.empty() || subtrees.front()->nodes.empty()) {
    return nullptr;
  }
  return subtrees.front()->nodes.front().get();
}

bool Tree::sleep(std::chrono::system_clock::duration timeout) {
  if (!context_) {
    initialize();
  }
  timeout = std::min<std::chrono::system_clock::duration>(timeout, kLongestSleep);
  // A halt requested during the last tick may have had its signal consumed
  // by that tick's re-tick check: it still ends the sleep, as its signal
  // would have (a hand-written `while (tickOnce() == RUNNING) sleep(T);`).
  if (context_->haltRequested()) {
    return true;
  }
  WakeUpSignal& wake_up = *context_->wakeUp();
  // ManualClock is final: a typeid test is exact, and cheaper than a
  // dynamic_cast in a loop that sleeps every tick.
  TreeClock& clock = *context_->clockPtr();
  if (typeid(clock) == typeid(ManualClock)) {
    auto* manual = static_cast<ManualClock*>(&clock);
    // Virtual time: sleeping is letting the time pass, at once. Not while a
    // ThreadedAction worker runs: its work takes real time, so the sleep
    // waits for its signal in real time, and the clock moves by the time
    // waited only when no signal came (virtual time never outruns it).
    const auto pause =
        context_->workers_running.load(std::memory_order_acquire) == 0
            ? std::chrono::microseconds(0)
            : std::chrono::duration_cast<std::chrono::microseconds>(timeout);
    if (wake_up.waitFor(pause)) {
      return true;
    }
    manual->advance(std::chrono::duration_cast<std::chrono::nanoseconds>(timeout));
    return false;
  }
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(timeout);
  return wake_up.waitFor(std::chrono::duration_cast<std::chrono::microseconds>(ms));
}

std::shared_ptr<TreeClock> Tree::clock() const {
  return context_ ? context_->clockPtr() : SteadyClock::shared();
}

void Tree::setClock(std::shared_ptr<TreeClock> clock) {
  if (!clock) {
    clock = SteadyClock::shared();
  }
  // A status callback or a logger's delivery (during haltTree(), or the
  // reset of the completed root after a tick) reads the context it was
  // called for until it returns: the tree's, or a node's own (given by
  // setWakeUpInstance), which initialize() below replaces too.
  bool notified = context_ && context_->notifying();
  for (const auto& subtree : subtrees) {
    for (const auto& node : subtree->nodes) {
      if (node->status() == NodeStatus::RUNNING) {
        throw LogicError("Tree::setClock: node '", node->fullPath(),
                         "' is RUNNING; set the clock before ticking or after haltTree()");
      }
      const detail::TreeContext* own = node->treeContext().get();
      notified =
          notified || (own != nullptr && own != context_.get() && own->notifying());
    }
  }
  // A tree whose root is a leaf is not RUNNING during the leaf's tick, nor
  // is a tree ticked from a leaf of another tree's tick; a tick in progress
  // uses its context (its time stamp) until it returns.
  if (context_ && context_->tickTime().ticking != 0) {
    throw LogicError("Tree::setClock: called while the tree is being ticked; "
                     "set the clock before ticking or between ticks");
  }
  if (notified) {
    throw LogicError(
        "Tree::setClock: called while a status change of the tree is being "
        "notified (from a status callback or a logger); set the clock "
        "before ticking or between ticks");
  }
  auto wake_up = context_ ? context_->wakeUp() : nullptr;
  if (context_) {
    context_->stopTimers();
  }
  // Kept until the link lock below is released: the observer lists it
  // retires are freed then, and they name this context.
  const std::shared_ptr<detail::TreeContext> old_context = context_;
  // Under the link lock, which a logger's attach and detach take too, from
  // the nodes' new context on: a logger attached or destroyed on another
  // thread meanwhile reads the nodes' context, and is moved whole or not at
  // all (src/loggers/abstract_logger.cpp).
  const detail::LinkScope link;
  auto replacement =
      std::make_shared<detail::TreeContext>(std::move(clock), std::move(wake_up));
  {
    // A halt requested from another thread and not yet taken goes with the
    // new context (requestHalt sets it under this guard).
    const detail::SpinGuard guard(context_guard_);
    if (old_context && old_context->haltRequested()) {
      replacement->requestHalt();
    }
    context_.swap(replacement);  // `replacement` now holds old_context's copy
  }
  initialize();
  if (old_context) {
    // The loggers attached before keep their time line and take the new
    // context's batches.
    const std::vector<detail::StatusObserver*> observers = old_context->batch.observers();
    if (!observers.empty()) {
      const TreeClock& from = old_context->clock();
      const TreeClock& to = context_->clock();
      // The same clock again (setClock(tree.clock())): two reads would make
      // a shift of a few nanoseconds back.
      const Duration shift = &from == &to ? Duration{}
                                          : from.toTimePoint(from.observerNow()) -
                                                to.toTimePoint(to.observerNow());
      for (detail::StatusObserver* observer : observers) {
        observer->contextReplaced(old_context, context_, shift);
      }
    }
  }
}

NodeStatus Tree::tickExactlyOnce() { return tickRoot(EXACTLY_ONCE, std::chrono::milliseconds(0)); }

NodeStatus Tree::tickOnce() { return tickRoot(ONCE_UNLESS_WOKEN_UP, std::chrono::milliseconds(0)); }

NodeStatus Tree::tickWhileRunning(std::chrono::milliseconds sleep_time) {
  return tickRoot(WHILE_RUNNING, sleep_time);
}

namespace {
// TreeContext::kObserversAttached: every node's change since an observer
// was attached that no notification told (InlineTick::tellChangeSinceAttach).
void tellChangesSinceAttach(detail::TreeContext& context, const Tree& tree) {
  context.tick_attention.fetch_and(
      static_cast<uint8_t>(~detail::TreeContext::kObserversAttached),
      std::memory_order_acq_rel);
  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      detail::InlineTick::tellChangeSinceAttach(*node);
    }
  }
}

bool observersAttached(const detail::TreeContext& context) {
  return (context.tick_attention.load(std::memory_order_acquire) &
          detail::TreeContext::kObserversAttached) != 0;
}
}  // namespace

// `context` is *context_, read once by the caller: setClock (the only thing
// that replaces the context) is refused while a tick of this tree runs.
inline __attribute__((always_inline)) NodeStatus Tree::tickPass(detail::TreeContext& context,
                                                                TreeNode& root,
                                                                TickOption opt) {
  NodeStatus status;
  {
    const detail::TickTimeScope tick_time(context.tickTime());
    status = detail::InlineTick::run(root);
    // A node that completed a step synchronously asked to be re-ticked;
    // unless the signal is (also) a halt request, which is taken before the
    // next root tick (tickRoot). The request is set before its signal, so
    // it is seen once the signal is consumed.
    if (opt != EXACTLY_ONCE) {
      WakeUpSignal& wake_up = *context.wakeUp();
      while (status == NodeStatus::RUNNING && wake_up.pending() &&
             wake_up.waitFor(std::chrono::microseconds(0)) && !context.haltRequested()) {
        status = detail::InlineTick::run(root);
      }
    }
  }
  if (isStatusCompleted(status)) {
    detail::InlineTick::resetCompleted(root);
  }
  return status;
}

__attribute__((noinline)) NodeStatus Tree::tickPassRecording(detail::TreeContext& context,
                                                            TreeNode& root, TickOption opt) {
  // Observers attached since the last pass: what changed meanwhile without
  // a notification (an observer attached during a node's tick, whose parent
  // stored its completion unnotified) is told before this pass's changes.
  if (observersAttached(context)) {
    tellChangesSinceAttach(context, *this);
  }
  NodeStatus status;
  {
    // The batching observers have this pass's changes when it returns.
    const detail::RecordingScope recording(context);
    status = tickPass(context, root, opt);
  }
  // Attached during this pass, with a node completed under a parent still
  // RUNNING (not reset, so not notified, before that parent completes).
  if (status == NodeStatus::RUNNING && observersAttached(context)) {
    tellChangesSinceAttach(context, *this);
  }
  return status;
}

// Inlined into each of the three tick functions, so that tickExactlyOnce()
// has no wake-up loop and no sleep left in it.
inline __attribute__((always_inline)) NodeStatus Tree::tickRoot(
    TickOption opt, std::chrono::milliseconds sleep_time) {
  if (!context_) {
    initialize();
  }
  TreeNode* root = rootNode();
  if (root == nullptr) {
    throw RuntimeError("Empty Tree");
  }
  NodeStatus status = NodeStatus::IDLE;
  while (status == NodeStatus::IDLE ||
         (opt == WHILE_RUNNING && status == NodeStatus::RUNNING)) {
    detail::TreeContext& context = *context_;
    const uint8_t attention = context.tick_attention.load(std::memory_order_acquire);
    if (__builtin_expect(attention != 0, 0)) {
      if ((attention & detail::TreeContext::kHaltRequested) && context.takeHaltRequest()) {
        haltTree();  // asked by another thread; done here, on the tick thread
        // The request's own signal, if already pending, has nothing left to
        // wake: dropped, so that the next tick is not followed by a re-tick
        // (a signal sent after the halt was taken still wakes it once).
        context.wakeUp()->waitFor(std::chrono::microseconds(0));
        return NodeStatus::IDLE;
      }
      // The bit may lag an edit made meanwhile on another thread; the list
      // itself decides. Observers attached since the last pass take the
      // out-of-line pass too (it tells them what they missed).
      status = context.batch.hasObservers() ||
                       (attention & detail::TreeContext::kObserversAttached)
                   ? tickPassRecording(context, *root, opt)
                   : tickPass(context, *root, opt);
    } else {
      status = tickPass(context, *root, opt);
    }
    // A halt requested during the pass is taken at once: its signal may
    // have been consumed above, and would not cut the sleep short.
    if (status == NodeStatus::RUNNING && sleep_time.count() > 0 && !context.haltRequested()) {
      // Bounded before the conversion to the clock's nanoseconds, which
      // milliseconds::max() would overflow.
      sleep(std::min<std::chrono::milliseconds>(sleep_time, kLongestSleep));
    }
  }
  return status;
}

Blackboard::Ptr Tree::rootBlackboard() {
  return subtrees.empty() ? nullptr : subtrees.front()->blackboard;
}

void Tree::applyVisitor(const std::function<void(const TreeNode*)>& visitor) const {
  applyRecursiveVisitor(static_cast<const TreeNode*>(rootNode()), visitor);
}

void Tree::applyVisitor(const std::function<void(TreeNode*)>& visitor) {
  applyRecursiveVisitor(rootNode(), visitor);
}

uint16_t Tree::getUID() {
  if (uid_counter_ == 0xFFFF) {
    throw RuntimeError("A tree cannot have more than 65535 nodes (node UIDs are 16 bits, from 1)");
  }
  return ++uid_counter_;
}

// These three are called from other threads while the tick thread may
// replace the context (setClock): they copy it under the guard, and the
// copy keeps it alive while they use it.
std::shared_ptr<detail::TreeContext> Tree::sharedContext() const {
  const detail::SpinGuard guard(context_guard_);
  return context_;
}

// Every write of context_ once the tree exists goes through here (or
// setClock's own guarded swap); the caller destroys the old value, outside
// the guard.
std::shared_ptr<detail::TreeContext> Tree::exchangeContext(
    std::shared_ptr<detail::TreeContext> next) noexcept {
  const detail::SpinGuard guard(context_guard_);
  context_.swap(next);
  return next;
}

void Tree::requestHalt() {
  std::shared_ptr<detail::TreeContext> context;
  {
    // Set under the guard: setClock carries the request over to the
    // context that replaces this one, under the guard too.
    const detail::SpinGuard guard(context_guard_);
    if (!context_) {
      return;  // an empty tree has nothing to halt
    }
    context_->requestHalt();
    context = context_;
  }
  context->wakeUp()->emitSignal();
}

void Tree::emitWakeUpSignal() {
  if (const auto context = sharedContext()) {
    context->wakeUp()->emitSignal();
  }
}

std::shared_ptr<WakeUpSignal> Tree::wakeUpSignal() const {
  const auto context = sharedContext();
  return context ? context->wakeUp() : nullptr;
}

std::vector<Blackboard::Ptr> BlackboardBackup(const Tree& tree) {
  std::vector<Blackboard::Ptr> backup;
  backup.reserve(tree.subtrees.size());
  for (const auto& subtree : tree.subtrees) {
    backup.push_back(Blackboard::create());
    subtree->blackboard->cloneInto(*backup.back());
  }
  return backup;
}

void BlackboardRestore(const std::vector<Blackboard::Ptr>& backup, Tree& tree) {
  if (backup.size() != tree.subtrees.size()) {
    throw std::logic_error("BlackboardRestore: backup and tree have different sizes");
  }
  for (size_t i = 0; i < tree.subtrees.size(); i++) {
    if (backup[i] == nullptr || tree.subtrees[i]->blackboard == nullptr) {
      throw std::logic_error("BlackboardRestore: blackboard " + std::to_string(i) +
                             " of the backup or of the tree is null");
    }
    backup[i]->cloneInto(*tree.subtrees[i]->blackboard);
  }
}

}  // namespace BT
