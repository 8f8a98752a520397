// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <memory>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/abstract_logger.h"

namespace BT {

/// Writes the transitions of a tree as a Chrome trace-event JSON file, which
/// opens in chrome://tracing and Perfetto: RUNNING begins a slice, leaving
/// RUNNING (completed or halted) ends it, a node that completes without
/// running is an instant.
/// The tick thread only queues a small record; a background thread formats
/// and writes it. The file is complete (closed with "]}") when the logger is
/// destroyed. Unlike 4.x, several instances may be active at once and no
/// signal handler is installed (see docs/compat.md).
class MinitraceLogger : public StatusChangeLogger {
 public:
  /// RuntimeError if the file cannot be opened.
  MinitraceLogger(const BT::Tree& tree, const char* filename_json);
  ~MinitraceLogger() override;

  MinitraceLogger(const MinitraceLogger&) = delete;
  MinitraceLogger& operator=(const MinitraceLogger&) = delete;

  void callback(Duration timestamp, const TreeNode& node, NodeStatus prev_status,
                NodeStatus status) override;

  /// Writes what is buffered and flushes the file.
  void flush() override;

 private:
  struct PImpl;
  std::unique_ptr<PImpl> _p;
};

}  // namespace BT
