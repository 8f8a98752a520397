// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// FileLogger2 writes the .btlog layout of spec 12 §4 byte by byte, and
// ReadBtLog gives back exactly the transitions a StatusChangeLogger saw.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/clock.h"
#include "behaviortree_cpp/loggers/bt_file_logger_v2.h"
#include "behaviortree_cpp/loggers/btlog_reader.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "file_size_limit.h"
#include "test_nodes.h"

using namespace std::chrono_literals;

using BT::NodeStatus;
using canopy_test::mainTree;

namespace {

struct Seen {
  uint16_t uid;
  NodeStatus status;
};

class CountingLogger : public BT::StatusChangeLogger {
 public:
  explicit CountingLogger(const BT::Tree& tree) : StatusChangeLogger(tree.rootNode()) {}
  ~CountingLogger() override { unsubscribeFromTreeChanges(); }
  void callback(BT::Duration, const BT::TreeNode& node, NodeStatus,
                NodeStatus status) override {
    seen.push_back({node.UID(), status});
  }
  void flush() override {}
  std::vector<Seen> seen;
};

std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         (name + "_" + std::to_string(::getpid()) + ".btlog");
}

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

uint64_t littleEndian(const std::string& bytes, size_t offset, size_t size) {
  uint64_t value = 0;
  for (size_t i = 0; i < size; i++) {
    value |= uint64_t(static_cast<uint8_t>(bytes[offset + i])) << (8 * i);
  }
  return value;
}

const char* kTree = R"(
  <Sequence name="seq">
    <AsyncAction name="slow"/>
    <Fallback>
      <TestCondition name="cond"/>
      <SyncAction name="act"/>
    </Fallback>
  </Sequence>)";

}  // namespace

TEST(FileLogger2, ReadBackGivesExactlyTheTransitionsALoggerCounted) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  auto* slow = canopy_test::findNode<canopy_test::AsyncAction>(tree, "slow");
  auto* cond = canopy_test::findNode<canopy_test::TestCondition>(tree, "cond");
  const auto path = tempFile("roundtrip");
  CountingLogger counter(tree);
  {
    BT::FileLogger2 logger(tree, path);
    for (int round = 0; round < 50; round++) {
      slow->result = NodeStatus::RUNNING;
      tree.tickOnce();
      slow->result = NodeStatus::SUCCESS;
      cond->result = round % 2 == 0 ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
      tree.tickOnce();
    }
    tree.haltTree();
  }  // the destructor writes the last batch
  const BT::BtLog log = BT::ReadBtLog(path);
  ASSERT_EQ(log.transitions.size(), counter.seen.size());
  ASSERT_GT(counter.seen.size(), 300u);
  for (size_t i = 0; i < counter.seen.size(); i++) {
    EXPECT_EQ(log.transitions[i].uid, counter.seen[i].uid) << i;
    EXPECT_EQ(log.transitions[i].status, counter.seen[i].status) << i;
    if (i > 0) {
      EXPECT_GE(log.transitions[i].time_us, log.transitions[i - 1].time_us) << i;
    }
  }
  EXPECT_EQ(log.tree_xml, BT::WriteTreeToXML(tree, true, true));
  std::filesystem::remove(path);
}

TEST(FileLogger2, HeaderLayoutIsTheSpecsByteForByte) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="only"/>)"));
  const auto path = tempFile("layout");
  const auto before_us = std::chrono::duration_cast<std::chrono::microseconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count();
  {
    BT::FileLogger2 logger(tree, path);
    tree.tickOnce();
  }
  const auto after_us = std::chrono::duration_cast<std::chrono::microseconds>(
                            std::chrono::system_clock::now().time_since_epoch())
                            .count();
  const std::string bytes = readAll(path);
  const std::string xml = BT::WriteTreeToXML(tree, true, true);
  ASSERT_EQ(bytes.substr(0, 18), "BTCPP4-FileLogger2");
  EXPECT_EQ(static_cast<uint8_t>(bytes[18]), 1);
  ASSERT_EQ(littleEndian(bytes, 19, 4), xml.size());
  EXPECT_EQ(bytes.substr(23, xml.size()), xml);
  EXPECT_NE(xml.find("_uid=\"1\""), std::string::npos);
  const size_t t0_at = 23 + xml.size();
  const auto t0 = static_cast<int64_t>(littleEndian(bytes, t0_at, 8));
  EXPECT_GE(t0, before_us - 1000);  // the observer clock is calibrated to ~µs
  EXPECT_LE(t0, after_us + 1000);
  // IDLE->SUCCESS then SUCCESS->IDLE for the single node (UID 1)
  ASSERT_EQ(bytes.size(), t0_at + 8 + 2 * 9);
  const size_t first = t0_at + 8;
  EXPECT_EQ(littleEndian(bytes, first + 6, 2), 1u);
  EXPECT_EQ(static_cast<uint8_t>(bytes[first + 8]), 2);  // SUCCESS
  EXPECT_EQ(littleEndian(bytes, first + 9 + 6, 2), 1u);
  EXPECT_EQ(static_cast<uint8_t>(bytes[first + 9 + 8]), 0);  // IDLE
  EXPECT_LT(littleEndian(bytes, first, 6),
            10'000'000u);  // an offset from T0, not absolute
  std::filesystem::remove(path);
}

TEST(FileLogger2, RelativeTimestampSettingDoesNotCorruptTheOffsets) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="only"/>)"));
  const auto path = tempFile("relative");
  {
    BT::FileLogger2 logger(tree, path);
    logger.setTimestampType(BT::TimestampType::relative);
    tree.tickOnce();
  }
  const auto log = BT::ReadBtLog(path);
  ASSERT_EQ(log.transitions.size(), 2u);
  EXPECT_LT(log.transitions[1].time_us, 10'000'000u);
  std::filesystem::remove(path);
}

TEST(FileLogger2, FlushWritesQueuedRecordsWhileTheLoggerLives) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="only"/>)"));
  const auto path = tempFile("flush");
  BT::FileLogger2 logger(tree, path);
  tree.tickOnce();
  logger.flush();
  EXPECT_EQ(BT::ReadBtLog(path).transitions.size(), 2u);
  std::filesystem::remove(path);
}

namespace {
// Not a plain FileLogger2: its changes come one by one through callback(),
// the path a user subclass takes, instead of the staged batches.
class SubclassedFileLogger : public BT::FileLogger2 {
 public:
  using BT::FileLogger2::FileLogger2;
};
}  // namespace

TEST(FileLogger2, APlainLoggerAndASubclassWriteTheSameRecords) {
  // The plain logger's records are formatted by its writer thread from the
  // changes as the tick recorded them; a subclass's come from callback().
  // Twin trees: on one tree, the subclass would make every change live.
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto plain_tree = factory.createTreeFromText(mainTree(kTree));
  auto subclass_tree = factory.createTreeFromText(mainTree(kTree));
  auto* plain_slow = canopy_test::findNode<canopy_test::AsyncAction>(plain_tree, "slow");
  auto* subclass_slow =
      canopy_test::findNode<canopy_test::AsyncAction>(subclass_tree, "slow");
  const auto plain_path = tempFile("plain");
  const auto subclass_path = tempFile("subclass");
  {
    BT::FileLogger2 plain(plain_tree, plain_path);
    SubclassedFileLogger subclass(subclass_tree, subclass_path);
    for (int round = 0; round < 20; round++) {
      const NodeStatus result = round % 2 == 0 ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
      plain_slow->result = result;
      subclass_slow->result = result;
      plain_tree.tickOnce();
      subclass_tree.tickOnce();
    }
  }
  const BT::BtLog plain = BT::ReadBtLog(plain_path);
  const BT::BtLog subclass = BT::ReadBtLog(subclass_path);
  ASSERT_EQ(plain.transitions.size(), subclass.transitions.size());
  ASSERT_GT(plain.transitions.size(), 40u);
  for (size_t i = 0; i < plain.transitions.size(); i++) {
    EXPECT_EQ(plain.transitions[i].uid, subclass.transitions[i].uid) << i;
    EXPECT_EQ(plain.transitions[i].status, subclass.transitions[i].status) << i;
    // The same moment, give or take: the twin ticks and the two loggers'
    // T0 are a moment apart.
    const int64_t plain_us =
        plain.start_time_us + static_cast<int64_t>(plain.transitions[i].time_us);
    const int64_t subclass_us =
        subclass.start_time_us + static_cast<int64_t>(subclass.transitions[i].time_us);
    EXPECT_LE(std::llabs(plain_us - subclass_us), 50000) << i;
  }
  std::filesystem::remove(plain_path);
  std::filesystem::remove(subclass_path);
}

TEST(FileLogger2, WithoutTransitionsToIdleTheFileHasNone) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  // A twin tree for the live counter: on the logged tree it would make every
  // change live, and the filter of the staged batches would go untested.
  auto tree = factory.createTreeFromText(mainTree(kTree));
  auto twin = factory.createTreeFromText(mainTree(kTree));
  auto* slow = canopy_test::findNode<canopy_test::AsyncAction>(tree, "slow");
  auto* twin_slow = canopy_test::findNode<canopy_test::AsyncAction>(twin, "slow");
  const auto path = tempFile("no_idle");
  CountingLogger counter(twin);
  counter.enableTransitionToIdle(false);
  {
    BT::FileLogger2 logger(tree, path);
    logger.enableTransitionToIdle(false);
    for (int round = 0; round < 10; round++) {
      slow->result = round % 2 == 0 ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
      twin_slow->result = slow->result;
      tree.tickOnce();
      twin.tickOnce();
    }
  }
  const BT::BtLog log = BT::ReadBtLog(path);
  ASSERT_EQ(log.transitions.size(), counter.seen.size());
  ASSERT_GT(log.transitions.size(), 10u);
  for (size_t i = 0; i < log.transitions.size(); i++) {
    EXPECT_NE(log.transitions[i].status, NodeStatus::IDLE) << i;
    EXPECT_EQ(log.transitions[i].uid, counter.seen[i].uid) << i;
    EXPECT_EQ(log.transitions[i].status, counter.seen[i].status) << i;
  }
  std::filesystem::remove(path);
}

TEST(FileLogger2, WithAManualClockTheRecordsHoldItsExactOffsets) {
  // A clock other than the default one: the stamps are its time points, not
  // TSC counts, and the writer thread converts those.
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(R"(<SyncAction name="only"/>)"));
  auto clock = std::make_shared<BT::ManualClock>();
  tree.setClock(clock);
  const auto path = tempFile("manual_clock");
  {
    BT::FileLogger2 logger(tree, path);
    for (int round = 1; round <= 3; round++) {
      clock->advance(std::chrono::microseconds(1500));
      tree.tickOnce();
    }
  }
  const BT::BtLog log = BT::ReadBtLog(path);
  ASSERT_EQ(log.transitions.size(), 6u);  // SUCCESS, then IDLE, per tick
  for (size_t i = 0; i < log.transitions.size(); i++) {
    EXPECT_EQ(log.transitions[i].time_us, 1500u * (i / 2 + 1)) << i;
    EXPECT_EQ(log.transitions[i].status, i % 2 == 0 ? NodeStatus::SUCCESS : NodeStatus::IDLE);
  }
  std::filesystem::remove(path);
}

using canopy_test::AdvancesTheClock;  // moves a ManualClock by `step` when ticked

TEST(FileLogger2, StampsInsideATickAndFarApartKeepTheirExactOffsets) {
  // Changes of one tick are staged as offsets from the tick's first stamp;
  // a stamp more than 2^32 ns from it (a 5 s step of the ManualClock)
  // starts a new group. Every record must still have its exact time.
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<AdvancesTheClock>("AdvancesTheClock");
  auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <AdvancesTheClock name="a"/>
      <AdvancesTheClock name="b"/>
      <AdvancesTheClock name="c"/>
      <AdvancesTheClock name="d"/>
    </Sequence>)"));
  auto clock = std::make_shared<BT::ManualClock>();
  tree.setClock(clock);
  canopy_test::moveClockOnTick(tree, clock,
                               {{"a", 1ms}, {"b", 1ms}, {"c", 5s}, {"d", 1ms}});
  const auto path = tempFile("offsets");
  {
    BT::FileLogger2 logger(tree, path);
    tree.tickOnce();
    tree.tickOnce();
  }
  const BT::BtLog log = BT::ReadBtLog(path);
  // Per tick: the Sequence RUNNING, a..d SUCCESS, a..d IDLE, the Sequence
  // SUCCESS and IDLE.
  ASSERT_EQ(log.transitions.size(), 22u);
  const uint64_t tick_us = 5'003'000;
  for (uint64_t tick = 0; tick < 2; tick++) {
    const uint64_t t0 = tick * tick_us;
    const uint64_t expected[] = {t0,           t0 + 1000,    t0 + 2000,   t0 + 5'002'000,
                                 t0 + tick_us, t0 + tick_us, t0 + tick_us, t0 + tick_us,
                                 t0 + tick_us, t0 + tick_us, t0 + tick_us};
    for (size_t i = 0; i < 11; i++) {
      EXPECT_EQ(log.transitions[tick * 11 + i].time_us, expected[i]) << tick << " " << i;
    }
  }
  std::filesystem::remove(path);
}

// A logger attached before Tree::setClock() keeps its time line: T0 was
// read from the old clock (the steady clock, decades after the epoch), and
// the new clock (a ManualClock at the epoch) put every record before it,
// clamped to offset 0. The records now go on from T0 at the new clock's
// pace: exact steps, in order. Both paths: batched (the plain FileLogger2)
// and live (a subclass gets callback() per change).
class LiveFileLogger2 : public BT::FileLogger2 {
 public:
  using BT::FileLogger2::FileLogger2;
};

TEST(FileLogger2, AttachedBeforeSetClock_RecordsKeepTheNewClocksStepsAfterT0) {
  for (const bool live : {false, true}) {
    SCOPED_TRACE(live ? "live" : "batched");
    BT::BehaviorTreeFactory factory;
    factory.registerNodeType<AdvancesTheClock>("AdvancesTheClock");
    auto tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <AdvancesTheClock name="a"/>
      <AdvancesTheClock name="b"/>
    </Sequence>)"));
    const auto path = tempFile(live ? "setclock_live" : "setclock_batched");
    {
      std::unique_ptr<BT::FileLogger2> logger =
          live ? std::make_unique<LiveFileLogger2>(tree, path)
               : std::make_unique<BT::FileLogger2>(tree, path);
      tree.tickOnce();  // on the steady clock
      auto clock = std::make_shared<BT::ManualClock>();
      tree.setClock(clock);
      canopy_test::moveClockOnTick(tree, clock, {{"a", 250ms}, {"b", 250ms}});
      tree.tickOnce();
      tree.tickOnce();
    }
    const BT::BtLog log = BT::ReadBtLog(path);
    // Per tick: Sequence RUNNING, a, b SUCCESS, a, b IDLE, Sequence SUCCESS, IDLE.
    ASSERT_EQ(log.transitions.size(), 21u);
    for (size_t i = 1; i < log.transitions.size(); i++) {
      EXPECT_GE(log.transitions[i].time_us, log.transitions[i - 1].time_us) << i;
    }
    // The first tick on the manual clock starts at most a minute after T0
    // (it was clamped to 0, as every record after it).
    const uint64_t start = log.transitions[7].time_us;
    EXPECT_GT(start, 0u);
    EXPECT_LT(start, 60'000'000u);
    for (uint64_t tick = 0; tick < 2; tick++) {
      const uint64_t t0 = start + tick * 500'000;
      const uint64_t expected[] = {t0, t0 + 250'000, t0 + 500'000};
      for (size_t i = 0; i < 3; i++) {
        EXPECT_EQ(log.transitions[7 + tick * 7 + i].time_us, expected[i])
            << tick << " " << i;
      }
    }
    std::filesystem::remove(path);
  }
}

TEST(FileLogger2, WrongExtensionOrUnwritablePathThrowTheSpecsMessages) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  try {
    BT::FileLogger2 logger(tree, "log.txt");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_STREQ(err.what(), "FileLogger2: the file extension must be [.btlog]");
  }
  try {
    BT::FileLogger2 logger(tree, "/nonexistent-dir/x.btlog");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    // The spec's text, then the path and the reason (Canopy's addition).
    EXPECT_STREQ(err.what(),
                 "problem opening file in FileLogger2 ('/nonexistent-dir/x.btlog'): "
                 "No such file or directory");
  }
}

// An empty tree is refused before the file is opened: the refusal does not
// truncate the file it was given (a header was written, then the throw).
TEST(FileLogger2, AnEmptyTreeIsRefusedAndTheFileIsLeftAsItWas) {
  const auto path = tempFile("empty_tree");
  {
    std::ofstream out(path, std::ios::binary);
    out << "an earlier run's log";
  }
  EXPECT_THROW(BT::FileLogger2(BT::Tree{}, path), BT::LogicError);
  EXPECT_EQ(readAll(path), "an earlier run's log");
  std::filesystem::remove(path);
}

// Removes a test's file however the test ends.
struct RemovedAtExit {
  std::filesystem::path path;
  ~RemovedAtExit() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
};

namespace {

// `rounds` times, the tree of kTree with its slow action RUNNING for one
// tick and SUCCESS for the next; the logger is flushed every `flush_every`
// rounds (0: never) and at the end.
void runRounds(BT::Tree& tree, canopy_test::AsyncAction& slow, int rounds,
               BT::FileLogger2& logger, int flush_every) {
  for (int round = 0; round < rounds; round++) {
    slow.result = NodeStatus::RUNNING;
    tree.tickOnce();
    slow.result = NodeStatus::SUCCESS;
    tree.tickOnce();
    if (flush_every > 0 && round % flush_every == 0) {
      logger.flush();
    }
  }
  logger.flush();
}

}  // namespace

// A file that takes no data (/dev/full) opens, but its header cannot be
// written: an error naming the file, not a logger that writes nothing.
TEST(FileLogger2, AFileThatTakesNoData_IsAnErrorNamingIt) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  const RemovedAtExit file{tempFile("full")};
  std::filesystem::remove(file.path);
  std::filesystem::create_symlink("/dev/full", file.path);
  try {
    BT::FileLogger2 logger(tree, file.path);
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_EQ(std::string(err.what()),
              "FileLogger2: cannot write the file '" + file.path.string() + "': " +
                  std::strerror(ENOSPC));
  }
}

// The disk fills up while the tree runs: the writer says so on stderr, naming
// the file, keeps what reached it, writes nothing after it (also once there
// is room again: the file would have a gap), and counts exactly what it
// could not write. It dropped every later batch in silence.
TEST(FileLogger2, ADiskThatFillsUp_IsReportedAndTheLogKeepsWhatReachedIt) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  auto* slow = canopy_test::findNode<canopy_test::AsyncAction>(tree, "slow");
  const RemovedAtExit file{tempFile("filling")};
  CountingLogger counter(tree);
  testing::internal::CaptureStderr();
  uintmax_t size_when_full = 0;
  {
    BT::FileLogger2 logger(tree, file.path);
    {
      const canopy_test::FileSizeLimit limit(std::filesystem::file_size(file.path) + 1003);
      runRounds(tree, *slow, 500, logger, 100);
    }
    size_when_full = std::filesystem::file_size(file.path);
    runRounds(tree, *slow, 500, logger, 100);  // room again
  }
  const std::string errors = testing::internal::GetCapturedStderr();
  const std::string named = "'" + file.path.string() + "'";
  EXPECT_NE(errors.find("FileLogger2: cannot write the file " + named), std::string::npos)
      << errors;
  const std::string lost_line = "FileLogger2: transitions not written to " + named + ": ";
  const auto lost_at = errors.find(lost_line);
  ASSERT_NE(lost_at, std::string::npos) << errors;
  const size_t lost = std::stoul(errors.substr(lost_at + lost_line.size()));
  EXPECT_EQ(std::filesystem::file_size(file.path), size_when_full);
  const BT::BtLog log = BT::ReadBtLog(file.path);
  ASSERT_GT(log.transitions.size(), 0u);
  EXPECT_EQ(log.transitions.size() + lost, counter.seen.size());
  for (size_t i = 0; i < log.transitions.size(); i++) {
    EXPECT_EQ(log.transitions[i].uid, counter.seen[i].uid) << i;
    EXPECT_EQ(log.transitions[i].status, counter.seen[i].status) << i;
  }
}

// The same under a file size limit with SIGXFSZ left to its default action,
// which ends the process: the write that reaches the limit is a failed write,
// reported, not the end of the program without a word.
TEST(FileLogger2, AFileSizeLimit_IsAFailedWriteNotTheEndOfTheProgram) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  auto* slow = canopy_test::findNode<canopy_test::AsyncAction>(tree, "slow");
  const RemovedAtExit file{tempFile("size_limit")};
  testing::internal::CaptureStderr();
  {
    BT::FileLogger2 logger(tree, file.path);
    const canopy_test::FileSizeLimit limit(std::filesystem::file_size(file.path) + 1003,
                                           /*ignore_signal=*/false);
    runRounds(tree, *slow, 500, logger, 100);
  }
  const std::string errors = testing::internal::GetCapturedStderr();
  EXPECT_NE(errors.find("FileLogger2: cannot write the file '" + file.path.string() +
                        "' (" + std::strerror(EFBIG) + ")"),
            std::string::npos)
      << errors;
  EXPECT_GT(BT::ReadBtLog(file.path).transitions.size(), 0u);
}

// A program started with stderr closed: the log file does not take fd 2,
// where the library's warnings (and the program's own lines) would land.
TEST(FileLogger2, WithStderrClosed_TheFileDoesNotTakeItsDescriptor) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(mainTree(R"(<AlwaysSuccess/>)"));
  const RemovedAtExit file{tempFile("stderr_closed")};
  const int saved = ::dup(STDERR_FILENO);
  ASSERT_GE(saved, 0);
  ::close(STDERR_FILENO);
  bool descriptor_free = false;
  {
    BT::FileLogger2 logger(tree, file.path);
    descriptor_free = ::fcntl(STDERR_FILENO, F_GETFD) < 0 && errno == EBADF;
    tree.tickOnce();
  }
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  EXPECT_TRUE(descriptor_free);
  EXPECT_EQ(BT::ReadBtLog(file.path).transitions.size(), 2u);
}

TEST(BtLogReader, RejectsGarbageAndTruncatedHeadersNamingTheOffset) {
  EXPECT_THROW(BT::ParseBtLog("hello"), BT::RuntimeError);
  std::string bytes = "BTCPP4-FileLogger2";
  bytes.push_back(1);
  bytes += std::string("\x10\x00\x00\x00", 4);  // claims 16 bytes of XML
  bytes += "<root/>";                           // only 7
  try {
    BT::ParseBtLog(bytes, "cut.btlog");
    FAIL() << "no exception";
  } catch (const BT::RuntimeError& err) {
    EXPECT_NE(std::string(err.what()).find("cut.btlog at byte 23"), std::string::npos)
        << err.what();
  }
  std::string wrong_version = "BTCPP4-FileLogger2";
  wrong_version += std::string("\x07\x00\x00\x00\x00", 5);
  EXPECT_THROW(BT::ParseBtLog(wrong_version), BT::RuntimeError);
  EXPECT_THROW(BT::ReadBtLog("/nonexistent-dir/none.btlog"), BT::RuntimeError);
}

TEST(BtLogReader, HeaderCutShort_NamesTheFieldAndItsOffset) {
  const std::string magic = "BTCPP4-FileLogger2";
  const auto message = [](const std::string& bytes) {
    try {
      BT::ParseBtLog(bytes, "h.btlog");
    } catch (const BT::RuntimeError& err) {
      return std::string(err.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message(magic.substr(0, 10)),
            "Invalid .btlog file h.btlog at byte 0: not a BTCPP4-FileLogger2 file");
  EXPECT_EQ(message(magic),
            "Invalid .btlog file h.btlog at byte 18: the header is truncated (no format "
            "version)");
  EXPECT_EQ(message(magic + "\x02"),
            "Invalid .btlog file h.btlog at byte 18: unsupported format version");
  for (size_t length_bytes = 0; length_bytes < 4; length_bytes++) {
    EXPECT_EQ(message(magic + "\x01" + std::string(length_bytes, '\0')),
              "Invalid .btlog file h.btlog at byte 19: the header is truncated (in the tree "
              "XML's length)");
  }
  // The XML (3 bytes said, 2 given; or a length of 4 GiB), then T0 cut: each
  // at its own offset (both were "at byte 23", the XML's).
  const std::string length3 = magic + "\x01" + std::string("\x03\x00\x00\x00", 4);
  EXPECT_EQ(message(length3 + "<a"),
            "Invalid .btlog file h.btlog at byte 23: the tree XML is truncated (shorter than "
            "its length)");
  EXPECT_EQ(message(magic + "\x01" + std::string("\xFF\xFF\xFF\xFF", 4) + "<a/>"),
            "Invalid .btlog file h.btlog at byte 23: the tree XML is truncated (shorter than "
            "its length)");
  EXPECT_EQ(message(length3 + "<a>" + std::string(7, '\0')),
            "Invalid .btlog file h.btlog at byte 26: the start time is truncated");
}

TEST(BtLogReader, IgnoresATruncatedLastRecordAndRejectsBadStatusBytes) {
  std::string bytes = "BTCPP4-FileLogger2";
  bytes.push_back(1);
  bytes += std::string("\x00\x00\x00\x00", 4);                      // empty XML
  bytes += std::string("\x01\x00\x00\x00\x00\x00\x00\x00", 8);      // T0 = 1
  bytes += std::string("\x05\x00\x00\x00\x00\x00\x02\x00\x01", 9);  // t=5, uid 2, RUNNING
  bytes += std::string("\x06\x00\x00", 3);                          // cut record
  const auto log = BT::ParseBtLog(bytes);
  EXPECT_EQ(log.start_time_us, 1);
  ASSERT_EQ(log.transitions.size(), 1u);
  EXPECT_EQ(log.transitions[0].time_us, 5u);
  EXPECT_EQ(log.transitions[0].uid, 2u);
  EXPECT_EQ(log.transitions[0].status, NodeStatus::RUNNING);
  bytes.resize(bytes.size() - 3);
  bytes[bytes.size() - 1] = 9;  // not a status
  EXPECT_THROW(BT::ParseBtLog(bytes), BT::RuntimeError);
}

// A regular file is read whole, however large: FileLogger2 writes 256 MiB in
// a few hours of a large tree, and the reader's bound for pipes (256 MiB)
// made such a log unreadable. A sparse file: its zeros are IDLE records.
TEST(BtLogReader, ReadsARegularFileLargerThanThePipeBound) {
  const auto path = tempFile("large");
  {
    std::ofstream out(path, std::ios::binary);
    out << "BTCPP4-FileLogger2" << '\x01' << std::string(4, '\0')  // empty XML
        << std::string("\x07\x00\x00\x00\x00\x00\x00\x00", 8);  // T0 = 7
  }
  const uintmax_t size = (uintmax_t(257) << 20) + 31;  // 31: the header
  std::filesystem::resize_file(path, size);
  const BT::BtLog log = BT::ReadBtLog(path);
  std::filesystem::remove(path);
  EXPECT_EQ(log.start_time_us, 7);
  EXPECT_EQ(log.transitions.size(), (size - 31) / 9);
  EXPECT_EQ(log.transitions.back().status, NodeStatus::IDLE);
}

// A regular file larger than the machine's memory is refused at once, with
// the reader's reason: reserving its size made ASan's allocator abort the
// process (a 2 TiB sparse file), where a plain build threw bad_alloc.
TEST(BtLogReader, AFileLargerThanTheMemory_IsRefusedWithItsReason) {
  const auto path = tempFile("huge");
  {
    std::ofstream out(path, std::ios::binary);
    out << "BTCPP4-FileLogger2" << '\x01';
  }
  std::error_code ec;
  std::filesystem::resize_file(path, uintmax_t(2) << 40, ec);  // 2 TiB, sparse
  if (ec) {
    std::filesystem::remove(path);
    GTEST_SKIP() << "no sparse 2 TiB file here: " << ec.message();
  }
  try {
    BT::ReadBtLog(path);
    ADD_FAILURE() << "read";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("it is too large to be read into memory"),
              std::string::npos)
        << error.what();
  }
  std::filesystem::remove(path);
}

namespace {
// A port default with an ANSI colour escape: XML has no form for ESC.
class ColouredPrefix : public BT::SyncActionNode {
 public:
  ColouredPrefix(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<std::string>("prefix", "\x1b[31m", "terminal colour"),
            BT::InputPort<std::string>("room",
                                       "K\xfc"
                                       "che",
                                       "Latin-1, not UTF-8"),
            BT::InputPort<std::string>("mark",
                                       "a\xEF\xBF\xBE"
                                       "b",
                                       "U+FFFE"),
            BT::InputPort<std::string>("nul", std::string("a\0b", 3), "a NUL")};
  }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};
}  // namespace

TEST(FileLogger2, LogsATreeWhoseValuesXmlCannotHold_WithTheCharacterReplaced) {
  // WriteTreeToXML refuses such a tree (a clear error), but a tree that runs
  // must never be kept from being logged: the embedded XML gets U+FFFD.
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<ColouredPrefix>("ColouredPrefix");
  auto tree = factory.createTreeFromText(mainTree(R"(<ColouredPrefix name="c"/>)"));
  EXPECT_THROW((void)BT::WriteTreeToXML(tree, true, true), BT::RuntimeError);
  const auto path = tempFile("unwritable");
  {
    BT::FileLogger2 logger(tree, path);
    EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  }
  const BT::BtLog log = BT::ReadBtLog(path);
  EXPECT_NE(log.tree_xml.find("prefix=\"\xEF\xBF\xBD[31m\""), std::string::npos) << log.tree_xml;
  EXPECT_NE(log.tree_xml.find("room=\"K\xEF\xBF\xBD" "che\""), std::string::npos) << log.tree_xml;
  // U+FFFE is one character: one U+FFFD.
  EXPECT_NE(log.tree_xml.find("mark=\"a\xEF\xBF\xBD" "b\""), std::string::npos) << log.tree_xml;
  // A NUL too (the value was cut there: "a").
  EXPECT_NE(log.tree_xml.find("nul=\"a\xEF\xBF\xBD"
                              "b\""),
            std::string::npos)
      << log.tree_xml;
  EXPECT_FALSE(log.transitions.empty());
  // The embedded XML loads back (it is XML).
  auto copy = factory.createTreeFromText(log.tree_xml);
  EXPECT_EQ(copy.tickOnce(), NodeStatus::SUCCESS);
  std::filesystem::remove(path);
}

// A second logger on the file a first one writes (in this process or
// another) is refused. It truncated the file, the first went on writing at
// its offset after a hole of NUL bytes, and neither log could be read.
TEST(FileLogger2, ASecondLoggerOnTheSameFile_IsRefusedAndTheFirstLogStaysWhole) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  auto* slow = canopy_test::findNode<canopy_test::AsyncAction>(tree, "slow");
  const RemovedAtExit file{tempFile("shared")};
  CountingLogger counter(tree);
  {
    BT::FileLogger2 first(tree, file.path);
    runRounds(tree, *slow, 200, first, 0);
    try {
      BT::FileLogger2 second(tree, file.path);
      FAIL() << "no exception";
    } catch (const BT::RuntimeError& err) {
      EXPECT_EQ(std::string(err.what()),
                "problem opening file in FileLogger2 ('" + file.path.string() +
                    "'): another logger is writing it (it holds a lock on the file)");
    }
    runRounds(tree, *slow, 200, first, 0);
  }
  const BT::BtLog log = BT::ReadBtLog(file.path);
  ASSERT_EQ(log.transitions.size(), counter.seen.size());
  ASSERT_GT(counter.seen.size(), 1000u);
  for (size_t i = 0; i < counter.seen.size(); i++) {
    EXPECT_EQ(log.transitions[i].uid, counter.seen[i].uid) << i;
    EXPECT_EQ(log.transitions[i].status, counter.seen[i].status) << i;
  }
  // Once the first logger is gone, the file is free for another.
  EXPECT_NO_THROW(BT::FileLogger2(tree, file.path));
}

// A pipe whose reader went away is a failed write, reported as any other:
// the write's SIGPIPE ended the whole program, with no message.
TEST(FileLogger2, APipeWhoseReaderLeaves_IsReportedAndTheProgramGoesOn) {
  BT::BehaviorTreeFactory factory;
  canopy_test::registerTestNodes(factory);
  auto tree = factory.createTreeFromText(mainTree(kTree));
  auto* slow = canopy_test::findNode<canopy_test::AsyncAction>(tree, "slow");
  const RemovedAtExit fifo{tempFile("pipe")};
  std::filesystem::remove(fifo.path);
  ASSERT_EQ(::mkfifo(fifo.path.c_str(), 0600), 0) << std::strerror(errno);
  // Opened for reading first (without waiting for a writer), so that the
  // logger's open() returns at once; the reader takes the header's first
  // bytes and leaves.
  const int reader = ::open(fifo.path.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0) << std::strerror(errno);
  testing::internal::CaptureStderr();
  {
    BT::FileLogger2 logger(tree, fifo.path);
    char some[16];
    EXPECT_GT(::read(reader, some, sizeof some), 0);
    ::close(reader);
    runRounds(tree, *slow, 200, logger, 50);
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("FileLogger2: cannot write the file '" + fifo.path.string() + "' (" +
                     std::strerror(EPIPE) + "): the log ends here"),
            std::string::npos)
      << err;
}
