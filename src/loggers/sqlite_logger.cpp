// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/bt_sqlite_logger.h"

#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <limits>
#include <mutex>
#include <system_error>

#include "behaviortree_cpp/xml_parsing.h"
#include "loggers/record_queue.h"
#include "loggers/write_signals.h"

namespace BT {

namespace {

// No IDLE -> RUNNING recorded for a node: a clock's times may be negative
// (a ManualClock before its epoch), so no time can mean it.
constexpr int64_t kNoStart = std::numeric_limits<int64_t>::min();

struct TransitionRow {
  int64_t timestamp_us;
  int64_t duration_us;
  uint16_t uid;
  NodeStatus status;
  std::string extra;  // empty (no allocation) unless an extra callback is set
};

constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS Transitions ("
    "  timestamp  INTEGER PRIMARY KEY NOT NULL,"
    "  session_id INTEGER NOT NULL,"
    "  node_uid   INTEGER NOT NULL,"
    "  duration   INTEGER,"
    "  state      INTEGER NOT NULL,"
    "  extra_data VARCHAR );"
    "CREATE TABLE IF NOT EXISTS Nodes ("
    "  session_id INTEGER NOT NULL,"
    "  fullpath   VARCHAR,"
    "  node_uid   INTEGER NOT NULL );"
    "CREATE TABLE IF NOT EXISTS Definitions ("
    "  session_id INTEGER PRIMARY KEY AUTOINCREMENT,"
    "  date       TEXT NOT NULL,"
    "  xml_tree   TEXT NOT NULL);";

/// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw RuntimeError("Failed to prepare statement: ", sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return stmt_; }

  /// Steps once and resets, for INSERTs.
  void run() {
    const int rc = tryRun();
    if (rc != SQLITE_DONE) {
      throwFailed(rc);
    }
  }

  /// Steps once and resets; SQLite's result code (SQLITE_DONE on success).
  int tryRun() {
    const int rc = sqlite3_step(stmt_);
    sqlite3_reset(stmt_);
    return rc;
  }

  /// Binds text (copied: SQLITE_TRANSIENT). Out of memory the parameter is
  /// left NULL and the step goes on (SQLite clears its failure flag when the
  /// bind returns): the INSERT then failed a NOT NULL constraint, an error
  /// that blamed the file.
  void bindText(int index, const std::string& text) {
    const int rc = sqlite3_bind_text(stmt_, index, text.c_str(),
                                     static_cast<int>(text.size()), SQLITE_TRANSIENT);
    if (rc != SQLITE_OK) {
      throw RuntimeError("Failed to bind a statement's parameter: ", sqlite3_errstr(rc));
    }
  }

  /// The code and SQLite's text for it (e.g. 5, "database is locked").
  [[noreturn]] void throwFailed(int rc) const {
    throw RuntimeError("Failed to execute statement: ", std::to_string(rc), " (",
                       sqlite3_errmsg(db_), ")");
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

void execOrThrow(sqlite3* db, const std::string& sql) {
  char* message = nullptr;
  if (const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
      rc != SQLITE_OK) {
    // No message when memory ran out for it too: the code's text says so.
    const std::string text = message != nullptr ? message : sqlite3_errstr(rc);
    sqlite3_free(message);
    throw RuntimeError("SQL error: ", text);
  }
}

}  // namespace

struct SqliteLogger::PImpl {
  sqlite3* db = nullptr;
  std::string path;     // named in every message about the file
  std::mutex db_mutex;  // the writer thread and flush()/execSqlStatement()
  int64_t session_id = 0;
  std::unique_ptr<Statement> insert_transition;

  // Tick-thread state: the times rows are measured with (durations).
  int64_t last_timestamp_us = 0;
  std::vector<int64_t> running_since_by_uid;  // kNoStart: none recorded
  ExtraCallback extra_callback;
  std::mutex extra_mutex;

  detail::RecordQueue<TransitionRow> queue;
  std::vector<TransitionRow> batch;  // owned by the writer
  std::vector<TransitionRow> retained;  // rows a locked file kept back (writer)
  static constexpr size_t kMaxRetainedRows = 1 << 20;
  // The writer's lowest free timestamp: rows are stored at
  // max(their time, this), so that a shift made after a collision (below)
  // keeps this logger's keys increasing.
  int64_t next_free_us = 0;
  detail::PeriodicWriter writer;

  ~PImpl() { close(); }

  void close() noexcept {
    insert_transition.reset();
    if (db != nullptr) {
      sqlite3_close(db);
      db = nullptr;
    }
  }

  // A constructor that fails on a file it created (a full disk, a file size
  // limit) leaves no empty file behind: SQLite writes a new file's first
  // page only when its first transaction commits, so the file is empty
  // then. One that holds anything (another process's, made meanwhile) stays.
  //
  // stat and unlink on the C string: std::filesystem's functions take a
  // path, which the std::string would have been converted into, an
  // allocation that out of memory threw out of this noexcept function
  // (std::terminate; found by tools.OutOfMemory.RunATreeWithLoggersFromOneOn).
  void removeIfCreatedEmpty(bool existed) noexcept {
    close();
    struct stat status {};
    if (!existed && ::stat(path.c_str(), &status) == 0 && S_ISREG(status.st_mode) &&
        status.st_size == 0) {
      ::unlink(path.c_str());
    }
  }

  // The schema, this session's rows, the statements: everything that reads
  // or writes the file before the first transition, in one transaction, so
  // that a file refused here (a Transitions table of another shape) keeps
  // its rows and gains no session.
  void prepareSession(const Tree& tree, const std::string& xml, bool append) {
    sqlite3_busy_timeout(db, 1000);
    execOrThrow(db, "BEGIN IMMEDIATE TRANSACTION;");
    try {
      writeSession(tree, xml, append);
      execOrThrow(db, "COMMIT;");
    } catch (...) {
      insert_transition.reset();
      sqlite3_exec(db, "ROLLBACK;", nullptr, nullptr, nullptr);
      throw;
    }
  }

  void writeSession(const Tree& tree, const std::string& xml, bool append) {
    execOrThrow(db, kSchema);
    if (!append) {
      execOrThrow(db,
                  "DELETE from Transitions; DELETE from Definitions; DELETE from Nodes;");
    }
    {
      Statement insert(db,
                       "INSERT into Definitions (date, xml_tree) "
                       "VALUES (datetime('now','localtime'), ?);");
      insert.bindText(1, xml);
      insert.run();
    }
    // This connection's own row: MAX(session_id) could be another logger's,
    // made in between on the same file.
    session_id = sqlite3_last_insert_rowid(db);
    uint16_t max_uid = 0;
    {
      // Columns by name, here and for Transitions: a table made by hand (or
      // by another tool) with the same columns in another order got each
      // value in the column at its position.
      Statement insert(
          db, "INSERT INTO Nodes (session_id, fullpath, node_uid) VALUES (?, ?, ?);");
      for (const auto& subtree : tree.subtrees) {
        for (const auto& node : subtree->nodes) {
          const std::string& node_path = node->fullPath();
          sqlite3_bind_int64(insert.get(), 1, session_id);
          insert.bindText(2, node_path);
          sqlite3_bind_int(insert.get(), 3, node->UID());
          insert.run();
          max_uid = std::max(max_uid, node->UID());
        }
      }
      running_since_by_uid.assign(size_t(max_uid) + 1, kNoStart);
    }
    insert_transition =
        std::make_unique<Statement>(db,
                                    "INSERT INTO Transitions (timestamp, session_id, "
                                    "node_uid, duration, state, extra_data) "
                                    "VALUES (?, ?, ?, ?, ?, ?);");
    // A key from an earlier session of this file must stay unique. The
    // writer's keys start after it, not the tick side's times: a file whose
    // keys lie ahead of this clock (a simulated clock's session) would have
    // given every row 1 µs after the previous one, and durations of 1 µs.
    next_free_us = afterLargestStoredTimestamp();
    refuseTableThatRejectsRows(max_uid);
  }

  // The parameters of insert_transition for `row`, stored at `timestamp`
  // (the text is not copied: `row` outlives the step).
  void bindTransition(const TransitionRow& row, int64_t timestamp) {
    sqlite3_stmt* stmt = insert_transition->get();
    sqlite3_bind_int64(stmt, 1, timestamp);
    sqlite3_bind_int64(stmt, 2, session_id);
    sqlite3_bind_int(stmt, 3, row.uid);
    sqlite3_bind_int64(stmt, 4, row.duration_us);
    sqlite3_bind_int(stmt, 5, static_cast<int>(row.status));
    sqlite3_bind_text(stmt, 6, row.extra.c_str(), static_cast<int>(row.extra.size()),
                      SQLITE_STATIC);
  }

  // One row as the writer inserts them, rolled back. A Transitions table
  // made elsewhere with a column this logger cannot fill (NOT NULL without
  // a default, a CHECK this row fails) made every batch fail later, each
  // reported as lost rows; it is refused here, the file left as it was. One
  // row cannot stand for all: a CHECK on the state, a UNIQUE over columns
  // that repeat, still fail later batches.
  void refuseTableThatRejectsRows(uint16_t uid) {
    execOrThrow(db, "SAVEPOINT canopy_probe_row;");
    const TransitionRow row{next_free_us, 0, uid, NodeStatus::IDLE, {}};
    bindTransition(row, next_free_us);
    const int rc = insert_transition->tryRun();
    if (rc == SQLITE_CONSTRAINT && next_free_us == std::numeric_limits<int64_t>::max() &&
        sqlite3_extended_errcode(db) == SQLITE_CONSTRAINT_PRIMARYKEY) {
      // The write lock is held: no other logger took the key meanwhile.
      throw RuntimeError("SqliteLogger: no timestamp is left after the file's largest (",
                         std::to_string(next_free_us), ")");
    }
    if ((rc & 0xFF) == SQLITE_CONSTRAINT) {
      throw RuntimeError(
          "SqliteLogger: the Transitions table refuses the rows it would "
          "write: ",
          sqlite3_errmsg(db));
    }
    if (rc != SQLITE_DONE) {
      insert_transition->throwFailed(rc);  // out of memory, a full disk: not the table
    }
    execOrThrow(db, "ROLLBACK TO canopy_probe_row; RELEASE canopy_probe_row;");
  }

  // The key after `key`; the largest key itself when `key` is that (a
  // hand-made file with the key INT64_MAX, refused by
  // refuseTableThatRejectsRows(); the increment overflowed).
  static int64_t keyAfter(int64_t key) {
    return key == std::numeric_limits<int64_t>::max() ? key : key + 1;
  }

  // MAX() of no rows is one NULL row (0), so anything but a row is an
  // error: out of memory, the step rolls the transaction back, and the
  // COMMIT after it failed with "no transaction is active" (taken for 0,
  // the key was also wrong).
  int64_t afterLargestStoredTimestamp() {
    Statement last(db, "SELECT MAX(timestamp) FROM Transitions;");
    const int rc = sqlite3_step(last.get());
    if (rc != SQLITE_ROW) {
      last.throwFailed(rc);
    }
    return keyAfter(sqlite3_column_int64(last.get(), 0));
  }

  // Returns false when the rows stay for a later call (the file was locked).
  bool drain() {
    std::lock_guard<std::mutex> lock(db_mutex);
    // SQLite's write past a file size limit (ulimit -f) fails (EFBIG, "disk
    // I/O error") once its SIGXFSZ is blocked: the batch is reported lost,
    // as on a full disk, instead of the program ending (exit 153).
    const detail::FileSizeSignalGuard no_sigxfsz;
    queue.takeInto(batch);  // out of memory, the rows stay queued (and it throws)
    if (!retained.empty()) {
      // The rows a locked file kept back go first, in their order.
      try {
        retained.insert(retained.end(), std::make_move_iterator(batch.begin()),
                        std::make_move_iterator(batch.end()));
      } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "SqliteLogger: %zu transitions lost ('%s'): out of memory\n",
                     batch.size(), path.c_str());
        batch.clear();  // the kept-back rows stay first
        return true;
      }
      batch.swap(retained);
      retained.clear();
    }
    if (batch.empty()) {
      return true;
    }
    // One transaction per batch: one disk sync instead of one per row.
    // IMMEDIATE takes the write lock at the start, waiting for it in the
    // busy handler: a deferred transaction that read a key (a collision,
    // below) and then wrote got SQLITE_BUSY at once while another
    // connection wrote, with no wait.
    const int64_t next_free_before = next_free_us;  // the rollback's too
    const auto locked = [](int rc) {
      return (rc & 0xFF) == SQLITE_BUSY || (rc & 0xFF) == SQLITE_LOCKED;
    };
    const auto roll_back = [&] {
      sqlite3_exec(db, "ROLLBACK;", nullptr, nullptr, nullptr);
      next_free_us = next_free_before;
    };
    const auto keep_for_later = [&] {
      roll_back();
      if (batch.size() > kMaxRetainedRows) {
        std::fprintf(stderr,
                     "SqliteLogger: %zu transitions lost ('%s'): the file stays locked\n",
                     batch.size(), path.c_str());
        return true;
      }
      // Other writers held the file longer than the busy timeout (two
      // processes ticking flat out on one file lost thousands of rows
      // here): the rows wait for the next drain, bounded in number.
      retained.swap(batch);
      return false;
    };
    try {
      const int begin =
          sqlite3_exec(db, "BEGIN IMMEDIATE TRANSACTION;", nullptr, nullptr, nullptr);
      if (locked(begin)) {
        return keep_for_later();
      }
      if (begin != SQLITE_OK) {
        throw RuntimeError("SQL error: ", sqlite3_errmsg(db));
      }
      sqlite3_stmt* stmt = insert_transition->get();
      for (const TransitionRow& row : batch) {
        int64_t timestamp = std::max(row.timestamp_us, next_free_us);
        bindTransition(row, timestamp);
        int rc = insert_transition->tryRun();
        if (rc == SQLITE_CONSTRAINT &&
            sqlite3_extended_errcode(db) == SQLITE_CONSTRAINT_PRIMARYKEY) {
          // The timestamp is the table's key (4.x's schema), and another
          // logger of this file (another tree, another process) took it.
          // The row moves past every stored one instead of being lost; the
          // durations stay the measured ones.
          timestamp = afterLargestStoredTimestamp();
          sqlite3_bind_int64(stmt, 1, timestamp);
          rc = insert_transition->tryRun();
        }
        if (locked(rc)) {
          return keep_for_later();  // a spilled cache needed readers gone
        }
        if (rc != SQLITE_DONE) {
          insert_transition->throwFailed(rc);
        }
        next_free_us = keyAfter(timestamp);
      }
      const int commit = sqlite3_exec(db, "COMMIT;", nullptr, nullptr, nullptr);
      if (locked(commit)) {
        return keep_for_later();  // readers kept the file past the timeout
      }
      if (commit != SQLITE_OK) {
        throw RuntimeError("SQL error: ", sqlite3_errmsg(db));
      }
    } catch (const std::exception& err) {
      roll_back();
      // A background thread has nobody to throw to: report and go on.
      std::fprintf(stderr, "SqliteLogger: %zu transitions lost ('%s'): %s\n", batch.size(),
                   path.c_str(), err.what());
    }
    return true;
  }
};

SqliteLogger::SqliteLogger(const Tree& tree, std::filesystem::path const& file,
                           bool append)
    : _p(std::make_unique<PImpl>()) {
  const auto extension = file.extension();
  if (extension != ".db3" && extension != ".btdb") {
    throw RuntimeError("SqliteLogger: the file extension must be [.db3] or [.btdb]");
  }
  // Before the open: a tree that cannot be written leaves no empty file.
  const std::string xml = detail::writeTreeXmlForObservers(tree);
  std::error_code no_file;
  const bool existed = std::filesystem::exists(file, no_file);
  _p->path = file.string();
  if (sqlite3_open_v2(file.string().c_str(), &_p->db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    std::string message = _p->db != nullptr ? sqlite3_errmsg(_p->db) : "out of memory";
    // SQLite's text alone ("unable to open database file") does not say why.
    if (const int error = _p->db != nullptr ? sqlite3_system_errno(_p->db) : 0;
        error != 0) {
      message.append(": ").append(
          std::error_code(error, std::generic_category()).message());
    }
    // The open creates the file before it can fail (out of memory after it).
    _p->removeIfCreatedEmpty(existed);
    throw RuntimeError("Cannot open database: ", message, " ('", file.string(), "')");
  }
  try {
    const detail::FileSizeSignalGuard no_sigxfsz;  // an error naming the file
    _p->prepareSession(tree, xml, append);
  } catch (const RuntimeError& err) {
    _p->removeIfCreatedEmpty(existed);
    // SQLite opens the file lazily: that it is not a database, is locked or
    // cannot be written shows here. The spec's texts, then the path.
    throw RuntimeError(err.what(), " ('", _p->path, "')");
  } catch (...) {
    _p->removeIfCreatedEmpty(existed);
    throw;
  }
  enableTransitionToIdle(true);
  // Unsubscribed here if either fails: the base class's destructor comes
  // after `_p` is freed, which a transition of another thread's tick would
  // use meanwhile.
  try {
    subscribeToTreeChanges(tree.rootNode());
    _p->writer.start(
        std::chrono::milliseconds(10), [this] { _p->drain(); }, "SqliteLogger");
  } catch (...) {
    unsubscribeFromTreeChanges();
    throw;
  }
}

SqliteLogger::~SqliteLogger() {
  unsubscribeFromTreeChanges();
  _p->writer.stop();  // inserts the last rows
  // Rows a locked file kept back: a few more tries, each waiting up to the
  // busy timeout, then they are reported lost.
  for (int attempt = 0; attempt < 5; attempt++) {
    try {
      if (_p->drain()) {
        break;
      }
    } catch (const std::bad_alloc&) {  // NOLINT(bugprone-empty-catch): counted below
    }
  }
  if (!_p->retained.empty()) {
    std::fprintf(stderr,
                 "SqliteLogger: %zu transitions lost ('%s'): the file stayed locked\n",
                 _p->retained.size(), _p->path.c_str());
  }
  if (const size_t unwritten = _p->queue.pending(); unwritten > 0) {
    std::fprintf(stderr, "SqliteLogger: %zu transitions lost ('%s'): out of memory\n",
                 unwritten, _p->path.c_str());
  }
  std::lock_guard<std::mutex> lock(_p->db_mutex);
  sqlite3_db_cacheflush(_p->db);
  char* message = nullptr;
  if (const int rc = sqlite3_exec(_p->db, "PRAGMA optimize;", nullptr, nullptr, &message);
      rc != SQLITE_OK) {
    std::fprintf(stderr, "SqliteLogger: PRAGMA optimize failed ('%s'): %s\n",
                 _p->path.c_str(), message != nullptr ? message : sqlite3_errstr(rc));
  }
  sqlite3_free(message);
}

void SqliteLogger::setAdditionalCallback(ExtraCallback func) {
  std::lock_guard<std::mutex> lock(_p->extra_mutex);
  _p->extra_callback = std::move(func);
}

void SqliteLogger::callback(Duration timestamp, const TreeNode& node,
                            NodeStatus prev_status, NodeStatus status) {
  int64_t now_us =
      std::chrono::duration_cast<std::chrono::microseconds>(timestamp).count();
  if (relativeTimestamps()) {
    now_us += std::chrono::duration_cast<std::chrono::microseconds>(
                  firstTimestamp().time_since_epoch())
                  .count();
  }
  // The timestamp is the primary key: strictly increasing within the logger.
  const int64_t ts = std::max(_p->last_timestamp_us + 1, now_us);
  _p->last_timestamp_us = ts;

  const uint16_t uid = node.UID();
  int64_t duration = 0;
  if (uid < _p->running_since_by_uid.size()) {
    int64_t& since = _p->running_since_by_uid[uid];
    // Measured on the clock's times, not the keys: transitions that share a
    // time (every one of a tick on a ManualClock) get keys 1 µs apart, and
    // the keys' difference made a 1.5 s Sleep last 1,499,997 µs.
    if (prev_status == NodeStatus::IDLE && status == NodeStatus::RUNNING) {
      since = now_us;
    } else if (prev_status == NodeStatus::RUNNING && status != NodeStatus::RUNNING) {
      // Since the last IDLE -> RUNNING (12 §5): the start is kept, so a
      // node a user's control ticks again without a reset (SUCCESS ->
      // RUNNING -> SUCCESS) measures from it too. 4.x stored the absolute
      // time when no start was recorded; 0 here.
      // (Never negative: a user's clock may be set back, a simulation
      // restarted.)
      duration = since != kNoStart ? std::max<int64_t>(0, now_us - since) : 0;
    }
  }
  TransitionRow row{ts, duration, uid, status, {}};
  {
    std::lock_guard<std::mutex> lock(_p->extra_mutex);
    if (_p->extra_callback) {
      row.extra = _p->extra_callback(timestamp, node, prev_status, status);
    }
  }
  _p->queue.push(std::move(row));
}

void SqliteLogger::execSqlStatement(std::string statement) {
  std::lock_guard<std::mutex> lock(_p->db_mutex);
  const detail::FileSizeSignalGuard no_sigxfsz;
  execOrThrow(_p->db, statement);
}

void SqliteLogger::flush() {
  _p->drain();
  std::lock_guard<std::mutex> lock(_p->db_mutex);
  sqlite3_db_cacheflush(_p->db);
}

}  // namespace BT
