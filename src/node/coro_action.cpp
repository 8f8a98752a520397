// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// CoroActionNode on Boost.Context fibers. The whole executeTick algorithm
// (pre/post conditions, hooks, tick()) runs inside the fiber; exceptions are
// caught there and re-thrown on the tick thread after the switch back, so no
// exception ever crosses a context switch.
#include <boost/context/fiber.hpp>
#include <boost/context/fixedsize_stack.hpp>

#include "behaviortree_cpp/action_node.h"

#if defined(__SANITIZE_ADDRESS__)
#define CANOPY_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CANOPY_ASAN 1
#endif
#endif
#if defined(CANOPY_ASAN)
#include <sanitizer/common_interface_defs.h>
#endif

namespace BT {

namespace ctx = boost::context;

struct CoroActionNode::Pimpl {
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

  // AddressSanitizer must be told about every stack switch (Debian's
  // Boost.Context backend does not do it). The fiber's stack bounds come from
  // the allocator below; the tick thread's are learned at the first switch.
  ctx::stack_context stack{};
  const void* caller_bottom = nullptr;
  size_t caller_size = 0;
  void* caller_fake_stack = nullptr;
  void* fiber_fake_stack = nullptr;

  void toFiber() {
#if defined(CANOPY_ASAN)
    __sanitizer_start_switch_fiber(&caller_fake_stack,
                                   static_cast<char*>(stack.sp) - stack.size, stack.size);
#endif
  }
  void backOnCaller() {
#if defined(CANOPY_ASAN)
    __sanitizer_finish_switch_fiber(caller_fake_stack, nullptr, nullptr);
#endif
  }
  void inFiber(bool first) {
#if defined(CANOPY_ASAN)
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
#if defined(CANOPY_ASAN)
    __sanitizer_start_switch_fiber(fiber_ends ? nullptr : &fiber_fake_stack, caller_bottom,
                                   caller_size);
#else
    static_cast<void>(fiber_ends);
#endif
  }
};

namespace {
// fixedsize_stack that remembers the stack it handed out (for ASan).
class RecordingStack {
 public:
  explicit RecordingStack(ctx::stack_context* record) : record_(record) {}
  ctx::stack_context allocate() {
    *record_ = stack_.allocate();
    return *record_;
  }
  void deallocate(ctx::stack_context& sctx) noexcept { stack_.deallocate(sctx); }

 private:
  ctx::fixedsize_stack stack_;
  ctx::stack_context* record_;
};
}  // namespace

CoroActionNode::CoroActionNode(const std::string& name, const NodeConfig& config)
    : ActionNodeBase(name, config), _p(std::make_unique<Pimpl>()) {}

CoroActionNode::~CoroActionNode() {
  if (_p->coroutine) {
    _p->toFiber();
    _p->coroutine = ctx::fiber();  // unwinds the suspended stack
    _p->backOnCaller();
    _p->unwinding = nullptr;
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
      _p->coroutine = ctx::fiber(std::allocator_arg, RecordingStack(&_p->stack),
                                 [this](ctx::fiber&& caller) {
                                   return _p->run(*this, std::move(caller));
                                 });
    } catch (const std::exception& err) {
      // The stack could not be allocated: nothing started, the next tick tries again.
      throw RuntimeError("CoroActionNode [", fullPath(),
                         "]: can't create coroutine: ", err.what());
    }
    _p->running = true;
  }
  _p->toFiber();
  _p->coroutine = std::move(_p->coroutine).resume();
  _p->backOnCaller();
  if (_p->error) {
    std::exception_ptr error;
    std::swap(error, _p->error);
    resetStatus();
    try {
      std::rethrow_exception(error);
    } catch (NodeExecutionError&) {
      throw;
    } catch (std::exception& err) {
      throw NodeExecutionError({name(), fullPath(), registrationName()}, err.what(), error);
    }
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
  if (_p->coroutine) {
    _p->toFiber();
    _p->coroutine = ctx::fiber();  // unwinds the suspended tick()
    _p->backOnCaller();
    _p->unwinding = nullptr;
  }
  _p->running = false;
  resetStatus();
}

}  // namespace BT
