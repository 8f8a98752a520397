// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "loggers/log_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "behaviortree_cpp/exceptions.h"

namespace BT::detail {

LogFile::~LogFile() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

int LogFile::open(const std::filesystem::path& path) {
  path_ = path.string();
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  return fd_ >= 0 ? 0 : errno;
}

size_t LogFile::writeUntilError(const char* data, size_t size, int& error) const {
  error = 0;
  size_t done = 0;
  while (done < size) {
    const ssize_t wrote = ::write(fd_, data + done, size - done);
    if (wrote > 0) {
      done += static_cast<size_t>(wrote);
    } else if (!(wrote < 0 && errno == EINTR)) {
      // A write of 0 bytes makes no progress: a failure too.
      error = wrote < 0 ? errno : ENOSPC;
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
