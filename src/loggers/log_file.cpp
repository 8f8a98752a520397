// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "loggers/log_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "behaviortree_cpp/exceptions.h"

namespace BT::detail {

bool LogFile::open(const std::filesystem::path& path, std::ios::openmode mode) {
  path_ = path.string();
  file_.open(path, mode | std::ios::trunc);
  return static_cast<bool>(file_);
}

void LogFile::writeHeader(const char* data, size_t size) {
  errno = 0;
  file_.write(data, static_cast<std::streamsize>(size));
  file_.flush();
  if (!file_) {
    const int error = errno;
    throw RuntimeError(owner_, ": cannot write the file '", path_,
                       "': ", error != 0 ? std::strerror(error) : "write failed");
  }
}

void LogFile::write(const char* data, size_t size, size_t items) {
  if (failed_) {
    lost_items_ += items;
    return;
  }
  errno = 0;
  file_.write(data, static_cast<std::streamsize>(size));
  pending_items_ += items;
  if (!file_) {
    noteFailure(errno);
  }
}

void LogFile::flush() {
  if (failed_) {
    return;
  }
  errno = 0;
  file_.flush();
  if (!file_) {
    noteFailure(errno);
    return;
  }
  pending_items_ = 0;
}

void LogFile::noteFailure(int error) {
  // What was buffered since the last good flush may be partly on disk; the
  // readers ignore a record cut short at the end.
  failed_ = true;
  lost_items_ += pending_items_;
  pending_items_ = 0;
  std::fprintf(stderr, "%s: cannot write the file '%s' (%s): the log ends here\n", owner_,
               path_.c_str(), error != 0 ? std::strerror(error) : "write failed");
}

void LogFile::reportLost() {
  if (lost_items_ > 0) {
    std::fprintf(stderr, "%s: %s not written to '%s': %zu\n", owner_, items_, path_.c_str(),
                 lost_items_);
    lost_items_ = 0;
  }
}

}  // namespace BT::detail
