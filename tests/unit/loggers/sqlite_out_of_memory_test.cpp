// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// SqliteLogger when SQLite's own memory runs out. SQLite allocates with
// malloc, which the suite's counting allocator (operator new) does not see;
// SQLite lets a program give it its allocator instead
// (sqlite3_config(SQLITE_CONFIG_MALLOC)), so each of its allocations can be
// made to fail in turn. Found by tools.OutOfMemory.RunATreeWithLoggers: a
// failed step that SQLite answers by rolling the transaction back was taken
// for an empty table, and the constructor then said "cannot commit - no
// transaction is active", blaming the file.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <filesystem>
#include <regex>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_sqlite_logger.h"
#include "test_nodes.h"

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

// SQLite's allocator, forwarding to the default one, with one allocation
// (counted across threads) made to fail on request.
class FailingSqliteMemory {
 public:
  FailingSqliteMemory() {
    EXPECT_EQ(sqlite3_shutdown(), SQLITE_OK);
    EXPECT_EQ(sqlite3_config(SQLITE_CONFIG_GETMALLOC, &real_), SQLITE_OK);
    sqlite3_mem_methods methods = real_;
    methods.xMalloc = [](int size) { return failNow() ? nullptr : real_.xMalloc(size); };
    methods.xRealloc = [](void* memory, int size) {
      return failNow() ? nullptr : real_.xRealloc(memory, size);
    };
    EXPECT_EQ(sqlite3_config(SQLITE_CONFIG_MALLOC, &methods), SQLITE_OK);
    EXPECT_EQ(sqlite3_initialize(), SQLITE_OK);
  }
  ~FailingSqliteMemory() {
    sqlite3_shutdown();
    sqlite3_config(SQLITE_CONFIG_MALLOC, &real_);
    sqlite3_initialize();
  }
  FailingSqliteMemory(const FailingSqliteMemory&) = delete;
  FailingSqliteMemory& operator=(const FailingSqliteMemory&) = delete;

  /// The allocation after `allocations` more fails (-1: none fails), and
  /// with `from_then_on` every later one too.
  static void failAfter(long allocations, bool from_then_on = false) {
    from_then_on_ = from_then_on;
    countdown_ = allocations;
  }
  static bool failed() { return failures_.load() > 0; }
  static void resetFailures() { failures_ = 0; }

 private:
  static bool failNow() {
    long left = countdown_.load();
    if (left == 0 && from_then_on_) {
      ++failures_;
      return true;
    }
    while (left >= 0) {
      if (countdown_.compare_exchange_weak(left, left - 1)) {
        if (left == 0) {
          ++failures_;
          if (from_then_on_) {
            countdown_ = 0;
          }
          return true;
        }
        return false;
      }
    }
    return false;
  }

  static inline sqlite3_mem_methods real_{};
  static inline std::atomic<long> countdown_{-1};
  static inline std::atomic<long> failures_{0};
  static inline std::atomic<bool> from_then_on_{false};
};

long rowsOf(const std::filesystem::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  long rows = -1;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK &&
      sqlite3_step(statement) == SQLITE_ROW) {
    rows = static_cast<long>(sqlite3_column_int64(statement, 0));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return rows;
}

// The transitions stderr says were lost ("SqliteLogger: N transitions lost").
long reportedLost(const std::string& err) {
  static const std::regex lost("SqliteLogger: ([0-9]+) transitions lost");
  long total = 0;
  for (auto it = std::sregex_iterator(err.begin(), err.end(), lost);
       it != std::sregex_iterator(); ++it) {
    total += std::stol((*it)[1].str());
  }
  return total;
}

const char* const kTree = R"(
  <Sequence>
    <AsyncAction name="Work"/>
    <SyncAction name="Done"/>
  </Sequence>)";

// Ticks the tree to its end (Work: RUNNING once, then SUCCESS).
void runToTheEnd(BT::Tree& tree) {
  auto* work = canopy_test::findNode<canopy_test::AsyncAction>(tree, "Work");
  work->result = NodeStatus::RUNNING;
  tree.tickOnce();
  work->result = NodeStatus::SUCCESS;
  tree.tickOnce();
}

}  // namespace

// Each of the constructor's SQLite allocations fails in turn, alone or with
// every later one: it throws an error that says memory ran out (never one
// about the file or its SQL: with every later allocation failing, SQLite has
// no memory for its error text either, which read "unknown error"), and
// leaves no file it created behind.
class SqliteLoggerConstructorOutOfMemory : public testing::TestWithParam<bool> {};

TEST_P(SqliteLoggerConstructorOutOfMemory, SaysSo) {
  const bool from_then_on = GetParam();
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  const auto file = std::filesystem::temp_directory_path() /
                    ("oom_ctor_" + std::to_string(::getpid()) + ".db3");
  FailingSqliteMemory memory;
  int failed_constructions = 0;
  bool constructed_without_a_failure = false;
  for (long n = 0; n < 5000 && !constructed_without_a_failure; ++n) {
    std::filesystem::remove(file);
    FailingSqliteMemory::resetFailures();
    FailingSqliteMemory::failAfter(n, from_then_on);
    try {
      BT::SqliteLogger logger(tree, file);
      FailingSqliteMemory::failAfter(-1);
      constructed_without_a_failure = !FailingSqliteMemory::failed();
    } catch (const std::exception& error) {
      FailingSqliteMemory::failAfter(-1);
      ++failed_constructions;
      const std::string what = error.what();
      EXPECT_NE(what.find("out of memory"), std::string::npos)
          << "allocation " << n << ": " << what;
      EXPECT_FALSE(std::filesystem::exists(file) && std::filesystem::file_size(file) == 0)
          << "allocation " << n << " left an empty file";
    }
  }
  FailingSqliteMemory::failAfter(-1);
  EXPECT_TRUE(constructed_without_a_failure);
  EXPECT_GT(failed_constructions, 20);  // the sweep did make allocations fail
  std::filesystem::remove(file);
}

INSTANTIATE_TEST_SUITE_P(OneAllocationOrFromThenOn, SqliteLoggerConstructorOutOfMemory,
                         testing::Bool());

// Once the logger exists, each allocation of its writer fails in turn:
// every transition is in the file or reported lost on stderr, none vanishes.
TEST(SqliteLoggerOutOfMemory, EveryTransitionIsWrittenOrReportedLost) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  const auto file = std::filesystem::temp_directory_path() /
                    ("oom_writer_" + std::to_string(::getpid()) + ".db3");
  const std::string count = "SELECT COUNT(*) FROM Transitions";
  std::filesystem::remove(file);
  {
    BT::SqliteLogger logger(tree, file);
    runToTheEnd(tree);
  }
  const long all = rowsOf(file, count);
  ASSERT_GT(all, 4);

  FailingSqliteMemory memory;
  int runs_with_losses = 0;
  bool ran_without_a_failure = false;
  for (long n = 0; n < 2000 && !ran_without_a_failure; ++n) {
    std::filesystem::remove(file);
    testing::internal::CaptureStderr();
    {
      BT::SqliteLogger logger(tree, file);
      FailingSqliteMemory::resetFailures();
      FailingSqliteMemory::failAfter(n);
      runToTheEnd(tree);
    }  // the last rows are written here
    FailingSqliteMemory::failAfter(-1);
    ran_without_a_failure = !FailingSqliteMemory::failed();
    const std::string err = testing::internal::GetCapturedStderr();
    const long lost = reportedLost(err);
    runs_with_losses += lost > 0 ? 1 : 0;
    EXPECT_EQ(rowsOf(file, count) + lost, all) << "allocation " << n << ": " << err;
  }
  FailingSqliteMemory::failAfter(-1);
  EXPECT_TRUE(ran_without_a_failure);
  EXPECT_GT(runs_with_losses, 0);
  std::filesystem::remove(file);
}
