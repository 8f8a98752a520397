// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Observers attached to sequence/N (N Noop, N+1 nodes/tick): the cost of
// status-change notification per node.
//   logger_none      no observer (the baseline of this family)
//   logger_observer  TreeObserver (statistics per node)
//   logger_file2     FileLogger2 writing a temp .btlog file
//   logger_cout      StdCoutLogger, stdout sent to /dev/null
//   logger_minitrace MinitraceLogger writing a temp .json trace
//   logger_sqlite    SqliteLogger on a temp database   (if BTCPP_SQLITE_LOGGING)
//   logger_groot2    Groot2Publisher, nobody connected (if BTCPP_GROOT_INTERFACE)
//   logger_all       every one above except cout, at once
#include <unistd.h>  // getpid: a Groot2 port of our own

#include <behaviortree_cpp/loggers/bt_cout_logger.h>
#include <behaviortree_cpp/loggers/bt_file_logger_v2.h>
#include <behaviortree_cpp/loggers/bt_minitrace_logger.h>
#include <behaviortree_cpp/loggers/bt_observer.h>
#if CANOPY_BENCH_HAVE_SQLITE
#include <behaviortree_cpp/loggers/bt_sqlite_logger.h>
#endif
#if CANOPY_BENCH_HAVE_GROOT2
#include <behaviortree_cpp/loggers/groot2_publisher.h>
#endif

#include "common/tree_workload.h"

namespace canopy_bench {

namespace {
enum Observers : unsigned {
  kObserver = 1,
  kFile2 = 2,
  kCout = 4,
  kSqlite = 8,
  kGroot2 = 16,
  kMinitrace = 32,
};

#if CANOPY_BENCH_HAVE_GROOT2
// Groot2Publisher binds `port` and `port + 1`. Stay clear of the default 1667
// (tests may be using it) and of other benchmark processes.
unsigned groot2Port() {
  static unsigned next = 0;
  const unsigned base = 42000 + static_cast<unsigned>(::getpid() % 4000) * 4;
  return base + (next++ % 2) * 2;
}
#endif

WorkloadPtr observed(int n, unsigned which) {
  auto workload = makeSequenceOf("<Noop/>", n);
  BT::Tree& tree = workload->tree();
  if (which & kObserver) {
    workload->attach(std::make_shared<BT::TreeObserver>(tree));
  }
  if (which & kFile2) {
    workload->attach(
        std::make_shared<BT::FileLogger2>(tree, workload->tempFile(".btlog")));
  }
  if (which & kMinitrace) {
    workload->attach(std::make_shared<BT::MinitraceLogger>(
        tree, workload->tempFile(".json").string().c_str()));
  }
  if (which & kCout) {
    workload->silenceStdout();
    workload->attach(std::make_shared<BT::StdCoutLogger>(tree));
  }
#if CANOPY_BENCH_HAVE_SQLITE
  if (which & kSqlite) {
    workload->attach(
        std::make_shared<BT::SqliteLogger>(tree, workload->tempFile(".db3")));
  }
#endif
#if CANOPY_BENCH_HAVE_GROOT2
  if (which & kGroot2) {
    workload->attach(std::make_shared<BT::Groot2Publisher>(tree, groot2Port()));
  }
#endif
  return workload;
}

void add(FamilyList& out, const std::string& name, const std::string& summary,
         unsigned which) {
  out.push_back({name, summary, {100}, [which](int n) { return observed(n, which); }});
}
}  // namespace

void addLoggerFamilies(FamilyList& out) {
  unsigned all = kObserver | kFile2 | kMinitrace;
  add(out, "logger_none", "sequence/N, nothing attached", 0);
  add(out, "logger_observer", "sequence/N + TreeObserver", kObserver);
  add(out, "logger_file2", "sequence/N + FileLogger2 (temp file)", kFile2);
  add(out, "logger_cout", "sequence/N + StdCoutLogger (to /dev/null)", kCout);
  add(out, "logger_minitrace", "sequence/N + MinitraceLogger (temp file)", kMinitrace);
#if CANOPY_BENCH_HAVE_SQLITE
  add(out, "logger_sqlite", "sequence/N + SqliteLogger (temp file)", kSqlite);
  all |= kSqlite;
#endif
#if CANOPY_BENCH_HAVE_GROOT2
  add(out, "logger_groot2", "sequence/N + Groot2Publisher (no client)", kGroot2);
  all |= kGroot2;
#endif
  add(out, "logger_all", "sequence/N + every logger above but cout", all);
}

}  // namespace canopy_bench
