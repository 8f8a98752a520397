// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The output file of a logger whose writer runs in the background
// (FileLogger2, MinitraceLogger). A write that fails (a full disk, a file
// that cannot hold data such as /dev/full) has nobody to throw to, and an
// unchecked std::ofstream dropped every later write in silence. Here the
// first failure is reported on stderr, naming the file; the file keeps what
// reached it and gets nothing after (a std::ofstream would write its buffer
// again when closed, once the disk had room: a gap, then a stale fragment);
// at close, the number of items that did not reach it is reported.
//
// Writes go straight to the file descriptor, unbuffered: the loggers hand
// over whole batches, and each write's outcome is then known exactly.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace BT::detail {

class LogFile {
 public:
  /// `owner` names the logger in messages ("FileLogger2"), `items` what it
  /// writes ("transitions").
  LogFile(const char* owner, const char* items) : owner_(owner), items_(items) {}
  ~LogFile();
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;

  /// Creates or truncates `path`: empty, or why it was refused (for the
  /// caller's message: a missing directory, a permission, a regular file
  /// that another logger holds locked).
  std::string open(const std::filesystem::path& path);

  /// What a constructor writes first: a RuntimeError naming the file if it
  /// cannot be written.
  void writeHeader(const char* data, size_t size);

  /// Writes `size` bytes of items of `item_size` bytes each.
  void writeRecords(const char* data, size_t size, size_t item_size);
  /// Writes `size` bytes of items ending at the offsets `item_ends`
  /// (increasing, the last one `size`).
  void writeItems(const char* data, size_t size, const std::vector<size_t>& item_ends);

  /// Reports, once, how many items did not reach the file. Called by the
  /// logger's destructor after its last write.
  void reportLost();

 private:
  // Bytes of `data` that reached the file; `error` the errno that stopped
  // the rest (0 when all did).
  size_t writeUntilError(const char* data, size_t size, int& error) const;
  // The same, reporting a failure once on stderr.
  size_t writeAll(const char* data, size_t size);

  const char* owner_;
  const char* items_;
  std::string path_;
  int fd_ = -1;
  bool regular_ = false;  // a regular file (writes raise no SIGPIPE)
  bool failed_ = false;
  size_t lost_items_ = 0;
};

}  // namespace BT::detail
