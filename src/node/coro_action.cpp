// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// CoroActionNode on Boost.Context fibers. The whole executeTick algorithm
// (pre/post conditions, hooks, tick()) runs inside the fiber; exceptions are
// caught there and re-thrown on the tick thread after the switch back, so no
// exception ever crosses a context switch, and the fiber has an exception
// state of its own (node/exception_state.h) for its catch blocks.
#include <boost/context/fiber.hpp>
#include <new>

#include "behaviortree_cpp/action_node.h"
#include "node/coroutine_stack.h"
#include "node/exception_state.h"
#include "node/inline_tick.h"

#if defined(CANOPY_COROUTINE_ASAN)
#include <sanitizer/common_interface_defs.h>
#endif

namespace BT {

namespace ctx = boost::context;

struct CoroActionNode::Pimpl {
  // Lent to each run's fiber; first, so that it is unmapped after the rest.
  detail::CoroutineStack memory;
  ctx::fiber coroutine;  // suspended inside tick(), or empty
  ctx::fiber caller;     // valid while the coroutine runs
  std::exception_ptr error;
  bool running = false;  // the coroutine started and has not returned
  // The halt's forced_unwind while it unwinds the stack: a tick() that
  // catches it with catch (...) and goes on gets it again (at its next
  // yield, or when it returns), as the unwinding must reach the fiber's
  // entry to switch back; swallowed, it left the fiber nowhere to return to.
  std::exception_ptr unwinding;
  NodeStatus result = NodeStatus::IDLE;  // of the algorithm, once it returned
  detail::ExceptionState exceptions;     // the fiber's, while it is switched out
  // A fiber abandoned by the node's destructor: never destroyed, which would
  // unwind it (see ~CoroActionNode); its record lives on `memory`.
  alignas(ctx::fiber) unsigned char abandoned[sizeof(ctx::fiber)];

  // Switches into the fiber (to start, resume or unwind it: `step` resumes
  // or destroys `coroutine`) and back, with the fiber's exception state.
  template <typename Step>
  void enter(Step&& step) {
    const detail::ExceptionStateSwap own_exceptions(exceptions);
    toFiber();
    inside = true;
    step();
    inside = false;
    backOnCaller();
  }
  bool inside = false;  // the fiber runs (this node's code is on its stack)

  // AddressSanitizer must be told about every stack switch (Debian's
  // Boost.Context backend does not do it). The fiber's stack bounds are
  // `memory`'s; the tick thread's are learned at the first switch.
  const void* caller_bottom = nullptr;
  size_t caller_size = 0;
  void* caller_fake_stack = nullptr;
  void* fiber_fake_stack = nullptr;

  void toFiber() {
#if defined(CANOPY_COROUTINE_ASAN)
    __sanitizer_start_switch_fiber(&caller_fake_stack, memory.usableBottom(),
                                   detail::CoroutineStack::kUsableBytes);
#endif
  }
  void backOnCaller() {
#if defined(CANOPY_COROUTINE_ASAN)
    __sanitizer_finish_switch_fiber(caller_fake_stack, nullptr, nullptr);
#endif
  }
  void inFiber(bool first) {
#if defined(CANOPY_COROUTINE_ASAN)
    __sanitizer_finish_switch_fiber(first ? nullptr : fiber_fake_stack, &caller_bottom,
                                    &caller_size);
#else
    static_cast<void>(first);
#endif
  }
  // The coroutine's body: the whole TreeNode algorithm, on the fiber's stack.
  ctx::fiber run(CoroActionNode& node, ctx::fiber&& from) {
    inFiber(true);
    caller = std::move(from);
    try {
      result = node.TreeNode::executeTick();
      if (unwinding) {
        std::rethrow_exception(unwinding);  // tick() swallowed the halt's unwinding
      }
    } catch (const ctx::detail::forced_unwind&) {
      toCaller(true);
      throw;  // a halt unwinding this stack
    } catch (...) {
      if (unwinding) {
        toCaller(true);  // tick() turned the unwinding into another exception
        std::rethrow_exception(unwinding);
      }
      error = std::current_exception();
    }
    running = false;
    toCaller(true);
    return std::move(caller);
  }

  void toCaller(bool fiber_ends) {
#if defined(CANOPY_COROUTINE_ASAN)
    __sanitizer_start_switch_fiber(fiber_ends ? nullptr : &fiber_fake_stack, caller_bottom,
                                   caller_size);
#else
    static_cast<void>(fiber_ends);
#endif
  }
};

CoroActionNode::CoroActionNode(const std::string& name, const NodeConfig& config)
    : ActionNodeBase(name, config), _p(std::make_unique<Pimpl>()) {}

CoroActionNode::~CoroActionNode() {
  if (_p->coroutine) {
    // Suspended, outside a tree (a tree halts its nodes before destroying
    // them): the subclass is already destroyed, and unwinding tick() would
    // run its locals' destructors on a half-destroyed node. The stack is
    // dropped as it is, as 4.x did; a subclass that needs its locals
    // destroyed calls halt() in its own destructor.
    new (_p->abandoned) ctx::fiber(std::move(_p->coroutine));
  }
}

void CoroActionNode::setStatusRunningAndYield() {
  if (_p->unwinding) {
    std::rethrow_exception(_p->unwinding);  // a halt is unwinding this stack
  }
  setStatus(NodeStatus::RUNNING);
  _p->toCaller(false);
  try {
    _p->caller = std::move(_p->caller).resume();
  } catch (const ctx::detail::forced_unwind&) {
    _p->inFiber(false);  // resumed only to be unwound (halt)
    _p->unwinding = std::current_exception();
    throw;
  }
  _p->inFiber(false);
}

NodeStatus CoroActionNode::executeTick() {
  if (_p->inside) {
    // Its own tree ticked from its tick() (or a callback it triggered): the
    // running coroutine has no suspended fiber to resume (an assertion in
    // Boost.Context, a null resume without it).
    throw LogicError("CoroActionNode [", fullPath(),
                     "]: ticked while its coroutine runs (its tree ticked from its own "
                     "tick(), or a callback it triggered); a coroutine cannot resume itself");
  }
  if (_p->running && hasTickExtras()) {
    // A resumed coroutine is past the algorithm's pre-checks: they run here,
    // as a RUNNING node of any other kind gets them (`_while`, which halts it
    // when false, and the pre-tick hook).
    if (const auto decided = decideWhileRunning()) {
      return *decided;
    }
  }
  if (!_p->running) {
    try {
      _p->coroutine = ctx::fiber(
          std::allocator_arg, detail::LentCoroutineStack(_p->memory),
          [this](ctx::fiber&& caller) { return _p->run(*this, std::move(caller)); });
    } catch (const std::exception& err) {
      // The stack could not be allocated: nothing started, the next tick tries again.
      throw RuntimeError("CoroActionNode [", fullPath(),
                         "]: can't create coroutine: ", err.what());
    }
    _p->running = true;
  }
  _p->enter([this] { _p->coroutine = std::move(_p->coroutine).resume(); });
  if (_p->error) {
    // Thrown as the algorithm threw it: it wrapped what escaped tick() (and
    // the node's own scripts) with this node's path; what came from outside
    // tick() (a tick hook or the tick monitor that throws, an IDLE result,
    // an observer of the node's change) is the parent's to wrap (02 §3), as
    // for any other node. Wrapped here too, it named this node, and the
    // reset showed a completed node's observers one change more.
    std::exception_ptr error;
    std::swap(error, _p->error);
    if (status() == NodeStatus::RUNNING) {
      // The run failed after a yield: no coroutine is left to resume.
      detail::InlineTick::resetAfterError(*this);
    }
    std::rethrow_exception(error);
  }
  if (!_p->running) {
    return _p->result;  // the algorithm's, which may be SKIPPED (not a stored status)
  }
  // Suspended: RUNNING (set by setStatusRunningAndYield). The algorithm's
  // post-tick step runs inside the coroutine only when tick() returns; a
  // suspended tick gets it here (11 §2 step 6). A completed substitute ends
  // the run: the suspended tick() is unwound.
  if (hasTickExtras()) {
    if (const auto decided = decideAfterRunningTick()) {
      return *decided;
    }
  }
  return status();
}

void CoroActionNode::halt() {
  if (_p->inside) {
    if (_p->unwinding) {
      return;  // a local's destructor, while a halt unwinds this very stack
    }
    // From the coroutine's own stack (its tick(), or a status subscriber of
    // its RUNNING that halts the tree): the stack cannot be unwound from
    // inside, and forgetting it left a fiber that the next run destroyed on
    // top of its own (an ASan abort; the node returned IDLE meanwhile).
    throw LogicError(
        "CoroActionNode [", fullPath(),
        "]: halt() called while its coroutine runs (from its own tick(), or a "
        "callback it triggered); a coroutine cannot be unwound from its own stack");
  }
  if (_p->coroutine) {
    _p->enter([this] { _p->coroutine = ctx::fiber(); });  // unwinds the suspended tick()
    _p->unwinding = nullptr;
  }
  _p->running = false;
  resetStatus();
}

}  // namespace BT
