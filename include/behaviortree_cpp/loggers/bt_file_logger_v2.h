// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <filesystem>
#include <memory>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/abstract_logger.h"

namespace BT {

/// Writes the transitions of a tree to a .btlog file (the format Groot2
/// replays; see docs/formats/btlog.md). The tick thread only copies each
/// change, as recorded, to a queue; a background thread turns them into the
/// 9-byte records, writes and flushes them every 10 ms.
class FileLogger2 : public StatusChangeLogger {
 public:
  /// RuntimeError if the extension is not .btlog or the file cannot be opened.
  FileLogger2(const Tree& tree, std::filesystem::path const& filepath);
  ~FileLogger2() override;

  FileLogger2(const FileLogger2&) = delete;
  FileLogger2& operator=(const FileLogger2&) = delete;

  void callback(Duration timestamp, const TreeNode& node, NodeStatus prev_status,
                NodeStatus status) override;

  /// Writes what is buffered and flushes the file.
  void flush() override;

 private:
  // Canopy: a plain FileLogger2 takes a tick's changes in one batch (one
  // lock for all its records); subclasses keep one callback() per change.
  bool batchesTransitions() const override;
  void onTransitions(const detail::Transition* first, size_t count,
                     const detail::TransitionStamps& stamps) override;

  struct PImpl;
  std::unique_ptr<PImpl> _p;
};

}  // namespace BT
