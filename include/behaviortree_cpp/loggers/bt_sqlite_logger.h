// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/abstract_logger.h"

namespace BT {

/// Logs the transitions of a tree into an SQLite database (tables
/// Transitions, Nodes and Definitions; docs/formats/sqlite.md). The tick
/// thread queues a record; a background thread inserts the queued records
/// every 10 ms inside one transaction, so ticking at kHz rates is fine.
/// Available when Canopy is built with BTCPP_SQLITE_LOGGING (the default).
class SqliteLogger : public StatusChangeLogger {
 public:
  /// `file` must end in .db3 or .btdb. With `append` false the three tables
  /// are emptied first; session ids keep growing either way.
  SqliteLogger(const Tree& tree, std::filesystem::path const& file, bool append = false);
  ~SqliteLogger() override;

  SqliteLogger(const SqliteLogger&) = delete;
  SqliteLogger& operator=(const SqliteLogger&) = delete;

  /// Returns the text stored in `extra_data`; called on the tick thread,
  /// inside callback().
  using ExtraCallback =
      std::function<std::string(Duration, const TreeNode&, NodeStatus, NodeStatus)>;
  void setAdditionalCallback(ExtraCallback func);

  void callback(Duration timestamp, const TreeNode& node, NodeStatus prev_status,
                NodeStatus status) override;

  /// Runs arbitrary SQL on the database; RuntimeError("SQL error: ...") on failure.
  void execSqlStatement(std::string statement);

  /// Inserts the queued transitions now and flushes SQLite's cache to disk.
  void flush() override;

 private:
  struct PImpl;
  std::unique_ptr<PImpl> _p;
};

}  // namespace BT
