// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "loggers/log_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <optional>

#include "behaviortree_cpp/exceptions.h"
#include "loggers/write_signals.h"

namespace BT::detail {

LogFile::~LogFile() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

std::string LogFile::open(const std::filesystem::path& path) {
  if (fd_ >= 0) {
    return "the log file is already open";  // one file per LogFile
  }
  path_ = path.string();
  // Not truncated by open(): a regular file another logger writes (in this
  // process or another) is refused first. Truncated under it, the other
  // logger went on writing at its offset, after a hole of NUL bytes, and
  // neither log could be read.
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    return std::strerror(errno);
  }
  if (fd_ <= STDERR_FILENO) {
    // A program started with stdout or stderr closed gets the lowest free
    // descriptor here: the file then took what the program printed there
    // (a StdCoutLogger's lines, the library's warnings) and was unreadable.
    const int above = ::fcntl(fd_, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
    const int error = errno;
    ::close(fd_);
    fd_ = above;
    if (fd_ < 0) {
      return std::strerror(error);
    }
  }
  struct stat info {};
  if (::fstat(fd_, &info) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    return std::strerror(error);
  }
  regular_ = S_ISREG(info.st_mode);
  if (regular_) {
    // Only regular files: two loggers may well share /dev/null.
    // Another failure (ENOLCK on a file system without locks) leaves the
    // file unlocked, as before: only a lock held elsewhere refuses it.
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
      ::close(fd_);
      fd_ = -1;
      return "another logger is writing it (it holds a lock on the file)";
    }
    if (::ftruncate(fd_, 0) != 0) {
      const int error = errno;
      ::close(fd_);
      fd_ = -1;
      return std::strerror(error);
    }
  }
  return {};
}

size_t LogFile::writeUntilError(const char* data, size_t size, int& error) const {
  error = 0;
  if (size == 0) {
    return 0;
  }
  // A regular file raises no SIGPIPE, and SIGXFSZ only under a file size
  // limit (ulimit -f, or one set since the file was opened: one system call
  // per batch): usually its writes need no signal mask.
  std::optional<SignalBlocked> no_signal;
  if (!regular_) {
    no_signal.emplace(SIGPIPE);
  } else if (underFileSizeLimit()) {
    no_signal.emplace(SIGXFSZ);
  }
  size_t done = 0;
  while (done < size) {
    const ssize_t wrote = ::write(fd_, data + done, size - done);
    if (wrote > 0) {
      done += static_cast<size_t>(wrote);
    } else if (!(wrote < 0 && errno == EINTR)) {
      // A write of 0 bytes makes no progress: a failure too.
      error = wrote < 0 ? errno : ENOSPC;
      if (no_signal) {
        no_signal->writeFailed(error);
      }
      break;
    }
  }
  return done;
}

size_t LogFile::writeAll(const char* data, size_t size) {
  int error = 0;
  const size_t done = writeUntilError(data, size, error);
  if (done < size) {
    failed_ = true;
    std::fprintf(stderr, "%s: cannot write the file '%s' (%s): the log ends here\n", owner_,
                 path_.c_str(), std::strerror(error));
  }
  return done;
}

void LogFile::writeHeader(const char* data, size_t size) {
  int error = 0;
  if (writeUntilError(data, size, error) < size) {
    throw RuntimeError(owner_, ": cannot write the file '", path_, "': ", std::strerror(error));
  }
}

void LogFile::writeRecords(const char* data, size_t size, size_t item_size) {
  const size_t items = item_size == 0 ? 0 : size / item_size;
  if (failed_) {
    lost_items_ += items;
    return;
  }
  const size_t done = writeAll(data, size);
  if (done < size) {
    lost_items_ += items - done / item_size;  // a record cut short did not reach it
  }
}

void LogFile::writeItems(const char* data, size_t size, const std::vector<size_t>& item_ends) {
  if (failed_) {
    lost_items_ += item_ends.size();
    return;
  }
  const size_t done = writeAll(data, size);
  if (done < size) {
    const auto whole = std::upper_bound(item_ends.begin(), item_ends.end(), done);
    lost_items_ += static_cast<size_t>(item_ends.end() - whole);
  }
}

void LogFile::reportLost() {
  if (lost_items_ > 0) {
    std::fprintf(stderr, "%s: %s not written to '%s': %zu\n", owner_, items_, path_.c_str(),
                 lost_items_);
    lost_items_ = 0;
  }
}

}  // namespace BT::detail
