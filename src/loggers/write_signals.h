// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The signals a logger's write may raise, which by default end the program:
// SIGPIPE (a pipe whose reader went away) and SIGXFSZ (the process's file
// size limit). A logger's writes block them, so that such a write is a
// failed write, reported like any other (LogFile, SqliteLogger).
#pragma once

#include <pthread.h>
#include <sys/resource.h>

#include <cerrno>
#include <csignal>
#include <ctime>
#include <optional>

namespace BT::detail {

// While alive, `signal` is blocked on this thread, and the one a write here
// raised is consumed: SIGPIPE (EPIPE: the pipe's reader went away) or
// SIGXFSZ (EFBIG: the file reached the process's file size limit) is a
// failed write, reported like any other, not the end of the whole program
// with no word. Only that one: the same signal another process sends
// meanwhile is left pending, and reaches the program's handler when the
// mask is restored (Linux takes the thread's own pending signal first),
// except after consumeIfPending() with no signal of our own pending.
// (An EFBIG of the file system's own maximum, which raises nothing, may
// consume such a SIGXFSZ from elsewhere; so may a limit another thread sets
// between the test and the write be missed: both accepted, both rare.)
class SignalBlocked {
 public:
  explicit SignalBlocked(int signal) : signal_(signal) {
    sigemptyset(&blocked_);
    sigaddset(&blocked_, signal_);
    pthread_sigmask(SIG_BLOCK, &blocked_, &previous_);
  }
  ~SignalBlocked() {
    if (raised_ && sigismember(&previous_, signal_) == 0) {
      const timespec no_wait{0, 0};
      // Retried when another signal's handler interrupts it: left pending,
      // the signal would end the program once the mask is restored.
      while (sigtimedwait(&blocked_, nullptr, &no_wait) < 0 && errno == EINTR) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SignalBlocked(const SignalBlocked&) = delete;
  SignalBlocked& operator=(const SignalBlocked&) = delete;

  /// For writes made by a library that does not say why they failed
  /// (SQLite): the signal, if one is pending now, is consumed.
  void consumeIfPending() {
    sigset_t pending;
    raised_ = raised_ || (sigpending(&pending) == 0 && sigismember(&pending, signal_) == 1);
  }

  /// A write failed with `error`: the signal it raised, if it is ours, is consumed.
  void writeFailed(int error) {
    raised_ = raised_ || (signal_ == SIGPIPE && error == EPIPE) ||
              (signal_ == SIGXFSZ && error == EFBIG);
  }

 private:
  int signal_;
  sigset_t blocked_;
  sigset_t previous_;
  bool raised_ = false;
};

/// Whether a file size limit is set (ulimit -f): a write past it raises SIGXFSZ.
inline bool underFileSizeLimit() {
  struct rlimit limit {};
  return ::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY;
}

/// While alive, SIGXFSZ is blocked on this thread if a file size limit is
/// set, and one pending at its end is consumed: for the writes of a library
/// that does not say why they failed (SQLite reports "disk I/O error").
class FileSizeSignalGuard {
 public:
  FileSizeSignalGuard() {
    if (underFileSizeLimit()) {
      blocked_.emplace(SIGXFSZ);
    }
  }
  ~FileSizeSignalGuard() {
    if (blocked_) {
      blocked_->consumeIfPending();  // before the member restores the mask
    }
  }
  FileSizeSignalGuard(const FileSizeSignalGuard&) = delete;
  FileSizeSignalGuard& operator=(const FileSizeSignalGuard&) = delete;

 private:
  std::optional<SignalBlocked> blocked_;
};

}  // namespace BT::detail
