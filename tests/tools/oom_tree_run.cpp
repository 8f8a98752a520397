// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A program that uses the library as an application does: it builds a tree
// (scripts, an asynchronous action, a SubTree with remapping, pre and post
// conditions), attaches the file loggers (.btlog, SQLite, trace), runs the
// tree to its end, and prints what came of it. oom_sweep runs it with one of
// its allocations failing (tests/tools/CMakeLists.txt): the result must be
// the right one or an error that says memory ran out, and a log that lost
// transitions must have said so on stderr.
//
//   oom_tree_run <directory for the logs>
//
// stdout: "result: <status>", "counter: <n>", then one "log <logger>:
// <count> ..." line per log, read back once the loggers are gone (oom_sweep
// --lossy lets a count be lower when stderr names that logger). Errors:
// "Error: <what>" on stderr, exit code 1.
#include <behaviortree_cpp/bt_factory.h>
#include <behaviortree_cpp/loggers/bt_file_logger_v2.h>
#include <behaviortree_cpp/loggers/bt_minitrace_logger.h>
#include <behaviortree_cpp/loggers/btlog_reader.h>

#ifdef CANOPY_WITH_SQLITE
#include <sqlite3.h>

#include <behaviortree_cpp/loggers/bt_sqlite_logger.h>
#endif

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

// RUNNING for one tick, then SUCCESS: the asynchronous path (onStart,
// onRunning, and a halt when the tree is halted).
class TakeAStep : public BT::StatefulActionNode {
 public:
  TakeAStep(const std::string& name, const BT::NodeConfig& config)
      : BT::StatefulActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("size")}; }
  BT::NodeStatus onStart() override {
    const int size = getInput<int>("size").value();
    return size > 0 ? BT::NodeStatus::RUNNING : BT::NodeStatus::FAILURE;
  }
  BT::NodeStatus onRunning() override { return BT::NodeStatus::SUCCESS; }
  void onHalted() override {}
};

const char* const kTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="counter := 0; size := 2" />
      <Repeat num_cycles="3">
        <SubTree ID="Step" step_size="{size}" total="{counter}" />
      </Repeat>
      <ReactiveFallback>
        <ScriptCondition code="counter == 3" />
        <AlwaysFailure />
      </ReactiveFallback>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Step">
    <Sequence _skipIf="step_size &lt; 0">
      <TakeAStep size="{step_size}" _onSuccess="total += 1" />
      <ForceSuccess><AlwaysFailure /></ForceSuccess>
    </Sequence>
  </BehaviorTree>
</root>
)";

// Not through a stringstream: one whose buffer cannot grow sets badbit and
// swallows the std::bad_alloc, so a short read out of memory looked like a
// log that lost records and said nothing (the sweep caught this program).
std::string readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text(std::filesystem::file_size(path), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) {
    throw std::runtime_error("cannot read " + path.string());
  }
  return text;
}

size_t countOccurrences(const std::string& text, const std::string& needle) {
  size_t count = 0;
  for (size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size())) {
    ++count;
  }
  return count;
}

#ifdef CANOPY_WITH_SQLITE
// The rows of the Transitions table; throws when the file cannot be read.
long sqliteRows(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  const int opened = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> closer(db, sqlite3_close);
  if (opened != SQLITE_OK) {
    throw std::runtime_error(std::string("cannot open the SQLite log: ") +
                             sqlite3_errstr(opened));
  }
  sqlite3_stmt* statement = nullptr;
  const int prepared =
      sqlite3_prepare_v2(db, "SELECT COUNT(*) FROM Transitions", -1, &statement, nullptr);
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> finalizer(statement,
                                                                  sqlite3_finalize);
  if (prepared != SQLITE_OK || sqlite3_step(statement) != SQLITE_ROW) {
    throw std::runtime_error(std::string("cannot count the SQLite log's rows: ") +
                             sqlite3_errmsg(db));
  }
  return static_cast<long>(sqlite3_column_int64(statement, 0));
}
#endif

int run(const std::filesystem::path& directory) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<TakeAStep>("TakeAStep");
  factory.registerBehaviorTreeFromText(kTree);
  BT::Tree tree = factory.createTree("Main");

  const auto btlog = directory / "run.btlog";
  const auto trace = directory / "run.json";
  const auto database = directory / "run.db3";
  std::filesystem::create_directories(directory);
  // Every run starts from no files, as the reference run did: SQLite makes
  // its schema only in a new file, and a run that failed before a logger
  // was made must not read the last run's log.
  for (const auto& file : {btlog, trace, database}) {
    std::filesystem::remove(file);
  }
  BT::NodeStatus status = BT::NodeStatus::IDLE;
  {
    BT::FileLogger2 file_logger(tree, btlog);
    BT::MinitraceLogger trace_logger(tree, trace.c_str());
#ifdef CANOPY_WITH_SQLITE
    BT::SqliteLogger sqlite_logger(tree, database);
#endif
    status = tree.tickWhileRunning(std::chrono::milliseconds(0));
  }
  const int counter = tree.rootBlackboard()->get<int>("counter");

  // A std::string, not a stringstream (see readWholeFile), printed whole.
  std::string out = "result: " + BT::toStr(status) + "\n";
  out += "counter: " + std::to_string(counter) + "\n";
  out += "log FileLogger2: " + std::to_string(BT::ReadBtLog(btlog).transitions.size()) +
         " transitions\n";
  out += "log MinitraceLogger: " +
         std::to_string(countOccurrences(readWholeFile(trace), "\"ph\"")) + " events\n";
#ifdef CANOPY_WITH_SQLITE
  out += "log SqliteLogger: " + std::to_string(sqliteRows(database)) + " rows\n";
#endif
  std::cout << out << std::flush;
  return std::cout ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc != 2) {
      std::cerr << "usage: oom_tree_run <directory for the logs>\n";
      return 2;
    }
    return run(argv[1]);
  } catch (const std::exception& error) {
    std::cerr << "Error: " << error.what() << "\n";
    return 1;
  }
}
