// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/loggers/bt_minitrace_logger.h"

#include <sys/syscall.h>
#include <unistd.h>

#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string_view>

#include "loggers/log_file.h"
#include "loggers/record_queue.h"

namespace BT {

namespace {

// A node name that is not UTF-8 (a node built by hand) is written with
// U+FFFD in place of the bad bytes: nlohmann's dump() throws on it.
constexpr auto kReplaceInvalid = nlohmann::json::error_handler_t::replace;

// The kernel thread id: what Perfetto shows next to the thread's name.
int currentThreadId() {
  thread_local const int tid = static_cast<int>(::syscall(SYS_gettid));
  return tid;
}

struct TraceRecord {
  int64_t ts_us;
  int tid;
  uint16_t uid;
  char phase;
};

// What the writer formats before it writes it out.
constexpr size_t kWriteChunkBytes = size_t(1) << 16;

}  // namespace

struct MinitraceLogger::PImpl {
  detail::LogFile file{"MinitraceLogger", "events"};
  // Per UID, the constant start of the event text: {"cat":"...","pid":N,
  std::vector<std::string> prefix_by_uid;
  // Per UID, the constant end of the event text: "name":"...","args":{}}
  std::vector<std::string> suffix_by_uid;
  bool first_event = true;
  detail::RecordQueue<TraceRecord> queue;
  std::vector<TraceRecord> batch;  // owned by the writer
  std::string text;                // owned by the writer
  std::vector<size_t> event_ends;  // where each event of `text` ends
  std::mutex file_mutex;
  detail::PeriodicWriter writer;

  void drain() {
    std::lock_guard<std::mutex> lock(file_mutex);
    queue.takeInto(batch);  // out of memory, the records stay queued (and it throws)
    text.clear();
    event_ends.clear();
    // Out of memory while formatting, the events not yet written are
    // reported lost, and the file stays valid JSON.
    size_t written = 0;
    const bool first_event_before = first_event;
    try {
      char numbers[96];
      for (size_t i = 0; i < batch.size(); i++) {
        const TraceRecord& record = batch[i];
        if (!first_event) {
          text += ",\n";
        }
        first_event = false;
        text += prefix_by_uid[record.uid];
        std::snprintf(numbers, sizeof(numbers), "\"tid\":%d,\"ts\":%lld,\"ph\":\"%c\",",
                      record.tid, static_cast<long long>(record.ts_us), record.phase);
        text += numbers;
        text += suffix_by_uid[record.uid];
        event_ends.push_back(text.size());
        // Written in pieces: a backlog of millions of records (a writer that
        // fell behind a tree ticked flat out) was formatted whole in memory
        // first, about 3.4 times the queue's size at the logger's destruction.
        if (text.size() >= kWriteChunkBytes) {
          file.writeItems(text.data(), text.size(), event_ends);
          written = i + 1;
          event_ends.clear();
          text.clear();
        }
      }
      file.writeItems(text.data(), text.size(), event_ends);
    } catch (const std::bad_alloc&) {
      if (written == 0) {
        first_event = first_event_before;  // nothing written: no separator owed
      }
      std::fprintf(stderr, "MinitraceLogger: %zu events lost: out of memory\n",
                   batch.size() - written);
    }
    text.clear();
    event_ends.clear();
  }
};

MinitraceLogger::MinitraceLogger(const BT::Tree& tree, const char* filename_json)
    : _p(std::make_unique<PImpl>()) {
  if (filename_json == nullptr) {
    throw RuntimeError("MinitraceLogger: the file name is null");
  }
  const std::string pid = std::to_string(::getpid());
  uint16_t max_uid = 0;
  tree.applyVisitor(
      [&max_uid](const TreeNode* node) { max_uid = std::max(max_uid, node->UID()); });
  _p->prefix_by_uid.resize(size_t(max_uid) + 1);
  _p->suffix_by_uid.resize(size_t(max_uid) + 1);
  tree.applyVisitor([&](const TreeNode* node) {
    // Names are JSON-escaped here, once (4.x wrote them raw).
    _p->prefix_by_uid[node->UID()] =
        "{\"cat\":" + nlohmann::json(toStr(node->type())).dump(-1, ' ', false, kReplaceInvalid) + ",\"pid\":" + pid +
        ",";
    _p->suffix_by_uid[node->UID()] =
        "\"name\":" + nlohmann::json(node->name()).dump(-1, ' ', false, kReplaceInvalid) + ",\"args\":{}}";
  });
  // After the walks, which refuse an empty tree: the open truncates the file.
  if (const std::string error = _p->file.open(filename_json); !error.empty()) {
    throw RuntimeError("MinitraceLogger: cannot open file [", filename_json,
                       "]: ", error);
  }
  constexpr std::string_view kHeader = "{\"traceEvents\":[\n";
  _p->file.writeHeader(kHeader.data(), kHeader.size());
  enableTransitionToIdle(true);
  _p->writer.start(
      std::chrono::milliseconds(10), [this] { _p->drain(); }, "MinitraceLogger");
  // Last: another thread may be ticking the tree, and its first transition
  // may reach callback() before this constructor returns. Unsubscribed here
  // if it fails part-way: the base class's destructor comes after `_p` is
  // freed, which such a transition would use meanwhile.
  try {
    subscribeToTreeChanges(tree.rootNode());
  } catch (...) {
    unsubscribeFromTreeChanges();
    throw;
  }
}

MinitraceLogger::~MinitraceLogger() {
  unsubscribeFromTreeChanges();
  _p->writer.stop();  // writes the last events
  if (const size_t unwritten = _p->queue.pending(); unwritten > 0) {
    std::fprintf(stderr, "MinitraceLogger: %zu events lost: out of memory\n", unwritten);
  }
  std::lock_guard<std::mutex> lock(_p->file_mutex);
  constexpr std::string_view kTrailer = "\n]}\n";
  _p->file.writeItems(kTrailer.data(), kTrailer.size(), {});
  _p->file.reportLost();
}

void MinitraceLogger::callback(Duration timestamp, const TreeNode& node,
                               NodeStatus prev_status, NodeStatus status) {
  char phase = 0;
  const bool completed = isStatusCompleted(status);
  if (status == NodeStatus::RUNNING) {
    phase = 'B';
  } else if (prev_status == NodeStatus::RUNNING) {
    // Completed or halted (to IDLE; 4.x wrote nothing there, and the open
    // slice then took the parent's end, every later slice one level off).
    phase = 'E';
  } else if (completed && prev_status == NodeStatus::IDLE) {
    phase = 'I';
  } else {
    return;  // reset after completing, or SKIPPED: nothing to draw
  }
  if (node.UID() >= _p->prefix_by_uid.size()) {
    return;
  }
  int64_t ts_us =
      std::chrono::duration_cast<std::chrono::microseconds>(timestamp).count();
  if (!relativeTimestamps()) {
    // The trace's time 0 is the subscription's time, which the subscription
    // publishes to the ticking thread before any transition reaches us.
    ts_us -= std::chrono::duration_cast<std::chrono::microseconds>(
                 firstTimestamp().time_since_epoch())
                 .count();
  }
  _p->queue.push(TraceRecord{ts_us, currentThreadId(), node.UID(), phase});
}

void MinitraceLogger::flush() { _p->drain(); }

}  // namespace BT
