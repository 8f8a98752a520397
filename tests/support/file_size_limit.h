// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A disk that fills up, for the tests of the loggers' write errors: while a
// FileSizeLimit lives, no file of the process may grow past `bytes` (a write
// beyond fails with EFBIG, and its SIGXFSZ is ignored, or left to end the
// process for the tests of code that must block it). The previous limit and
// signal disposition come back at its end.
#pragma once

#include <sys/resource.h>

#include <csignal>

namespace canopy_test {

class FileSizeLimit {
 public:
  /// `ignore_signal` false keeps SIGXFSZ's default action (the end of the
  /// process): for the tests of the code that must not raise it.
  explicit FileSizeLimit(rlim_t bytes, bool ignore_signal = true) {
    getrlimit(RLIMIT_FSIZE, &previous_);
    previous_handler_ = std::signal(SIGXFSZ, ignore_signal ? SIG_IGN : SIG_DFL);
    rlimit limited = previous_;
    limited.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limited);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit previous_{};
  void (*previous_handler_)(int) = nullptr;
};

}  // namespace canopy_test
