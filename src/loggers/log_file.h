// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The output file of a logger whose writer runs in the background
// (FileLogger2, MinitraceLogger). A write that fails (a full disk, a file
// that cannot hold data such as /dev/full) has nobody to throw to, and an
// unchecked std::ofstream dropped every later write in silence: the first
// failure is reported on stderr, naming the file, the log is kept as written
// up to there (nothing is appended after a gap), and at close the number of
// items that were not written is reported.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>

namespace BT::detail {

class LogFile {
 public:
  /// `owner` names the logger in messages ("FileLogger2"), `items` what it
  /// writes ("transitions").
  LogFile(const char* owner, const char* items) : owner_(owner), items_(items) {}

  /// Opens `path` truncated; false if it cannot be opened.
  bool open(const std::filesystem::path& path, std::ios::openmode mode);

  /// Writes and flushes what a constructor writes first: a RuntimeError
  /// naming the file if it cannot be written.
  void writeHeader(const char* data, size_t size);

  /// Writes `size` bytes holding `items` log items; after a failure they
  /// only count as lost.
  void write(const char* data, size_t size, size_t items);
  /// Flushes; reports the first failure on stderr.
  void flush();

  /// Reports, once, how many items were not written. Called by the logger's
  /// destructor after its last write.
  void reportLost();

  bool failed() const noexcept { return failed_; }

 private:
  void noteFailure(int error);

  const char* owner_;
  const char* items_;
  std::string path_;
  std::ofstream file_;
  bool failed_ = false;
  size_t pending_items_ = 0;  // written since the last successful flush
  size_t lost_items_ = 0;
};

}  // namespace BT::detail
