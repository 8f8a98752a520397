// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The C++ runtime's per-thread exception state, for code that switches
// stacks on one thread (CoroActionNode's fibers).
//
// The runtime keeps, per thread, the chain of exceptions being handled (what
// `throw;` and std::current_exception() see, linked through each exception)
// and the count of exceptions in flight. A coroutine suspended inside a catch
// block leaves its exception at the head of that chain; the tick thread's own
// catch blocks then link onto it, and whichever block ends first frees or
// unlinks the other's exception (a caught exception freed under its handler,
// `throw;` re-throwing the wrong one). Each stack therefore gets a state of
// its own, swapped in and out around every switch.
#pragma once

#include <cxxabi.h>

namespace BT::detail {

// Itanium C++ ABI (2.4.2, __cxa_eh_globals), shared by libstdc++ and
// libc++abi: the runtime's type is opaque in <cxxabi.h>, its layout is the ABI's.
struct ExceptionState {
  void* caught_exceptions = nullptr;
  unsigned int uncaught_exceptions = 0;
#if defined(__ARM_EABI_UNWINDER__)
  void* propagating_exceptions = nullptr;
#endif
};

/// While alive, this thread runs with `stack_state` as its exception state
/// (a coroutine's, empty at its start); the thread's own comes back at the
/// end and `stack_state` keeps what the coroutine left (its catch blocks
/// still open at a yield). Made and destroyed on one thread, around the
/// switch into the coroutine and back.
class ExceptionStateSwap {
 public:
  explicit ExceptionStateSwap(ExceptionState& stack_state)
      : globals_(reinterpret_cast<ExceptionState*>(abi::__cxa_get_globals())),
        stack_state_(stack_state),
        thread_state_(*globals_) {
    *globals_ = stack_state;
  }
  ~ExceptionStateSwap() {
    stack_state_ = *globals_;
    *globals_ = thread_state_;
  }
  ExceptionStateSwap(const ExceptionStateSwap&) = delete;
  ExceptionStateSwap& operator=(const ExceptionStateSwap&) = delete;

 private:
  ExceptionState* globals_;
  ExceptionState& stack_state_;
  ExceptionState thread_state_;
};

}  // namespace BT::detail
