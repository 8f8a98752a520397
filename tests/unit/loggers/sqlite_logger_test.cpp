// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// SqliteLogger fills the schema of spec 12 §5; the file is read back with
// the sqlite3 API.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/clock.h"
#include "behaviortree_cpp/loggers/bt_sqlite_logger.h"
#include "file_size_limit.h"
#include "test_nodes.h"

using namespace std::chrono_literals;

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

std::filesystem::path tempDb(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         (name + "_" + std::to_string(::getpid()) + ".db3");
}

using Row = std::vector<std::string>;

// Runs `sql` on `file` (created when missing), as another program would.
void execSql(const std::filesystem::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.string().c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_close(db);
}

std::vector<Row> query(const std::filesystem::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.string().c_str(), &db, SQLITE_OPEN_READONLY, nullptr),
            SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK)
      << sqlite3_errmsg(db);
  std::vector<Row> rows;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    Row row;
    for (int c = 0; c < sqlite3_column_count(stmt); c++) {
      const auto* text = sqlite3_column_text(stmt, c);
      row.push_back(text != nullptr ? reinterpret_cast<const char*>(text) : "NULL");
    }
    rows.push_back(row);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

const char* kTree = R"(
  <Sequence>
    <AsyncAction name="C"/>
    <SyncAction name="D"/>
  </Sequence>)";

}  // namespace

TEST(SqliteLogger, FillsNodesDefinitionsAndTransitionsWithDurations) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  auto* c = canopy_test::findNode<canopy_test::AsyncAction>(tree, "C");
  const auto file = tempDb("basic");
  std::filesystem::remove(file);
  {
    BT::SqliteLogger logger(tree, file);
    tree.tickOnce();
    c->result = NodeStatus::SUCCESS;
    tree.tickOnce();
  }
  const auto nodes = query(file, "SELECT session_id, fullpath, node_uid FROM Nodes;");
  const std::vector<Row> expected_nodes = {
      {"1", "Sequence::1", "1"}, {"1", "C", "2"}, {"1", "D", "3"}};
  EXPECT_EQ(nodes, expected_nodes);

  const auto definitions =
      query(file, "SELECT session_id, date, xml_tree FROM Definitions;");
  ASSERT_EQ(definitions.size(), 1u);
  EXPECT_EQ(definitions[0][1].size(), 19u);  // YYYY-MM-DD HH:MM:SS
  EXPECT_NE(definitions[0][2].find("_uid=\"2\""), std::string::npos);

  const auto rows =
      query(file,
            "SELECT timestamp, node_uid, duration, state, extra_data FROM Transitions "
            "ORDER BY timestamp;");
  std::vector<std::string> states;
  for (const auto& row : rows) {
    states.push_back(row[1] + ":" + row[3]);
    EXPECT_EQ(row[4], "");  // extra_data is '' without a callback, not NULL
  }
  const std::vector<std::string> expected = {"1:1", "2:1", "2:2", "3:2",
                                             "2:0", "3:0", "1:2", "1:0"};
  EXPECT_EQ(states, expected);
  // C: RUNNING -> SUCCESS has the time between them as its duration (the
  // keys' difference within the 1 µs steps given to rows of one instant);
  // others 0
  const int64_t c_running = std::stoll(rows[1][0]);
  const int64_t c_success = std::stoll(rows[2][0]);
  EXPECT_NEAR(std::stoll(rows[2][2]), c_success - c_running, 8);
  EXPECT_GT(std::stoll(rows[2][2]), 0);
  EXPECT_EQ(rows[3][2], "0");
  // timestamps are strictly increasing (they are the primary key)
  for (size_t i = 1; i < rows.size(); i++) {
    EXPECT_LT(std::stoll(rows[i - 1][0]), std::stoll(rows[i][0]));
  }
  std::filesystem::remove(file);
}

namespace {
// A user's control that ticks its child again without resetting it, and an
// action that alternates RUNNING and SUCCESS: the child goes SUCCESS ->
// RUNNING without passing through IDLE.
class TickWithoutReset : public BT::ControlNode {
 public:
  TickWithoutReset(const std::string& name, const BT::NodeConfig& config)
      : BT::ControlNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    children_nodes_[0]->executeTick();
    return NodeStatus::RUNNING;
  }
};

class Alternating : public BT::ActionNodeBase {
 public:
  Alternating(const std::string& name, const BT::NodeConfig& config)
      : BT::ActionNodeBase(name, config) {}
  static BT::PortsList providedPorts() { return {}; }
  NodeStatus tick() override {
    running_ = !running_;
    return running_ ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
  }
  void halt() override { resetStatus(); }

 private:
  bool running_ = false;
};
}  // namespace

TEST(SqliteLogger, DurationIsFromTheLastStartFromIdle_EvenAfterACompletion) {
  // 12 §5: duration = ts minus the ts of the node's last IDLE -> RUNNING.
  // The start was forgotten at the first completion, so a second run that
  // did not pass through IDLE was stored with duration 0.
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<TickWithoutReset>("TickWithoutReset");
  factory.registerNodeType<Alternating>("Alternating");
  auto tree = factory.createTreeFromText(
      mainTree(R"(<TickWithoutReset><Alternating name="A"/></TickWithoutReset>)"));
  const auto file = tempDb("restart");
  std::filesystem::remove(file);
  {
    BT::SqliteLogger logger(tree, file);
    for (int tick = 0; tick < 4; tick++) {
      tree.tickOnce();
    }
    tree.haltTree();
  }
  const auto rows = query(file,
                          "SELECT timestamp, duration, state FROM Transitions WHERE node_uid = 2 "
                          "ORDER BY timestamp;");
  ASSERT_GE(rows.size(), 4u);
  // IDLE->RUNNING, RUNNING->SUCCESS, SUCCESS->RUNNING, RUNNING->SUCCESS
  EXPECT_EQ(rows[0][2], "1");
  EXPECT_EQ(rows[1][2], "2");
  EXPECT_EQ(rows[2][2], "1");
  EXPECT_EQ(rows[3][2], "2");
  const int64_t start = std::stoll(rows[0][0]);
  EXPECT_EQ(std::stoll(rows[1][1]), std::stoll(rows[1][0]) - start);
  EXPECT_EQ(std::stoll(rows[3][1]), std::stoll(rows[3][0]) - start);
  std::filesystem::remove(file);
}

TEST(SqliteLogger, AppendKeepsEarlierSessionsAndFreshStartDeletesThem) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="a"/>)"));
  const auto file = tempDb("append");
  std::filesystem::remove(file);
  {
    BT::SqliteLogger logger(tree, file);
    tree.tickOnce();
  }
  {
    BT::SqliteLogger logger(tree, file, true);
    tree.tickOnce();
  }
  EXPECT_EQ(query(file, "SELECT session_id FROM Definitions ORDER BY session_id;"),
            (std::vector<Row>{{"1"}, {"2"}}));
  EXPECT_EQ(query(file, "SELECT COUNT(*) FROM Transitions;"), (std::vector<Row>{{"4"}}));
  {
    BT::SqliteLogger logger(tree, file, false);
    tree.tickOnce();
  }
  // fresh start: only the new session (ids keep growing)
  EXPECT_EQ(query(file, "SELECT session_id FROM Definitions;"),
            (std::vector<Row>{{"3"}}));
  EXPECT_EQ(query(file, "SELECT DISTINCT session_id FROM Transitions;"),
            (std::vector<Row>{{"3"}}));
  std::filesystem::remove(file);
}

// Appending to a file whose keys lie ahead of this session's clock (an
// earlier session on a simulated clock, dated 2030): the new rows get keys
// after the stored ones, and their durations stay the measured ones (they
// were the keys' 1 µs steps: the tick side's times continued from the file).
TEST(SqliteLogger, AppendAfterKeysAheadOfTheClock_DurationsAreTheMeasuredOnes) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<canopy_test::AdvancesTheClock>("AdvancesTheClock");
  const std::string xml = mainTree(R"(
    <Sequence>
      <AdvancesTheClock name="a"/>
      <AdvancesTheClock name="b"/>
    </Sequence>)");
  const auto file = tempDb("append_ahead");
  std::filesystem::remove(file);
  {
    auto tree = factory.createTreeFromText(xml);
    tree.setClock(std::make_shared<BT::ManualClock>(
        BT::TimePoint(std::chrono::seconds(1893456000))));
    BT::SqliteLogger logger(tree, file);
    tree.tickOnce();
  }
  {
    auto tree = factory.createTreeFromText(xml);
    auto clock = std::make_shared<BT::ManualClock>(
        BT::TimePoint(std::chrono::seconds(1797000000)));
    tree.setClock(clock);
    canopy_test::moveClockOnTick(tree, clock, {{"a", 250ms}, {"b", 250ms}});
    BT::SqliteLogger logger(tree, file, true);
    tree.tickOnce();
  }
  const auto first_max =
      query(file, "SELECT MAX(timestamp) FROM Transitions WHERE session_id = 1;");
  const auto second_min =
      query(file, "SELECT MIN(timestamp) FROM Transitions WHERE session_id = 2;");
  EXPECT_GT(std::stoll(second_min.at(0).at(0)), std::stoll(first_max.at(0).at(0)));
  // The Sequence's RUNNING -> SUCCESS row (its uid is 1): both leaves'
  // 250 ms, measured on the clock (not the keys, 1 µs apart for the rows
  // of one instant: 500,003 until 2026-12-24).
  const auto sequence = query(file,
                              "SELECT duration FROM Transitions WHERE session_id = 2 AND "
                              "node_uid = 1 AND state = 2;");
  ASSERT_EQ(sequence.size(), 1u);
  EXPECT_EQ(std::stoll(sequence[0][0]), 500'000);
  std::filesystem::remove(file);
}

// A clock set back while a node runs (a simulation restarted): the node's
// duration is 0, not negative; measured on the clock, it was -500,000.
TEST(SqliteLogger, ADurationIsNeverNegative_WhenTheClockGoesBack) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<canopy_test::AdvancesTheClock>("AdvancesTheClock");
  const auto file = tempDb("backwards");
  std::filesystem::remove(file);
  {
    auto tree = factory.createTreeFromText(mainTree(R"(
      <Sequence>
        <AdvancesTheClock name="a"/>
        <AdvancesTheClock name="b"/>
      </Sequence>)"));
    auto clock = std::make_shared<BT::ManualClock>(
        BT::TimePoint(std::chrono::seconds(1797000000)));
    tree.setClock(clock);
    canopy_test::moveClockOnTick(tree, clock, {{"a", -250ms}, {"b", -250ms}});
    BT::SqliteLogger logger(tree, file);
    tree.tickOnce();
  }
  const auto sequence =
      query(file, "SELECT duration FROM Transitions WHERE node_uid = 1 AND state = 2;");
  ASSERT_EQ(sequence.size(), 1u);
  EXPECT_EQ(sequence[0][0], "0");
  std::filesystem::remove(file);
}

// Two loggers on one file (two trees, or two processes): the timestamp is
// the Transitions table's key, and trees on clocks with the same origin give
// both loggers the same timestamps. Every row is still stored, each logger
// in its own session with keys that keep increasing.
TEST(SqliteLogger, TwoLoggersOnOneFileLoseNoTransitionWhenTheirTimestampsCollide) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree_a = factory.createTreeFromText(mainTree(kTree));
  auto tree_b = factory.createTreeFromText(mainTree(kTree));
  for (auto* tree : {&tree_a, &tree_b}) {
    tree->setClock(std::make_shared<BT::ManualClock>());
    canopy_test::findNode<canopy_test::AsyncAction>(*tree, "C")->result = NodeStatus::SUCCESS;
  }
  const auto file = tempDb("shared");
  std::filesystem::remove(file);
  constexpr int kTicks = 50;
  {
    BT::SqliteLogger logger_a(tree_a, file);
    BT::SqliteLogger logger_b(tree_b, file, true);
    for (int i = 0; i < kTicks; i++) {
      tree_a.tickOnce();
      tree_b.tickOnce();
      if (i % 10 == 9) {  // batches of both loggers, in turn
        logger_a.flush();
        logger_b.flush();
      }
    }
  }
  EXPECT_EQ(query(file, "SELECT session_id FROM Definitions ORDER BY session_id;"),
            (std::vector<Row>{{"1"}, {"2"}}));
  // 7 transitions per tick (see ThousandsOfTicksAreAllStoredInBatches)
  const std::string per_session = std::to_string(kTicks * 7);
  EXPECT_EQ(query(file,
                  "SELECT session_id, COUNT(*) FROM Transitions GROUP BY session_id "
                  "ORDER BY session_id;"),
            (std::vector<Row>{{"1", per_session}, {"2", per_session}}));
  for (const char* session : {"1", "2"}) {
    // In timestamp order (the key), each tick's changes in the order the
    // tree made them: a row moved past the other logger's moved the later
    // ones with it.
    const auto rows = query(file, std::string("SELECT node_uid, state FROM Transitions "
                                              "WHERE session_id = ") +
                                      session + " ORDER BY timestamp;");
    const std::vector<std::string> tick = {"1:1", "2:2", "3:2", "2:0", "3:0", "1:2", "1:0"};
    ASSERT_EQ(rows.size(), size_t(kTicks) * tick.size());
    for (size_t i = 0; i < rows.size(); i++) {
      EXPECT_EQ(rows[i][0] + ":" + rows[i][1], tick[i % tick.size()]) << session << " " << i;
    }
  }
  std::filesystem::remove(file);
}

TEST(SqliteLogger, ExtraCallbackFillsExtraData_ExecSqlRunsStatements) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="a"/>)"));
  const auto file = tempDb("extra");
  std::filesystem::remove(file);
  {
    BT::SqliteLogger logger(tree, file);
    logger.setAdditionalCallback(
        [](BT::Duration, const BT::TreeNode& node, NodeStatus, NodeStatus status) {
          return node.name() + "/" + BT::toStr(status);
        });
    tree.tickOnce();
    logger.execSqlStatement(
        "CREATE TABLE Notes (text VARCHAR); INSERT INTO Notes VALUES ('hi');");
    EXPECT_THROW(logger.execSqlStatement("NOT SQL"), BT::RuntimeError);
    logger.flush();
    // flushed: visible to another connection while the logger lives
    EXPECT_EQ(query(file, "SELECT extra_data FROM Transitions ORDER BY timestamp;"),
              (std::vector<Row>{{"a/SUCCESS"}, {"a/IDLE"}}));
  }
  EXPECT_EQ(query(file, "SELECT text FROM Notes;"), (std::vector<Row>{{"hi"}}));
  std::filesystem::remove(file);
}

TEST(SqliteLogger, ThousandsOfTicksAreAllStoredInBatches) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  auto* c = canopy_test::findNode<canopy_test::AsyncAction>(tree, "C");
  c->result = NodeStatus::SUCCESS;
  const auto file = tempDb("many");
  std::filesystem::remove(file);
  constexpr int kTicks = 5000;  // 1 kHz for five seconds, without the waiting
  {
    BT::SqliteLogger logger(tree, file);
    for (int i = 0; i < kTicks; i++) {
      tree.tickOnce();
    }
  }
  // per tick: Sequence RUNNING, C SUCCESS, D SUCCESS, C IDLE, D IDLE, seq SUCCESS, seq
  // IDLE
  EXPECT_EQ(query(file, "SELECT COUNT(*) FROM Transitions;"),
            (std::vector<Row>{{std::to_string(kTicks * 7)}}));
  std::filesystem::remove(file);
}

TEST(SqliteLogger, BadExtensionAndUnopenableFileThrowTheSpecsMessages) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  try {
    BT::SqliteLogger logger(tree, "x.sqlite");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(),
                 "SqliteLogger: the file extension must be [.db3] or [.btdb]");
  }
  try {
    BT::SqliteLogger logger(tree, "/nonexistent-dir/x.btdb");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    // With the system's reason (since 2026-12-25).
    EXPECT_STREQ(err.what(),
                 "Cannot open database: unable to open database file: No such file or "
                 "directory ('/nonexistent-dir/x.btdb')");
  }
}

// SQLite opens a file lazily: that it is not a database shows at the first
// statement. The message then names the file too, as the open error does.
TEST(SqliteLogger, AFileThatIsNotADatabase_IsAnErrorNamingIt) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  const auto path = tempDb("not_a_database");
  {
    std::ofstream text(path);
    text << "these are notes, not a database; long enough to fill SQLite's header page\n";
  }
  for (const bool append : {true, false}) {
    try {
      BT::SqliteLogger logger(tree, path, append);
      FAIL() << "no exception";
    } catch (const BT::RuntimeError& err) {
      EXPECT_EQ(std::string(err.what()),
                "SQL error: file is not a database ('" + path.string() + "')");
    }
  }
  std::filesystem::remove(path);
}

// A file the logger refuses while it prepares its session (a Transitions
// table of another shape, an empty tree) is left as it was: the session's
// rows and tables are one transaction, and the tree is checked before the
// open. The rows were deleted (append = false), or a session of a
// Definitions row and a Nodes row per node was added, before the throw.
TEST(SqliteLogger, AFileOrTreeRefusedAtConstruction_LeavesTheFileAsItWas) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  const auto file = tempDb("other_schema");
  std::filesystem::remove(file);
  ASSERT_NO_FATAL_FAILURE(execSql(
      file,
      "CREATE TABLE Transitions(a, b, c); INSERT INTO Transitions VALUES (1, 2, 3);"));
  for (const bool append : {true, false}) {
    try {
      BT::SqliteLogger logger(tree, file, append);
      FAIL() << "no exception";
    } catch (const BT::RuntimeError& err) {
      EXPECT_NE(std::string(err.what()).find("Failed to prepare statement: "),
                std::string::npos)
          << err.what();
    }
    EXPECT_EQ(query(file, "SELECT name FROM sqlite_master ORDER BY name;"),
              (std::vector<Row>{{"Transitions"}}));
    EXPECT_EQ(query(file, "SELECT a, b, c FROM Transitions;"),
              (std::vector<Row>{{"1", "2", "3"}}));
  }
  const auto before = std::filesystem::file_size(file);
  EXPECT_THROW(BT::SqliteLogger(BT::Tree{}, file, true), BT::LogicError);
  EXPECT_EQ(std::filesystem::file_size(file), before);
  EXPECT_EQ(query(file, "SELECT name FROM sqlite_master ORDER BY name;"),
            (std::vector<Row>{{"Transitions"}}));
  std::filesystem::remove(file);
}

// The rows are written by column name: a Transitions and a Nodes table
// made elsewhere with the same columns in another order (and one more
// column) got each value in the column at its position, the node's UID as
// its state and the time stamp as its session.
TEST(SqliteLogger, ATableWithItsColumnsInAnotherOrderGetsEachValueInItsColumn) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess name="only"/>)"));
  const auto file = tempDb("column_order");
  std::filesystem::remove(file);
  ASSERT_NO_FATAL_FAILURE(
      execSql(file,
              "CREATE TABLE Transitions(note VARCHAR, extra_data VARCHAR, "
              "state INTEGER NOT NULL, duration INTEGER, node_uid INTEGER "
              "NOT NULL, session_id INTEGER NOT NULL, timestamp INTEGER "
              "PRIMARY KEY NOT NULL); "
              "CREATE TABLE Nodes(node_uid INTEGER NOT NULL, fullpath "
              "VARCHAR, session_id INTEGER NOT NULL);"));
  {
    BT::SqliteLogger logger(tree, file, true);
    EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  }
  EXPECT_EQ(query(file, "SELECT session_id, fullpath, node_uid FROM Nodes;"),
            (std::vector<Row>{{"1", "only", "1"}}));
  // SUCCESS (2) then IDLE (0), of node 1, in session 1, without the note.
  EXPECT_EQ(query(file,
                  "SELECT session_id, node_uid, state, note FROM Transitions "
                  "ORDER BY timestamp;"),
            (std::vector<Row>{{"1", "1", "2", "NULL"}, {"1", "1", "0", "NULL"}}));
  std::filesystem::remove(file);
}

// A logger refused on a file it created (here, no room for a byte) leaves
// no empty file behind; one refused on a file that was there leaves it.
TEST(SqliteLogger, ARefusedLoggerRemovesTheEmptyFileItCreated) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  const auto path = tempDb("no_room");
  std::filesystem::remove(path);
  {
    const canopy_test::FileSizeLimit limit(0);
    EXPECT_THROW(BT::SqliteLogger(tree, path), BT::RuntimeError);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  std::ofstream(path).close();  // there before, empty
  {
    const canopy_test::FileSizeLimit limit(0);
    EXPECT_THROW(BT::SqliteLogger(tree, path), BT::RuntimeError);
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  std::filesystem::remove(path);
}

// A batch the background writer cannot store (the disk is full) is reported
// with the file it was for: with two loggers, which one failed. Also with
// SIGXFSZ left to its default action, which ended the program (exit 153).
TEST(SqliteLogger, ALostBatchIsReportedNamingTheFile) {
  for (const bool ignore_signal : {true, false}) {
    BT::BehaviorTreeFactory factory;
    auto tree = factory.createTreeFromText(
        mainTree(R"(<Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence>)"));
    const auto path = tempDb("filling");
    std::filesystem::remove(path);
    testing::internal::CaptureStderr();
    {
      BT::SqliteLogger logger(tree, path);
      const canopy_test::FileSizeLimit limit(std::filesystem::file_size(path) + 4096,
                                             ignore_signal);
      for (int round = 0; round < 3000; round++) {
        tree.tickOnce();
      }
      logger.flush();
    }
    const std::string errors = testing::internal::GetCapturedStderr();
    EXPECT_NE(errors.find("transitions lost ('" + path.string() + "'): "),
              std::string::npos)
        << errors;
    std::filesystem::remove(path);
  }
}

// A logger attached before Tree::setClock() keeps its time line: its rows so
// far hold the steady clock's time (decades after the epoch), and the new
// ManualClock's times (near the epoch) were below them, so every later row
// was stored at "the last key + 1" and the durations were lost. The rows go
// on from the switch at the new clock's pace.
TEST(SqliteLogger, AttachedBeforeSetClock_RowsKeepTheNewClocksSteps) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<canopy_test::AdvancesTheClock>("AdvancesTheClock");
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <AdvancesTheClock name="a"/>
      <AdvancesTheClock name="b"/>
    </Sequence>)"));
  const auto file = tempDb("setclock");
  std::filesystem::remove(file);
  {
    BT::SqliteLogger logger(tree, file);
    tree.tickOnce();  // on the steady clock
    auto clock = std::make_shared<BT::ManualClock>();
    tree.setClock(clock);
    canopy_test::moveClockOnTick(tree, clock, {{"a", 250ms}, {"b", 250ms}});
    tree.tickOnce();
    tree.tickOnce();
  }
  const auto rows = query(file, "SELECT timestamp FROM Transitions ORDER BY timestamp;");
  // Per tick: Sequence RUNNING, a, b SUCCESS, a, b IDLE, Sequence SUCCESS, IDLE.
  ASSERT_EQ(rows.size(), 21u);
  const auto at = [&](size_t i) { return std::stoll(rows.at(i).at(0)); };
  // The steps of a and b, each 250 ms on the manual clock: a1 - the
  // Sequence's start, b1 - a1, a2 - b1, b2 - a2. (Rows of one instant get
  // keys one µs apart, so the second Sequence RUNNING is not compared.)
  const size_t a1 = 8;
  const size_t b1 = 9;
  const size_t a2 = 15;
  const size_t b2 = 16;
  EXPECT_EQ(at(a1) - at(7), 250'000);
  EXPECT_EQ(at(b1) - at(a1), 250'000);
  EXPECT_EQ(at(a2) - at(b1), 250'000);
  EXPECT_EQ(at(b2) - at(a2), 250'000);
  // The switch itself: later than the steady clock's rows, by little.
  EXPECT_GT(at(7), at(6));
  EXPECT_LT(at(7) - at(6), 60'000'000);
  std::filesystem::remove(file);
}

// Another connection holding the file's write lock for longer than the busy
// timeout (two processes ticking flat out on one file): the rows wait for the
// lock instead of being lost (thousands were, reported on stderr).
TEST(SqliteLogger, AFileLockedLongerThanTheBusyTimeout_LosesNoRow) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      mainTree(R"(<Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence>)"));
  const auto file = tempDb("locked");
  std::filesystem::remove(file);
  constexpr int kTicks = 20;
  testing::internal::CaptureStderr();
  {
    BT::SqliteLogger logger(tree, file);
    sqlite3* other = nullptr;
    EXPECT_EQ(sqlite3_open(file.string().c_str(), &other), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(other, "BEGIN EXCLUSIVE;", nullptr, nullptr, nullptr),
              SQLITE_OK);
    for (int i = 0; i < kTicks; i++) {
      tree.tickOnce();
    }
    logger.flush();  // waits for the lock up to the busy timeout (1 s), in vain
    EXPECT_EQ(sqlite3_exec(other, "COMMIT;", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(other);
  }
  const std::string errors = testing::internal::GetCapturedStderr();
  EXPECT_EQ(errors, "");
  // Per tick: Sequence RUNNING, two SUCCESS, two IDLE, Sequence SUCCESS, IDLE.
  EXPECT_EQ(query(file, "SELECT COUNT(*) FROM Transitions;"),
            (std::vector<Row>{{std::to_string(kTicks * 7)}}));
  std::filesystem::remove(file);
}

// A hand-made file whose largest key is INT64_MAX: no key is left after it,
// so the logger is refused at construction, the file left as it was (the
// key after it overflowed, undefined behaviour, which UBSan stopped at;
// then the session's rows were reported lost, batch after batch).
TEST(SqliteLogger, AppendAfterTheLargestPossibleKey_IsRefusedAtConstruction) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="a"/>)"));
  const auto file = tempDb("largest_key");
  std::filesystem::remove(file);
  {
    BT::SqliteLogger logger(tree, file);
    tree.tickOnce();
  }
  ASSERT_NO_FATAL_FAILURE(execSql(
      file, "INSERT INTO Transitions VALUES (9223372036854775807, 1, 1, 0, 2, '');"));
  try {
    BT::SqliteLogger logger(tree, file, true);
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_EQ(std::string(err.what()),
              "SqliteLogger: no timestamp is left after the file's largest "
              "(9223372036854775807) ('" +
                  file.string() + "')");
  }
  EXPECT_EQ(query(file, "SELECT COUNT(*) FROM Transitions;"), (std::vector<Row>{{"3"}}));
  EXPECT_EQ(query(file, "SELECT COUNT(*) FROM Definitions;"), (std::vector<Row>{{"1"}}));
  std::filesystem::remove(file);
}

// A Transitions table made elsewhere with a column the logger cannot fill
// (NOT NULL without a default, or a CHECK its rows fail) is refused at
// construction, the file left as it was: every batch failed later, each
// reported on stderr as lost rows.
TEST(SqliteLogger, ATableThatWouldRejectItsRowsIsRefusedAtConstruction) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  const auto file = tempDb("rejecting_table");
  const std::string columns =
      "timestamp INTEGER PRIMARY KEY NOT NULL, session_id INTEGER NOT NULL, node_uid "
      "INTEGER NOT NULL, duration INTEGER, state INTEGER NOT NULL, extra_data VARCHAR";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {", robot VARCHAR NOT NULL", "NOT NULL constraint failed: Transitions.robot"},
      {", CHECK (state > 0)", "CHECK constraint failed: state > 0"},
  };
  for (const auto& [extra, reason] : cases) {
    std::filesystem::remove(file);
    ASSERT_NO_FATAL_FAILURE(execSql(
        file, "CREATE TABLE Transitions(" + columns + extra +
                  "); INSERT INTO Transitions VALUES "
                  "(5, 1, 1, 0, 2, ''" +
                  (extra.find("robot") != std::string::npos ? std::string(", 'r2'")
                                                            : std::string()) +
                  ");"));
    try {
      BT::SqliteLogger logger(tree, file, true);
      FAIL() << "no exception for " << extra;
    } catch (const BT::RuntimeError& err) {
      EXPECT_EQ(std::string(err.what()),
                "SqliteLogger: the Transitions table refuses the rows it would write: " +
                    reason + " ('" + file.string() + "')");
    }
    // Rolled back: no session, the row that was there kept.
    EXPECT_EQ(query(file, "SELECT name FROM sqlite_master ORDER BY name;"),
              (std::vector<Row>{{"Transitions"}}));
    EXPECT_EQ(query(file, "SELECT timestamp, state FROM Transitions;"),
              (std::vector<Row>{{"5", "2"}}));
  }
  // The same extra column with a default is filled with it.
  std::filesystem::remove(file);
  ASSERT_NO_FATAL_FAILURE(execSql(file, "CREATE TABLE Transitions(" + columns +
                                            ", robot VARCHAR NOT NULL DEFAULT 'r1');"));
  {
    BT::SqliteLogger logger(tree, file, true);
    EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  }
  EXPECT_EQ(query(file, "SELECT state, robot FROM Transitions ORDER BY timestamp;"),
            (std::vector<Row>{{"2", "r1"}, {"0", "r1"}}));
  std::filesystem::remove(file);
}
